#include "drag_gestures.hpp"

#include <cmath>

#include "quatviz/arcball.hpp"
#include "view_widget.hpp"

namespace quatviz::gui {

namespace {

/// While a drag's signal is out: the edits it makes are shown through the camera it began with.
class ShowingDrag {
 public:
  explicit ShowingDrag(ViewWidget& view) : view_(view) { view_.setShowingDrag(true); }
  ~ShowingDrag() { view_.setShowingDrag(false); }
  ShowingDrag(const ShowingDrag&) = delete;
  ShowingDrag& operator=(const ShowingDrag&) = delete;

 private:
  ViewWidget& view_;
};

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
    const ShowingDrag showing(view_);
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
    const ShowingDrag showing(view_);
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
  const viz::CameraSpec& camera() const { return camera_; }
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
      : PlaneDrag(view, start, camera, pixelsPerUnit), key_(key), anchor_(anchor), before_(before), projection_(projection),
        nearSide_(anchor.dot(camera.direction) >= 0) {}
  void moveTo(const QPointF& at, bool finished) override {
    const Vector3<double> point = anchor_ + offset(at);
    const ShowingDrag showing(view_);
    try {
      emit view_.keyDragged(key_, projection_.kind == ProjectionKind::Hopf ? liftHopf(onHopfSphere(point), before_, projection_) : inverseProject(point, projection_),
                            finished);
    } catch (const InvalidInput& e) {
      emit view_.keyDragRefused(QString::fromStdString(e.what()));
    }
  }

 private:
  /// The Hopf map puts every rotation on the unit sphere (where it takes the reference axis): the
  /// point under the pointer is where the line of sight through `point` meets the sphere, on the
  /// side the key was grabbed on, so the key stays under the pointer. A line of sight that misses
  /// the sphere (the pointer outside its outline) meets no rotation.
  Vector3<double> onHopfSphere(const Vector3<double>& point) const {
    const Vector3<double> toViewer = camera().direction.normalized();
    const Vector3<double> across = point - toViewer * point.dot(toViewer);
    const double depth2 = 1 - across.squaredNorm();
    if (depth2 < 0) {
      throw InvalidInput("outside the sphere: the Hopf map puts every rotation on the sphere (where it takes the reference axis), so a point off its outline is no rotation");
    }
    return across + toViewer * ((nearSide_ ? 1 : -1) * std::sqrt(depth2));
  }

 private:
  int key_;
  Vector3<double> anchor_;
  Quaternion<double> before_;
  Projection projection_;
  /// The key was grabbed on the half of the Hopf sphere facing the viewer.
  bool nearSide_;
};

class HandleDrag final : public PlaneDrag {
 public:
  HandleDrag(ViewWidget& view, int handle, const Vector3<double>& to, const QPointF& start, const viz::CameraSpec& camera, double pixelsPerUnit)
      : PlaneDrag(view, start, camera, pixelsPerUnit), handle_(handle), to_(to) {}
  void moveTo(const QPointF& at, bool finished) override {
    const ShowingDrag showing(view_);
    emit view_.handleDragged(handle_, to_ + offset(at), finished);
  }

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
