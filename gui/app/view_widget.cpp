#include "view_widget.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <QFontInfo>
#include <QKeyEvent>
#include <QMouseEvent>

#include "quatviz/arcball.hpp"
#include "quatviz/projection.hpp"
#include "quatviz/viz/views.hpp"
#include "vector_drag.hpp"

namespace quatviz::gui {

namespace {

/// The window's text size in device pixels: its font at the screen's resolution.
double windowTextPixels(const QWidget& widget) {
  const QFontInfo font(widget.font());
  const double pixels = font.pixelSize() > 0 ? font.pixelSize() : widget.font().pointSizeF() * widget.logicalDpiY() / 72.0;
  return pixels * widget.devicePixelRatioF();
}

}  // namespace

ViewWidget::ViewWidget(ViewKind view, QWidget* parent)
    : QVTKOpenGLStereoWidget(parent), view_(view), window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()) {
  setRenderWindow(window_);
  embeddedOpenGLWindow()->installEventFilter(this);
  // FXAA rather than multisampling: a fraction of the cost in software rendering.
  window_->SetMultiSamples(0);
  {
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    // Remember the camera once the student has moved it.
    vtkNew<vtkCallbackCommand> moved;
    moved->SetClientData(this);
    moved->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<ViewWidget*>(self)->userCamera_ = true; });
    movedTag_ = style->AddObserver(vtkCommand::EndInteractionEvent, moved);
    style_ = style.Get();
    // No style until there is a renderer for it to turn (rebuild gives it one): a style without
    // one has VTK warn that there is no current renderer.
    interactor()->SetInteractorStyle(nullptr);
  }
  setMinimumSize(240, 180);
  vtkNew<vtkCallbackCommand> drawn;
  drawn->SetClientData(this);
  drawn->SetCallback([](vtkObject*, unsigned long, void* widget, void*) {
    auto* self = static_cast<ViewWidget*>(widget);
    self->drawnBuild_ = self->builds_;
    const int* size = self->window_->GetSize();
    self->drawnSize_[0] = size[0];
    self->drawnSize_[1] = size[1];
    self->drawnSmooth_ = self->renderers_.scene && self->renderers_.scene->GetUseFXAA();
    emit self->frameDrawn();
  });
  drawnTag_ = window_->AddObserver(vtkCommand::EndEvent, drawn);
  // Labels and glyphs are laid out through the camera: a frame whose camera the student moved
  // lays them out again before it is drawn.
  vtkNew<vtkCallbackCommand> turning;
  turning->SetClientData(this);
  turning->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<ViewWidget*>(self)->followCamera(); });
  turningTag_ = window_->AddObserver(vtkCommand::StartEvent, turning);
  if (view_ == ViewKind::Body) setToolTip("Ctrl+drag turns the key selected in the Keys table (Shoemake's arcball)");
  else if (view_ == ViewKind::S3) setToolTip("Drag a key's circle to move the key; Shift+drag to turn S³ in 4D (the pole moves); drag elsewhere to turn the view");
  smooth_.setSingleShot(true);
  smooth_.setInterval(250);
  connect(&smooth_, &QTimer::timeout, this, [this] {
    if (!renderers_.scene) return;
    if (!isOnScreen()) {
      smoothingDue_ = true;
      return;
    }
    smoothingDue_ = false;
    renderers_.scene->UseFXAAOn();
    renderWindow()->Render();
  });
}

ViewWidget::~ViewWidget() {
  // The render window outlives this widget (its window container goes later): nothing it does
  // from now on may call back here.
  window_->RemoveObserver(drawnTag_);
  window_->RemoveObserver(turningTag_);
  if (style_) style_->RemoveObserver(movedTag_);
}

void ViewWidget::show(std::shared_ptr<const SampledScene> scene, double t, const viz::Theme& theme) {
  // Another scene (a projection, the arc, a key changed) is framed afresh, unless the student
  // moved the camera or it is the drag's own edit.
  if (scene != scene_ && !showingDrag_) dragHoldsCamera_ = false;
  scene_ = std::move(scene);
  time_ = t;
  theme_ = theme;
  rebuild();
}

void ViewWidget::setView(ViewKind view) {
  if (view == view_) return;
  view_ = view;
  setToolTip(view_ == ViewKind::Body ? "Ctrl+drag turns the key selected in the Keys table (Shoemake's arcball)"
             : view_ == ViewKind::S3 ? "Drag a key's circle to move the key; Shift+drag to turn S³ in 4D (the pole moves); drag elsewhere to turn the view"
                                     : "");
  userCamera_ = dragHoldsCamera_ = false;
  rebuild();
}

std::optional<ViewWidget::SampleAt> ViewWidget::sampleAt(const QPointF& at) const {
  if (!renderers_.scene || figure_.samples.empty()) return std::nullopt;
  // The sample nearest the pointer on the screen, within 8 points.
  const double ratio = devicePixelRatioF();
  const viz::FigureLayout& layout = figureView_.layout();
  const viz::ScreenProjection project(viz::cameraSpecOf(renderers_.scene->GetActiveCamera()), layout.plot);
  double best = 8 * ratio;
  const viz::PickableSample* found = nullptr;
  for (const auto& s : figure_.samples) {
    const auto p = project(s.position);
    const double d = std::hypot(p.x - at.x() * ratio, p.y - at.y() * ratio);
    if (d < best) best = d, found = &s;
  }
  if (!found || found->method < 0 || found->method >= int(figure_.methods.size())) return std::nullopt;
  return SampleAt{QString::fromStdString(figure_.methods[static_cast<std::size_t>(found->method)]), found->t};
}

std::optional<QString> ViewWidget::legendAt(const QPointF& at) const {
  const double ratio = devicePixelRatioF();
  const double x = at.x() * ratio, y = at.y() * ratio;
  for (const auto& text : figureView_.layout().texts) {
    if (text.method < 0 || text.method >= int(figure_.methods.size())) continue;
    // The swatch left of the text counts too.
    const viz::Rect& b = text.box;
    if (x >= b.x - b.height * 2.5 && x <= b.right() && y >= b.y && y <= b.bottom()) {
      return QString::fromStdString(figure_.methods[static_cast<std::size_t>(text.method)]);
    }
  }
  return std::nullopt;
}

void ViewWidget::pick(const QPointF& at) {
  if (const auto method = legendAt(at)) {
    emit legendClicked(*method);
    return;
  }
  if (const auto sample = sampleAt(at)) {
    emit samplePicked(sample->method, sample->t);
    return;
  }
  // A click in a chart over time: the time under the pointer.
  const double ratio = devicePixelRatioF();
  const double x = at.x() * ratio, y = at.y() * ratio;
  for (const auto& chart : figureView_.layout().charts) {
    const viz::Rect& d = chart.data;
    if (!chart.time || x < d.x || x > d.right() || y < d.y || y > d.bottom()) continue;
    const double value = chart.xLo + (x - d.x) / d.width * (chart.xHi - chart.xLo);
    emit timePicked(chart.time->first + chart.time->second * value);
    return;
  }
}

void ViewWidget::hover(const QPointF& at) {
  // A key's circle or a handle first: it is what a drag there moves.
  if (const viz::PageGlyph* g = draggableAt(at)) {
    hovering_ = true;
    if (g->handle >= 0) emit handleHovered(g->handle, mapToGlobal(at.toPoint()));
    else emit keyHovered(g->key, mapToGlobal(at.toPoint()));
    return;
  }
  if (const auto sample = sampleAt(at)) {
    hovering_ = true;
    emit sampleHovered(sample->method, sample->t, mapToGlobal(at.toPoint()));
  } else if (hovering_) {
    hovering_ = false;
    emit sampleLeft();
  }
}

const viz::PageGlyph* ViewWidget::draggableAt(const QPointF& at) const {
  if (view_ != ViewKind::S3 && view_ != ViewKind::Rbf) return nullptr;
  const double ratio = devicePixelRatioF();
  const auto& glyphs = figureView_.layout().glyphs;
  // The last drawn is on top.
  for (auto g = glyphs.rbegin(); g != glyphs.rend(); ++g) {
    const bool draggable = view_ == ViewKind::S3 ? g->key >= 0 : g->handle >= 0;
    if (draggable && std::hypot(g->x - at.x() * ratio, g->y - at.y() * ratio) <= g->size / 2 + 4 * ratio) return &*g;
  }
  return nullptr;
}

void ViewWidget::setHighlight(const std::string& method) {
  if (method == highlight_) return;
  highlight_ = method;
  rebuild();
}

viz::CameraSpec ViewWidget::camera() const {
  return renderers_.scene ? viz::cameraSpecOf(renderers_.scene->GetActiveCamera()) : viz::CameraSpec{};
}

void ViewWidget::resetCamera() {
  userCamera_ = dragHoldsCamera_ = false;
  rebuild();
}

void ViewWidget::nudgeKey(const QKeyEvent& key) {
  // Arrow keys nudge the selected key by 1 degree (Shift: 5) about the camera's axes.
  const double step = (key.modifiers() & Qt::ShiftModifier ? 5.0 : 1.0) * M_PI / 180;
  const viz::CameraSpec camera = viz::cameraSpecOf(renderers_.scene->GetActiveCamera());
  const Vector3<double> right = camera.viewUp.cross(camera.direction).normalized();
  const Vector3<double> up = camera.direction.cross(right).normalized();
  Vector3<double> axis = Vector3<double>::Zero();
  if (key.key() == Qt::Key_Left) axis = -up;
  else if (key.key() == Qt::Key_Right) axis = up;
  else if (key.key() == Qt::Key_Up) axis = -right;
  else if (key.key() == Qt::Key_Down) axis = right;
  emit arcballDragged(Quaternion<double>(std::cos(step / 2), axis * std::sin(step / 2)), true);
}

std::unique_ptr<DragGesture> ViewWidget::startDrag(const QMouseEvent& mouse) {
  if (mouse.button() != Qt::LeftButton || !renderers_.scene) return nullptr;
  const viz::CameraSpec camera = viz::cameraSpecOf(renderers_.scene->GetActiveCamera());
  if (view_ == ViewKind::Body && (mouse.modifiers() & Qt::ControlModifier)) {
    // The ball is fixed for the whole drag, even if the view is resized meanwhile.
    return arcballDrag(*this, mouse.localPos(), QPointF(width() / 2.0, height() / 2.0), std::min(width(), height()) / 2.0, camera);
  }
  if (view_ == ViewKind::S3 && mouse.modifiers() == Qt::ShiftModifier) {
    // Shift+drag turns S^3 itself in 4D: the pole moves, and with it the whole picture.
    if (scene_->scene().projection.kind != ProjectionKind::Stereographic) {
      emit keyDragRefused("Shift+drag turns S³ in 4D by moving the pole of the stereographic projection; this view uses another");
      return nullptr;
    }
    dragHoldsCamera_ = true;
    return poleDrag(*this, mouse.localPos(), scene_->scene().projection.pole, camera, std::min(width(), height()) / 2.0);
  }
  if (mouse.modifiers() != Qt::NoModifier) return nullptr;
  // v (its point or its label) on the rotate view: moved on its sphere under the pointer.
  if (view_ == ViewKind::Rotate) {
    const double ratio = devicePixelRatioF();
    const QPointF at = mouse.localPos() * ratio;
    if (!grabsVector(figureView_.layout(), scene_->scene().vector.normalized(), "v", at.x(), at.y(), 4 * ratio)) return nullptr;
    dragHoldsCamera_ = true;
    return vectorDrag(*this, mouse.localPos(), camera, figureView_.layout().plot);
  }
  // A key's circle or a handle under the pointer: the drag moves it, and the camera stays.
  const viz::PageGlyph* g = draggableAt(mouse.localPos());
  if (!g) return nullptr;
  dragHoldsCamera_ = true;
  // The scale of the drag is the one it was grabbed at, whatever the view does meanwhile.
  const double pixelsPerUnit = figureView_.layout().plot.height / (2 * camera.halfHeight);
  const Scene& scene = scene_->scene();
  if (g->handle >= 0) return handleDrag(*this, g->handle, scene.rbf->to.at(static_cast<std::size_t>(g->handle)), mouse.localPos(), camera, pixelsPerUnit);
  return keyDrag(*this, g->key, g->anchor, mouse.localPos(), camera, pixelsPerUnit, scene.keys.at(static_cast<std::size_t>(g->key)).rotation.quaternion(),
                 scene.projection);
}

bool ViewWidget::eventFilter(QObject* watched, QEvent* event) {
  if (watched != embeddedOpenGLWindow()) return QVTKOpenGLStereoWidget::eventFilter(watched, event);
  const auto type = event->type();
  if (type == QEvent::KeyPress && (view_ == ViewKind::S3 || view_ == ViewKind::Body) && renderers_.scene) {
    auto* key = static_cast<QKeyEvent*>(event);
    if (key->key() != Qt::Key_Left && key->key() != Qt::Key_Right && key->key() != Qt::Key_Up && key->key() != Qt::Key_Down) return false;
    nudgeKey(*key);
    return true;
  }
  if (type != QEvent::MouseButtonPress && type != QEvent::MouseMove && type != QEvent::MouseButtonRelease) return false;
  auto* mouse = static_cast<QMouseEvent*>(event);
  if (type == QEvent::MouseMove && mouse->buttons() == Qt::NoButton) {
    hover(mouse->localPos());
    return false;
  }
  // A click (press and release in one place) on a sample picks it; a drag moves what it holds.
  if (type == QEvent::MouseButtonPress) clickAt_ = mouse->localPos();
  if (type == QEvent::MouseButtonRelease && clickAt_ && !drag_ && (mouse->localPos() - *clickAt_).manhattanLength() < 4) {
    clickAt_.reset();
    pick(mouse->localPos());
    return false;
  }
  if (type == QEvent::MouseButtonPress) {
    drag_ = startDrag(*mouse);
    // A refused Shift+drag is taken too: VTK's camera must not turn instead.
    return drag_ || (view_ == ViewKind::S3 && mouse->modifiers() == Qt::ShiftModifier && mouse->button() == Qt::LeftButton);
  }
  if (!drag_) return false;
  const bool finished = type == QEvent::MouseButtonRelease;
  // Released before the signal goes out: a handler that opens another scene finds no drag.
  std::unique_ptr<DragGesture> drag = finished ? std::move(drag_) : nullptr;
  (drag ? drag : drag_)->moveTo(mouse->localPos(), finished);
  return true;
}

void ViewWidget::setOnScreen(bool onScreen) {
  if (onScreen_ == onScreen) return;
  onScreen_ = onScreen;
  if (!onScreen) return;
  // Back on the screen: up to date once the tab has been laid out.
  QTimer::singleShot(0, this, [this] {
    if (stale_) rebuild();
    else if (smoothingDue_) smooth_.start();
  });
}

void ViewWidget::showEvent(QShowEvent* event) {
  QVTKOpenGLStereoWidget::showEvent(event);
  // While it is being shown the view may not have a visible region yet: brought up to date just
  // after, once it has.
  QTimer::singleShot(0, this, [this] {
    if (stale_) rebuild();
    else if (smoothingDue_) smooth_.start();
  });
}

void ViewWidget::resizeEvent(QResizeEvent* event) {
  QVTKOpenGLStereoWidget::resizeEvent(event);
  // Laid out for the new size; VTK draws it when the resized window is painted.
  rebuild(false);
}

std::pair<int, int> ViewWidget::pipelineSize() const {
  const double ratio = devicePixelRatioF();
  return {std::max(64, static_cast<int>(width() * ratio)), std::max(64, static_cast<int>(height() * ratio))};
}

bool ViewWidget::isDrawn() const {
  if (!scene_ || stale_ || !isOnScreen() || !embeddedOpenGLWindow()->isExposed() || drawnBuild_ != builds_) return false;
  const auto [width, height] = pipelineSize();
  const viz::FigureLayout& shown = figureView_.layout();
  return shown.width == width && shown.height == height && drawnSize_[0] == width && drawnSize_[1] == height;
}

bool ViewWidget::isResting() const { return isDrawn() && drawnSmooth_ && !smooth_.isActive() && !smoothingDue_; }

void ViewWidget::followCamera() {
  if (!renderers_.scene || figure_.charts.size() > 0) return;
  vtkCamera* camera = renderers_.scene->GetActiveCamera();
  if (camera->GetMTime() == cameraStamp_) return;
  const auto [width, height] = pipelineSize();
  // Through the camera the student is turning.
  viz::ViewLayoutOptions page = pageOptions();
  page.keepCamera = true;
  figureView_.update(figure_, width, height, page);
  cameraStamp_ = camera->GetMTime();
}

viz::ViewLayoutOptions ViewWidget::pageOptions() const {
  // The window's text size, however large or small the view; never under 11 points.
  return viz::ViewLayoutOptions{userCamera_ || dragHoldsCamera_, 11 * devicePixelRatioF(), windowTextPixels(*this), teaching_};
}

viz::ViewOptions ViewWidget::figureOptions() const {
  const auto [width, height] = pipelineSize();
  viz::ViewOptions options = viz::ViewOptions::of(scene_->scene(), double(width) / height);
  options.time = time_;
  options.theme = theme_;
  options.highlight = highlight_;
  // The figure is framed for the plot the window's text leaves it.
  const viz::ViewLayoutOptions page = pageOptions();
  options.pageHeight = height;
  options.minTextPixels = page.minTextPixels;
  options.textPixels = page.textPixels;
  options.keepCaption = page.keepCaption;
  return options;
}

void ViewWidget::rebuild(bool render) {
  if (!scene_) return;
  // A view behind another tab is brought up to date when it is shown.
  if (!isOnScreen()) {
    stale_ = true;
    return;
  }
  stale_ = false;
  // The renderers are laid out for the widget's size in device pixels.
  const auto [width, height] = pipelineSize();
  const viz::ViewOptions options = figureOptions();
  const viz::ViewLayoutOptions layoutOptions = pageOptions();
  try {
    figure_ = viz::buildFigure(*scene_, view_, options);
  } catch (const InvalidInput& e) {
    // Say in the view why it is empty.
    figure_ = {};
    figure_.theme = theme_;
    figure_.title = viewName(view_) + " view";
    figure_.notes = {e.what()};
  }
  // A drag's own edits keep the caption the drag began with, so the page does not reflow under
  // the pointer (an edited scene's caption is another text); the caption follows at the release.
  if (dragHoldsCamera_ && heldCaption_) {
    figure_.caption = heldCaption_->caption;
    figure_.captionNumbers = heldCaption_->numbers;
  } else {
    heldCaption_ = HeldCaption{figure_.caption, figure_.captionNumbers};
  }
  figureView_.update(figure_, width, height, layoutOptions);
  renderers_ = figureView_.renderers();
  ++builds_;
  cameraStamp_ = renderers_.scene->GetActiveCamera()->GetMTime();
  renderers_.scene->UseFXAAOff();
  smooth_.start();
  viz::showRenderers(window_, renderers_);
  // The camera's style, now that there is a renderer for it to turn (the charts are not turned).
  if (auto* style = vtkInteractorStyle::SafeDownCast(style_)) style->SetDefaultRenderer(renderers_.scene);
  vtkInteractorObserver* wanted = view_ == ViewKind::Plots ? nullptr : vtkInteractorObserver::SafeDownCast(style_);
  if (interactor()->GetInteractorStyle() != wanted) interactor()->SetInteractorStyle(wanted);
  // New data needs an explicit render: Qt's paint only re-blits VTK's framebuffer.
  if (render) renderWindow()->Render();
}

}  // namespace quatviz::gui
