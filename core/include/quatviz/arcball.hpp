#pragma once
/// @file arcball.hpp
/// @brief Shoemake's arcball (Graphics Interface 1992): dragging the mouse across a view turns
/// the object as if the view held a glass ball. Points of the view are put on the unit sphere;
/// a drag from a to b is the rotation q = b a* = [a . b, a x b], by twice the arc from a to b, so
/// that drags compose like the arcs do and a drag across the ball's rim turns by 360 degrees.

#include "quatviz/quaternion.hpp"

namespace quatviz {

/// The point of the ball under view point (x, y), the ball's centre at 0 and its rim at radius 1
/// (x to the right, y up, z toward the viewer). Outside the rim: the nearest rim point.
template <typename S>
Vector3<S> arcballPoint(S x, S y) {
  if (!std::isfinite(x) || !std::isfinite(y)) throw InvalidInput("arcball: the view point must be finite");
  const S r2 = x * x + y * y;
  if (r2 > S(1)) {
    const S r = std::sqrt(r2);
    return Vector3<S>(x / r, y / r, S(0));
  }
  return Vector3<S>(x, y, std::sqrt(S(1) - r2));
}

/// The rotation of a drag from ball point a to ball point b (unit vectors): [a . b, a x b].
template <typename S>
Quaternion<S> arcballRotation(const Vector3<S>& a, const Vector3<S>& b) {
  return Quaternion<S>(a.dot(b), a.cross(b)).normalized();
}

}  // namespace quatviz
