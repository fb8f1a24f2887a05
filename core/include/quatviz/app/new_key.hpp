#pragma once
/// @file new_key.hpp
/// @brief The key a front-end appends when asked for one more: never equal to the last, so the
/// natural way of building a path (add, add, delete) does not make coinciding keys.

#include <vector>

#include "quatviz/conversions.hpp"

namespace quatviz::app {

/// The new key's turn from the last one: the last segment's turn again, kept within
/// [kNewKeyLeastTurn, kNewKeyMostTurn] degrees, or kNewKeyLeastTurn degrees about a tilted axis
/// when the last two keys are the same rotation.
inline constexpr double kNewKeyLeastTurn = 30, kNewKeyMostTurn = 90;

/// The rotation after `keys` (at least one): the last key turned on as the path was turning.
inline Quaternion<double> nextKeyRotation(const std::vector<Quaternion<double>>& keys) {
  const Quaternion<double> last = keys.back().normalized();
  Vector3<double> axis(1, 2, 3);
  double degrees = kNewKeyLeastTurn;
  if (keys.size() >= 2) {
    // The turn from the key before to the last, in the world frame, the short way.
    Quaternion<double> step = last * keys[keys.size() - 2].normalized().conjugate();
    if (step.s() < 0) step = -step;
    const AxisAngle<double> turn = axisAngleFromQuaternion(step);
    if (turn.angle.degrees() > 1e-6) {
      axis = turn.axis;
      degrees = std::clamp(turn.angle.degrees(), kNewKeyLeastTurn, kNewKeyMostTurn);
    }
  }
  return (quaternionFromAxisAngle<double>(axis, Angle<double>::degrees(degrees)) * last).normalized();
}

}  // namespace quatviz::app
