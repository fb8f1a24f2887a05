#include "drag_gestures.hpp"

#include <cmath>

#include "quatviz/arcball.hpp"
#include "view_widget.hpp"

namespace quatviz::gui {

namespace {

/// The camera's right and up in world axes.
std::pair<Vector3<double>, Vector3<double>> screenAxes(const viz::CameraSpec& camera) {
  const Vector3<double> right = camera.viewUp.cross(camera.direction).normalized();
  return {right, camera.direction.cross(right).normalized()};
}

class ArcballDrag final : public DragGesture {
 public:
  ArcballDrag(ViewWidget& view, const QPointF& start, const QPointF& centre, double radius, const viz::CameraSpec& camera)
      : view_(view), centre_(centre), radius_(radius), start_(ballPoint(start)) {
    const Vector3<double> toViewer = camera.direction.normalized();  // the direction is toward the camera
    toWorld_.col(0) = camera.viewUp.normalized().cross(toViewer).normalized();
    toWorld_.col(1) = toViewer.cross(toWorld_.col(0));
    toWorld_.col(2) = toViewer;
  }
  void moveTo(const QPointF& at, bool finished) override {
    const Vector3<double> end = ballPoint(at);
    // The turn from where the drag started, so every step of it shows at once.
    const Quaternion<double> local = (end - start_).norm() < 1e-12 ? Quaternion<double>() : arcballRotation(start_, end);
    emit view_.arcballDragged(Quaternion<double>(local.w(), toWorld_ * local.v()), finished);
  }

 private:
  Vector3<double> ballPoint(const QPointF& at) const {
    return arcballPoint((at.x() - centre_.x()) / radius_, (centre_.y() - at.y()) / radius_);
  }
  ViewWidget& view_;
  QPointF centre_;
  double radius_;
  Vector3<double> start_;
  Matrix3<double> toWorld_;
};

class PoleDrag final : public DragGesture {
 public:
  PoleDrag(ViewWidget& view, const QPointF& start, const Quaternion<double>& pole, const viz::CameraSpec& camera, double reach)
      : view_(view), start_(start), pole_(pole), camera_(camera), reach_(std::max(1.0, reach)) {}
  void moveTo(const QPointF& at, bool finished) override {
    // By left multiplication (a rotation of R^4), about the axis square to the drag and to the
    // line of sight.
    const QPointF moved = at - start_;
    const double angle = std::hypot(moved.x(), moved.y()) / reach_ * (M_PI / 2);
    const auto [right, up] = screenAxes(camera_);
    const Vector3<double> across = right * moved.x() - up * moved.y();
    Quaternion<double> pole = pole_;
    if (angle > 0 && across.norm() > 0) {
      const Vector3<double> axis = camera_.direction.cross(across).normalized();
      pole = (Quaternion<double>(std::cos(angle / 2), axis * std::sin(angle / 2)) * pole_).normalized();
    }
    emit view_.poleDragged(pole, finished);
  }

 private:
  ViewWidget& view_;
  QPointF start_;
  Quaternion<double> pole_;
  viz::CameraSpec camera_;
  double reach_;
};

/// A point dragged in the screen plane, at the scale it was grabbed at.
class PlaneDrag : public DragGesture {
 protected:
  PlaneDrag(ViewWidget& view, const QPointF& start, const viz::CameraSpec& camera, double pixelsPerUnit)
      : view_(view), start_(start), camera_(camera), pixelsPerUnit_(pixelsPerUnit) {}
  /// How far the pointer has moved from the start, in world units.
  Vector3<double> offset(const QPointF& at) const {
    const QPointF moved = (at - start_) * view_.devicePixelRatioF();
    const auto [right, up] = screenAxes(camera_);
    return (right * moved.x() - up * moved.y()) / pixelsPerUnit_;
  }
  ViewWidget& view_;

 private:
  QPointF start_;
  viz::CameraSpec camera_;
  double pixelsPerUnit_;
};

class KeyDrag final : public PlaneDrag {
 public:
  KeyDrag(ViewWidget& view, int key, const Vector3<double>& anchor, const QPointF& start, const viz::CameraSpec& camera, double pixelsPerUnit,
          const Quaternion<double>& before, const Projection& projection)
      : PlaneDrag(view, start, camera, pixelsPerUnit), key_(key), anchor_(anchor), before_(before), projection_(projection) {}
  void moveTo(const QPointF& at, bool finished) override {
    const Vector3<double> point = anchor_ + offset(at);
    try {
      emit view_.keyDragged(key_, projection_.kind == ProjectionKind::Hopf ? liftHopf(point, before_, projection_) : inverseProject(point, projection_),
                            finished);
    } catch (const InvalidInput& e) {
      emit view_.keyDragRefused(QString::fromStdString(e.what()));
    }
  }

 private:
  int key_;
  Vector3<double> anchor_;
  Quaternion<double> before_;
  Projection projection_;
};

class HandleDrag final : public PlaneDrag {
 public:
  HandleDrag(ViewWidget& view, int handle, const Vector3<double>& to, const QPointF& start, const viz::CameraSpec& camera, double pixelsPerUnit)
      : PlaneDrag(view, start, camera, pixelsPerUnit), handle_(handle), to_(to) {}
  void moveTo(const QPointF& at, bool finished) override { emit view_.handleDragged(handle_, to_ + offset(at), finished); }

 private:
  int handle_;
  Vector3<double> to_;
};

}  // namespace

std::unique_ptr<DragGesture> arcballDrag(ViewWidget& view, const QPointF& start, const QPointF& centre, double radius,
                                         const viz::CameraSpec& camera) {
  return std::make_unique<ArcballDrag>(view, start, centre, radius, camera);
}

std::unique_ptr<DragGesture> poleDrag(ViewWidget& view, const QPointF& start, const Quaternion<double>& pole, const viz::CameraSpec& camera,
                                      double reach) {
  return std::make_unique<PoleDrag>(view, start, pole, camera, reach);
}

std::unique_ptr<DragGesture> keyDrag(ViewWidget& view, int key, const Vector3<double>& anchor, const QPointF& start, const viz::CameraSpec& camera,
                                     double pixelsPerUnit, const Quaternion<double>& before, const Projection& projection) {
  return std::make_unique<KeyDrag>(view, key, anchor, start, camera, pixelsPerUnit, before, projection);
}

std::unique_ptr<DragGesture> handleDrag(ViewWidget& view, int handle, const Vector3<double>& to, const QPointF& start,
                                        const viz::CameraSpec& camera, double pixelsPerUnit) {
  return std::make_unique<HandleDrag>(view, handle, to, start, camera, pixelsPerUnit);
}

}  // namespace quatviz::gui
