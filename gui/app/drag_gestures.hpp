#pragma once
// The drags of a view, one object each: made when the button goes down (with everything the
// drag is measured against -- the camera, the scale, the value grabbed -- fixed then), told where
// the pointer is at every move, finished on the release. Each emits its view's signal with the
// value of the whole drag so far, so that every step shows at once and the drag is one step of
// undo.
#include <QPointF>
#include <memory>

#include "quatviz/projection.hpp"
#include "quatviz/viz/figure.hpp"

namespace quatviz::gui {

class ViewWidget;

class DragGesture {
 public:
  virtual ~DragGesture() = default;
  /// The pointer at `at` (widget coordinates); `finished` on the release.
  virtual void moveTo(const QPointF& at, bool finished) = 0;
};

/// Ctrl+drag on the body view: Shoemake's arcball over a ball of `radius` points about `centre`,
/// in the camera's axes (x right, y up, z toward the viewer). Emits arcballDragged.
std::unique_ptr<DragGesture> arcballDrag(ViewWidget& view, const QPointF& start, const QPointF& centre, double radius,
                                         const viz::CameraSpec& camera);

/// Shift+drag on the S^3 view: the stereographic pole turned in 4D like a trackball, a drag
/// across `reach` points turning S^3 by 90 degrees. Emits poleDragged.
std::unique_ptr<DragGesture> poleDrag(ViewWidget& view, const QPointF& start, const Quaternion<double>& pole, const viz::CameraSpec& camera,
                                      double reach);

/// A key's circle dragged on the S^3 view: moved in the screen plane through the key's `anchor`
/// and mapped back to S^3 through `projection` (the Hopf view moves the key's image of its axis to
/// where the line of sight through the pointer meets the sphere, keeping its place on the fibre
/// from `before`). Emits keyDragged, or keyDragRefused where a point cannot be mapped back (in the
/// Hopf view: off the sphere's outline).
std::unique_ptr<DragGesture> keyDrag(ViewWidget& view, int key, const Vector3<double>& anchor, const QPointF& start, const viz::CameraSpec& camera,
                                     double pixelsPerUnit, const Quaternion<double>& before, const Projection& projection);

/// A handle dragged on the rbf view: moved in the screen plane from where it was moved to,
/// `to`. Emits handleDragged.
std::unique_ptr<DragGesture> handleDrag(ViewWidget& view, int handle, const Vector3<double>& to, const QPointF& start,
                                        const viz::CameraSpec& camera, double pixelsPerUnit);

}  // namespace quatviz::gui
