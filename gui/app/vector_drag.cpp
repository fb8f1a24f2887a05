#include "vector_drag.hpp"

#include <QPointF>
#include <cmath>

#include "drag_gestures.hpp"
#include "view_widget.hpp"

namespace quatviz::gui {

Ray pointerRay(const viz::CameraSpec& camera, const viz::Rect& plot, double x, double y) {
  // The inverse of the layout's ScreenProjection: the same axes and scale.
  const Vector3<double> toViewer = camera.direction.normalized();
  const Vector3<double> right = camera.viewUp.cross(toViewer).normalized();
  const Vector3<double> up = toViewer.cross(right);
  const double pixelsPerUnit = plot.height / (2 * camera.halfHeight);
  const double across = (x - (plot.x + plot.width / 2)) / pixelsPerUnit, upward = ((plot.y + plot.height / 2) - y) / pixelsPerUnit;
  return {camera.focalPoint + right * across + up * upward, -toViewer};
}

Vector3<double> spherePointUnder(const Ray& ray, const Vector3<double>& centre, double radius) {
  const Vector3<double> d = ray.direction.normalized();
  // The ray's closest approach to the centre, as an offset from it square to the ray.
  const Vector3<double> w = ray.origin - centre;
  const Vector3<double> offset = w - w.dot(d) * d;
  const double reach = offset.norm();
  if (reach <= radius) return centre + offset - std::sqrt(radius * radius - reach * reach) * d;
  return centre + offset * (radius / reach);
}

bool grabsVector(const viz::FigureLayout& layout, const Vector3<double>& v, const std::string& text, double x, double y, double slack) {
  for (const auto& g : layout.glyphs) {
    if ((g.anchor - v).norm() <= 1e-12 && std::hypot(g.x - x, g.y - y) <= g.size / 2 + slack) return true;
  }
  for (const auto& t : layout.texts) {
    const viz::Rect& b = t.box;
    if (t.text == text && x >= b.x - slack && x <= b.right() + slack && y >= b.y - slack && y <= b.bottom() + slack) return true;
  }
  return false;
}

namespace {

class VectorDrag final : public DragGesture {
 public:
  VectorDrag(ViewWidget& view, const QPointF& start, const viz::CameraSpec& camera, const viz::Rect& plot)
      : view_(view), camera_(camera), plot_(plot), start_(start) {}
  void moveTo(const QPointF& at, bool finished) override {
    // A press and release where v is moves nothing (and makes no step of undo).
    moved_ = moved_ || at != start_;
    if (!moved_) return;
    // The page is laid out in device pixels.
    const double ratio = view_.devicePixelRatioF();
    // The drag's own edits are shown through the camera it began with.
    view_.setShowingDrag(true);
    emit view_.vectorDragged(spherePointUnder(pointerRay(camera_, plot_, at.x() * ratio, at.y() * ratio)), finished);
    view_.setShowingDrag(false);
  }

 private:
  ViewWidget& view_;
  viz::CameraSpec camera_;
  viz::Rect plot_;
  QPointF start_;
  bool moved_ = false;
};

}  // namespace

std::unique_ptr<DragGesture> vectorDrag(ViewWidget& view, const QPointF& start, const viz::CameraSpec& camera, const viz::Rect& plot) {
  return std::make_unique<VectorDrag>(view, start, camera, plot);
}

}  // namespace quatviz::gui
