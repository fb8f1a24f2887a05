#pragma once
// The rotate view's vector v dragged on its unit sphere: the point of the sphere under the pointer,
// found by casting the pointer's ray through the view's camera (a parallel projection). The
// geometry is plain functions of the camera and the page, testable without a window.
#include <memory>
#include <optional>
#include <string>

#include "quatviz/viz/figure.hpp"
#include "quatviz/viz/layout.hpp"

class QPointF;

namespace quatviz::gui {

class DragGesture;
class ViewWidget;

/// A ray: the points origin + s direction, direction a unit vector away from the viewer.
struct Ray {
  Vector3<double> origin;
  Vector3<double> direction;
};

/// The ray through the page point (x, y) (pixels of the laid-out page, y down) of a view seen
/// through `camera` in the plot area `plot`: every point it passes draws at (x, y).
Ray pointerRay(const viz::CameraSpec& camera, const viz::Rect& plot, double x, double y);

/// Where the ray meets the sphere of `radius` about `centre` first (on the side toward the
/// viewer); where it misses the sphere, the point of the sphere's outline nearest the ray (the
/// silhouette seen from the camera), so a drag past the edge goes round to the back.
Vector3<double> spherePointUnder(const Ray& ray, const Vector3<double>& centre = Vector3<double>::Zero(), double radius = 1);

/// The glyph marking the point `v` (its anchor within 1e-12), or the label `text` (its box), under
/// the page point (x, y) within `slack` pixels: what a drag of v grabs.
bool grabsVector(const viz::FigureLayout& layout, const Vector3<double>& v, const std::string& text, double x, double y, double slack);

/// A drag of v on the rotate view, grabbed at `start` (widget coordinates): at every move, the
/// point of the unit sphere under the pointer through the camera and plot area fixed when it was
/// grabbed. Emits vectorDragged; a press and release in one place emits nothing.
std::unique_ptr<DragGesture> vectorDrag(ViewWidget& view, const QPointF& start, const viz::CameraSpec& camera, const viz::Rect& plot);

}  // namespace quatviz::gui
