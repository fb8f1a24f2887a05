#include "explorer_panel.hpp"

#include <QGridLayout>
#include <QLabel>
#include <QScopedValueRollback>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "quatviz/conversions.hpp"

namespace quatviz::gui {

namespace {

constexpr int kAngleSteps = 10;  ///< v's sliders: tenths of a degree

/// A number as the figures write it: three decimals, a true minus sign, no "-0".
QString number(double value, int decimals = 3) {
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0;
  return QString::number(value, 'f', decimals).replace('-', QChar(0x2212));
}

QString quaternionText(const Quaternion<double>& q) {
  return QString("(%1, %2, %3, %4)").arg(number(q.w()), number(q.x()), number(q.y()), number(q.z()));
}

QString vectorText(const Vector3<double>& v) { return QString("(%1, %2, %3)").arg(number(v.x()), number(v.y()), number(v.z())); }

QString keyName(int key) {
  static const char* digits[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  QString name = "q";
  for (QChar c : QString::number(key)) name += QString::fromUtf8(digits[c.digitValue()]);
  return name;
}

}  // namespace

FocusWheelSlider::FocusWheelSlider(Qt::Orientation orientation, QWidget* parent) : QSlider(orientation, parent) {
  setFocusPolicy(Qt::StrongFocus);
}

void FocusWheelSlider::wheelEvent(QWheelEvent* event) {
  // Left to the panel (which scrolls) unless the student chose this slider.
  if (!hasFocus()) {
    event->ignore();
    return;
  }
  QSlider::wheelEvent(event);
}

Quaternion<double> withComponent(const Quaternion<double>& q, int component, double value) {
  value = std::clamp(value, -1.0, 1.0);
  Vector4<double> c = q.coeffs();
  c[component] = 0;
  double others = c.norm();
  if (!(others > 1e-12)) {
    // No proportions to keep: the three share alike.
    c.setOnes();
    c[component] = 0;
    others = std::sqrt(3.0);
  }
  c *= std::sqrt(std::max(0.0, 1 - value * value)) / others;
  c[component] = value;
  return Quaternion<double>(c[0], c[1], c[2], c[3]);
}

Vector3<double> directionAt(double azimuth, double elevation) {
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
}

bool ExplorerPanel::explores(const Scene& scene) {
  return std::find(scene.views.begin(), scene.views.end(), ViewKind::Rotate) != scene.views.end();
}

ExplorerPanel::ExplorerPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("explorer-panel");
  setToolTip("Move one of q's four numbers and the other three follow, keeping |q| = 1; v can be dragged in the rotate view too");
  auto* layout = new QVBoxLayout(this);
  layout->setSpacing(4);
  title_ = new QLabel(this);
  title_->setWordWrap(true);
  layout->addWidget(title_);
  auto* grid = new QGridLayout;
  grid->setVerticalSpacing(2);
  struct Row {
    const char* name;
    const char* tip;
    int min, max;
  };
  const Row rows[] = {
      {"w", "cos ½θ: the other three are rescaled to keep |q| = 1", -kComponentSteps, kComponentSteps},
      {"x", "sin ½θ nₓ: the other three are rescaled to keep |q| = 1", -kComponentSteps, kComponentSteps},
      {"y", "sin ½θ n_y: the other three are rescaled to keep |q| = 1", -kComponentSteps, kComponentSteps},
      {"z", "sin ½θ n_z: the other three are rescaled to keep |q| = 1", -kComponentSteps, kComponentSteps},
      {"v azimuth", "v's direction about z, from x (drag v in the rotate view too)", -180 * kAngleSteps, 180 * kAngleSteps},
      {"v elevation", "v's direction up from the x-y plane", -90 * kAngleSteps, 90 * kAngleSteps},
  };
  for (int i = 0; i < 6; ++i) {
    const Row& row = rows[i];
    auto* name = new QLabel(row.name, this);
    auto* slider = new FocusWheelSlider(Qt::Horizontal, this);
    slider->setObjectName(QString("explorer-%1").arg(row.name).replace(' ', '-'));
    slider->setRange(row.min, row.max);
    slider->setSingleStep(i < 4 ? 10 : kAngleSteps);
    slider->setPageStep(i < 4 ? 100 : 15 * kAngleSteps);
    slider->setToolTip(row.tip);
    auto* value = new QLabel(this);
    value->setMinimumWidth(value->fontMetrics().horizontalAdvance("−180.0°") + 6);
    value->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    grid->addWidget(name, i, 0);
    grid->addWidget(slider, i, 1);
    grid->addWidget(value, i, 2);
    sliders_[static_cast<std::size_t>(i)] = slider;
    values_[static_cast<std::size_t>(i)] = value;
    // Live while dragged, one step of undo per drag; a step by the keyboard is a step of undo.
    auto moved = [this, i](bool finished) {
      if (i < 4) componentMoved(i, finished);
      else vectorMoved(finished);
    };
    connect(slider, &QSlider::sliderPressed, this, [this] { grabbed_ = q_; });
    connect(slider, &QSlider::valueChanged, this, [this, slider, moved] {
      if (!refreshing_) moved(!slider->isSliderDown());
    });
    connect(slider, &QSlider::sliderReleased, this, [moved] { moved(true); });
  }
  grid->setColumnStretch(1, 1);
  layout->addLayout(grid);
  readouts_ = new QLabel(this);
  readouts_->setWordWrap(true);
  readouts_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(readouts_);
  layout->addStretch();
}

void ExplorerPanel::refresh(const Scene& scene, int key) {
  key_ = std::clamp(key, 0, static_cast<int>(scene.keys.size()) - 1);
  q_ = scene.keys[static_cast<std::size_t>(key_)].rotation.quaternion();
  v_ = scene.vector.normalized();
  title_->setText(QString("Explore %1 (the selected key) and v:").arg(keyName(key_)));
  const QScopedValueRollback<bool> quiet(refreshing_, true);
  const Vector4<double> c = q_.coeffs();
  for (int i = 0; i < 4; ++i) {
    QSlider* slider = sliders_[static_cast<std::size_t>(i)];
    // The slider in the student's hand stays where the hand is.
    if (!slider->isSliderDown()) slider->setValue(static_cast<int>(std::lround(c[i] * kComponentSteps)));
    values_[static_cast<std::size_t>(i)]->setText(number(c[i]));
  }
  // v's azimuth is any at a pole: the slider keeps the one it shows.
  const double elevation = std::asin(std::clamp(v_.z(), -1.0, 1.0));
  const bool atPole = std::hypot(v_.x(), v_.y()) < 1e-12;
  const double azimuth = atPole ? sliders_[4]->value() / double(kAngleSteps) * M_PI / 180 : std::atan2(v_.y(), v_.x());
  const double degrees[2] = {azimuth * 180 / M_PI, elevation * 180 / M_PI};
  for (int i = 0; i < 2; ++i) {
    QSlider* slider = sliders_[static_cast<std::size_t>(4 + i)];
    if (!slider->isSliderDown()) slider->setValue(static_cast<int>(std::lround(degrees[i] * kAngleSteps)));
    values_[static_cast<std::size_t>(4 + i)]->setText(QString("%1°").arg(number(degrees[i], 1)));
  }
  showReadouts();
}

void ExplorerPanel::showReadouts() {
  const QString name = keyName(key_);
  const AxisAngle<double> aa = axisAngleFromQuaternion(q_);
  const double theta = aa.angle.degrees();
  const bool turns = theta > 1e-9 && theta < 360 - 1e-9;
  QStringList lines;
  lines << QString("%1 = %2, |%1| = %3").arg(name, quaternionText(q_), number(q_.norm(), 3));
  lines << QString("−%1 = %2, the same rotation").arg(name, quaternionText(-q_));
  lines << (turns ? QString("θ = %1° about n = %2 (−%3: %4°)").arg(number(theta, 1), vectorText(aa.axis), name, number(360 - theta, 1))
                  : QString("θ = %1°: no turn, any axis").arg(number(theta, 1)));
  lines << QString("%1 v %1⁻¹ = %2").arg(name, vectorText(rotate(q_, v_)));
  readouts_->setText(lines.join('\n'));
}

void ExplorerPanel::componentMoved(int component, bool finished) {
  // The proportions of the other three as they were when the slider was grabbed: a drag through
  // w = ±1 comes back the way it went.
  const Quaternion<double> base = grabbed_ ? *grabbed_ : q_;
  const double value = sliders_[static_cast<std::size_t>(component)]->value() / double(kComponentSteps);
  if (finished) grabbed_.reset();
  emit keyDragged(key_, withComponent(base, component, value), finished);
}

void ExplorerPanel::vectorMoved(bool finished) {
  const double azimuth = sliders_[4]->value() / double(kAngleSteps) * M_PI / 180, elevation = sliders_[5]->value() / double(kAngleSteps) * M_PI / 180;
  if (finished) grabbed_.reset();
  emit vectorDragged(directionAt(azimuth, elevation), finished);
}

}  // namespace quatviz::gui
