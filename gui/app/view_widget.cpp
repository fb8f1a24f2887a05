#include "view_widget.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "quatviz/viz/plots.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::gui {

ViewWidget::ViewWidget(ViewKind view, QWidget* parent)
    : QVTKOpenGLNativeWidget(parent), view_(view), window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()) {
  setRenderWindow(window_);
  window_->SetMultiSamples(4);
  if (view_ != ViewKind::Plots) {
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    interactor()->SetInteractorStyle(style);
    // Remember the camera once the student has moved it.
    vtkNew<vtkCallbackCommand> moved;
    moved->SetClientData(this);
    moved->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      auto* widget = static_cast<ViewWidget*>(self);
      if (!widget->renderers_.scene) return;
      widget->userCamera_ = vtkSmartPointer<vtkCamera>::New();
      widget->userCamera_->DeepCopy(widget->renderers_.scene->GetActiveCamera());
    });
    style->AddObserver(vtkCommand::EndInteractionEvent, moved);
  }
  setMinimumSize(240, 180);
}

void ViewWidget::show(const Scene& scene, double t, const viz::Theme& theme) {
  scene_ = &scene;
  time_ = t;
  theme_ = theme;
  rebuild();
}

void ViewWidget::resetCamera() {
  userCamera_ = nullptr;
  rebuild();
}

void ViewWidget::resizeEvent(QResizeEvent* event) {
  QVTKOpenGLNativeWidget::resizeEvent(event);
  rebuild();
}

void ViewWidget::rebuild() {
  if (!scene_) return;
  // The renderers are laid out for the widget's size in device pixels.
  const double ratio = devicePixelRatioF();
  const int width = std::max(64, static_cast<int>(this->width() * ratio));
  const int height = std::max(64, static_cast<int>(this->height() * ratio));
  viz::ViewOptions options = viz::ViewOptions::of(*scene_, double(width) / height);
  options.time = time_;
  options.theme = theme_;
  try {
    if (view_ == ViewKind::Plots) {
      figure_ = viz::plotsFrame(*scene_, options);
      renderers_ = viz::buildRenderers(figure_, width, height, ratio);
      const viz::Overlay overlay = viz::layoutOverlay(figure_, width, height, ratio);
      renderers_.scene = viz::chartRenderer(viz::buildCharts(*scene_, options), theme_, overlay.plot, width, height, ratio);
      figure_ = {};
    } else {
      figure_ = viz::buildFigure(*scene_, view_, options);
      renderers_ = viz::buildRenderers(figure_, width, height, ratio);
      if (userCamera_) renderers_.scene->GetActiveCamera()->DeepCopy(userCamera_);
    }
  } catch (const InvalidInput& e) {
    // Say in the view why it is empty.
    figure_ = {};
    figure_.theme = theme_;
    figure_.title = viewName(view_) + " view";
    figure_.notes = {e.what()};
    renderers_ = viz::buildRenderers(figure_, width, height, ratio);
  }
  viz::showRenderers(window_, renderers_);
  if (view_ != ViewKind::Plots) interactor()->SetInteractorStyle(interactor()->GetInteractorStyle());
  renderWindow()->Render();
}

}  // namespace quatviz::gui
