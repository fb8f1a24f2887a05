#include "animation_dialog.hpp"

#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QRegularExpression>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include "quatviz/viz/render.hpp"

namespace quatviz::gui {

namespace {
constexpr int kFramesFormat = 0, kVideoFormat = 1;
}

AnimationDialog::AnimationDialog(ViewKind view, const QString& folder, Export exportAnimation, QWidget* parent)
    : QDialog(parent), export_(std::move(exportAnimation)) {
  setWindowTitle("Export animation");
  QSettings settings;
  auto* form = new QFormLayout;
  view_ = new QComboBox(this);
  for (ViewKind kind : viewNames().values()) view_->addItem(QString::fromStdString(viewName(kind)), static_cast<int>(kind));
  view_->setCurrentIndex(view_->findData(static_cast<int>(view)));
  form->addRow("View", view_);
  frames_ = new QSpinBox(this);
  frames_->setRange(2, 10000);
  frames_->setValue(settings.value("animationFrames", 48).toInt());
  frames_->setToolTip("Frames over the motion, first key to last");
  form->addRow("Frames", frames_);
  size_ = new QLineEdit(settings.value("animationSize", "960x720").toString(), this);
  size_->setToolTip("Width x height in pixels");
  form->addRow("Frame size", size_);
  format_ = new QComboBox(this);
  format_->addItem("PNG frames into a folder");
  format_->addItem("Ogg Theora video (.ogv)");
  format_->setCurrentIndex(settings.value("animationFormat", kFramesFormat).toInt() == kVideoFormat ? kVideoFormat : kFramesFormat);
  form->addRow("Format", format_);
  auto* where = new QHBoxLayout;
  destination_ = new QLineEdit(this);
  const QString name = QString::fromStdString(viewName(view));
  destination_->setText(QDir(folder).filePath(format_->currentIndex() == kVideoFormat ? name + ".ogv" : name + "-frames"));
  where->addWidget(destination_, 1);
  auto* browse = new QToolButton(this);
  browse->setText("Browse...");
  connect(browse, &QToolButton::clicked, this, &AnimationDialog::browse);
  where->addWidget(browse);
  form->addRow("Save to", where);
  connect(format_, qOverload<int>(&QComboBox::currentIndexChanged), this, &AnimationDialog::formatChanged);

  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setVisible(false);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  buttons_ = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
  QPushButton* go = buttons_->addButton("Export", QDialogButtonBox::AcceptRole);
  go->setDefault(true);
  connect(go, &QPushButton::clicked, this, &AnimationDialog::start);
  connect(buttons_, &QDialogButtonBox::rejected, this, [this] {
    // While frames are written Cancel stops them (the export removes what it wrote); else it closes.
    if (exporting_) cancelled_ = true;
    else reject();
  });
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  layout->addWidget(buttons_);
  setMinimumWidth(fontMetrics().horizontalAdvance('x') * 70);
}

void AnimationDialog::formatChanged() {
  const QFileInfo now(destination_->text().trimmed());
  const QString stem = now.fileName().endsWith(".ogv") ? now.completeBaseName() : now.fileName().remove(QRegularExpression("-frames$"));
  const QString base = stem.isEmpty() ? QString::fromStdString(viewName(static_cast<ViewKind>(view_->currentData().toInt()))) : stem;
  destination_->setText(now.dir().filePath(format_->currentIndex() == kVideoFormat ? base + ".ogv" : base + "-frames"));
}

void AnimationDialog::browse() {
  const QString start = destination_->text().trimmed();
  const QString chosen = format_->currentIndex() == kVideoFormat
                             ? QFileDialog::getSaveFileName(this, "Video", start, "Ogg Theora (*.ogv)")
                             : QFileDialog::getExistingDirectory(this, "Folder for the frames", QFileInfo(start).absolutePath());
  if (!chosen.isEmpty()) destination_->setText(chosen);
}

std::optional<AnimationDialog::Choice> AnimationDialog::choice(QString* problem) const {
  auto refuse = [&](const QString& why) -> std::optional<Choice> {
    if (problem) *problem = why;
    return std::nullopt;
  };
  Choice c;
  c.view = static_cast<ViewKind>(view_->currentData().toInt());
  c.frames = frames_->value();
  const QStringList wh = size_->text().split('x');
  bool wOk = false, hOk = false;
  const int w = wh.size() == 2 ? wh[0].trimmed().toInt(&wOk) : 0, h = wh.size() == 2 ? wh[1].trimmed().toInt(&hOk) : 0;
  if (!wOk || !hOk) return refuse(QString("Frame size: '%1' is not a size; expected WIDTHxHEIGHT, e.g. 960x720").arg(size_->text()));
  // The figures' own limits, as every front-end checks them.
  viz::RenderRequest request;
  request.width = w, request.height = h;
  try {
    viz::validate(request);
  } catch (const InvalidInput& e) {
    return refuse(QString("Frame size: %1").arg(QString::fromStdString(e.problem())));
  }
  c.size = QSize(w, h);
  c.path = destination_->text().trimmed();
  if (c.path.isEmpty()) return refuse("Save to: choose where the animation goes");
  const bool video = format_->currentIndex() == kVideoFormat;
  if (video && !c.path.endsWith(".ogv")) c.path += ".ogv";
  if (!video && c.path.endsWith(".ogv")) return refuse("Save to: a folder for PNG frames cannot end in .ogv");
  return c;
}

void AnimationDialog::start() {
  if (exporting_) return;
  QString problem;
  const auto chosen = choice(&problem);
  if (!chosen) {
    status_->setText(problem);
    return;
  }
  QSettings settings;
  settings.setValue("animationFrames", chosen->frames);
  settings.setValue("animationSize", size_->text().trimmed());
  settings.setValue("animationFormat", format_->currentIndex());
  settings.setValue("exportDir", QFileInfo(chosen->path).absolutePath());
  exporting_ = true;
  cancelled_ = false;
  for (QWidget* w : std::initializer_list<QWidget*>{view_, frames_, size_, format_, destination_}) w->setEnabled(false);
  for (QAbstractButton* b : buttons_->buttons()) b->setEnabled(buttons_->buttonRole(b) == QDialogButtonBox::RejectRole);
  progress_->setRange(0, chosen->frames);
  progress_->setValue(0);
  progress_->setVisible(true);
  status_->setText(QString("Writing %1 frames...").arg(chosen->frames));
  const bool done = export_(*chosen, [this](int k, int total) {
    progress_->setValue(k);
    status_->setText(QString("Frame %1 of %2").arg(k).arg(total));
    QCoreApplication::processEvents();
    return !cancelled_;
  });
  exporting_ = false;
  if (done) {
    accept();
    return;
  }
  // Cancelled or refused: nothing kept; the student may change the choice and try again.
  for (QWidget* w : std::initializer_list<QWidget*>{view_, frames_, size_, format_, destination_}) w->setEnabled(true);
  for (QAbstractButton* b : buttons_->buttons()) b->setEnabled(true);
  progress_->setVisible(false);
  status_->setText(cancelled_ ? "Cancelled: nothing was kept." : "Not written (the window says why).");
}

}  // namespace quatviz::gui
