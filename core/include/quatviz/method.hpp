#pragma once
/// @file method.hpp
/// @brief The names of the interpolation methods, as the CLI and scene files spell them.

#include <string>
#include <string_view>
#include <vector>

#include "quatviz/axis_order.hpp"

namespace quatviz {

enum class MethodKind {
  // Two-key methods (applied segment by segment to more keys).
  Lerp, Nlerp, Slerp, SlerpPower, AxisAngle, Euler, Fixed, Matrix, Incremental,
  // Curves through all keys at once.
  PiecewiseSlerp, Squad, Bezier, BSpline,
  // The space-time optimum through all keys (least squared angular acceleration, free ends).
  SpaceTime,
};

/// @brief An interpolation method; Euler and fixed methods carry their axis order.
struct Method {
  MethodKind kind = MethodKind::Slerp;
  AxisOrder order = AxisOrder(Axis::X, Axis::Y, Axis::Z);

  /// Parses `lerp nlerp slerp slerp-power axis-angle euler:ORDER fixed:ORDER matrix incremental` and the
  /// curves `piecewise-slerp squad bezier bspline spacetime`;
  /// throws InvalidInput naming the bad part.
  static Method parse(std::string_view text);
  /// The spelling parse() accepts, e.g. "euler:ZYX".
  std::string name() const;
  /// True for the methods that work on quaternions and so have a shortest/longest arc.
  bool usesQuaternionSign() const;
  /// True for the curves built over all keys at once (piecewise-slerp, squad, bezier, bspline).
  bool isCurve() const;
  bool operator==(const Method& other) const;

  /// The methods a comparison offers, in menu order: every two-key method (Euler and fixed in
  /// the lecture's XYZ order), then the curves.
  static const std::vector<Method>& all();
};

/// The spellings accepted by Method::parse, for help texts and error messages.
std::string methodSpellings();

}  // namespace quatviz
