#pragma once
/// @file position_curve.hpp
/// @brief Position curves through keyframe positions, every one stored as cubic Bezier segments:
/// linear, cubic Bezier, Hermite, Catmull-Rom (uniform and centripetal), Kochanek-Bartels.
/// The parameter u runs over [0, 1], each of the n segments taking an equal share.

#include <vector>

#include "quatviz/quaternion.hpp"

namespace quatviz {

/// @brief A parametric curve P(u), u in [0, 1], with its derivative: what arc length is computed on.
template <typename S>
class ParametricCurve {
 public:
  virtual ~ParametricCurve() = default;
  virtual Vector3<S> position(S u) const = 0;
  virtual Vector3<S> derivative(S u) const = 0;
};

template <typename S>
class PositionCurve : public ParametricCurve<S> {
 public:
  /// Straight segments between consecutive points, at constant speed along each.
  static PositionCurve linear(const std::vector<Vector3<S>>& points) {
    requirePoints(points, 2, "a linear curve");
    PositionCurve c;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const Vector3<S> d = points[i + 1] - points[i];
      c.addSegment(points[i], points[i] + d / S(3), points[i] + d * (S(2) / S(3)), points[i + 1]);
    }
    return c;
  }

  /// Cubic Bezier segments from 3n + 1 control points (each segment's end is the next one's start).
  static PositionCurve bezier(const std::vector<Vector3<S>>& control) {
    requirePoints(control, 4, "a cubic Bezier curve");
    if ((control.size() - 1) % 3 != 0) {
      throw InvalidInput("a cubic Bezier curve needs 3n + 1 control points, got " + std::to_string(control.size()));
    }
    PositionCurve c;
    for (std::size_t i = 0; i + 3 < control.size(); i += 3) c.addSegment(control[i], control[i + 1], control[i + 2], control[i + 3]);
    return c;
  }

  /// Hermite segments: each point with its tangent dP/du' in the segment's own parameter u' in [0, 1].
  static PositionCurve hermite(const std::vector<Vector3<S>>& points, const std::vector<Vector3<S>>& tangents) {
    requirePoints(points, 2, "a Hermite curve");
    if (tangents.size() != points.size()) throw InvalidInput("a Hermite curve needs one tangent per point");
    requirePoints(tangents, 2, "a Hermite curve's tangents");
    PositionCurve c;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      c.addSegment(points[i], points[i] + tangents[i] / S(3), points[i + 1] - tangents[i + 1] / S(3), points[i + 1]);
    }
    return c;
  }

  /// Catmull-Rom through every point. alpha = 0 is the uniform spline (tangent (p_i+1 - p_i-1)/2),
  /// alpha = 0.5 the centripetal one (knots spaced by |p_i+1 - p_i|^alpha, no cusps or
  /// self-intersections within a segment). End condition: reflected phantom points
  /// p_-1 = 2 p_0 - p_1 and p_n+1 = 2 p_n - p_n-1. Centripetal needs distinct consecutive points.
  static PositionCurve catmullRom(const std::vector<Vector3<S>>& points, S alpha = S(0)) {
    requirePoints(points, 2, "a Catmull-Rom curve");
    if (!(alpha >= S(0) && alpha <= S(1))) throw InvalidInput("Catmull-Rom alpha must be in [0, 1]");
    const std::size_t n = points.size();
    std::vector<Vector3<S>> p;
    p.push_back(S(2) * points[0] - points[1]);
    p.insert(p.end(), points.begin(), points.end());
    p.push_back(S(2) * points[n - 1] - points[n - 2]);
    std::vector<S> knot{S(0)};
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const S gap = alpha == S(0) ? S(1) : std::pow((p[i + 1] - p[i]).norm(), alpha);
      if (!(gap > S(0))) throw InvalidInput("centripetal Catmull-Rom needs distinct consecutive points (point " + std::to_string(i) + ")");
      knot.push_back(knot.back() + gap);
    }
    // Velocity dP/dknot at p[j] (Barry-Goldman), then scaled to each segment's parameter.
    auto velocity = [&](std::size_t j) -> Vector3<S> {
      return (p[j] - p[j - 1]) / (knot[j] - knot[j - 1]) - (p[j + 1] - p[j - 1]) / (knot[j + 1] - knot[j - 1]) +
             (p[j + 1] - p[j]) / (knot[j + 1] - knot[j]);
    };
    PositionCurve c;
    for (std::size_t j = 1; j + 2 < p.size(); ++j) {
      const S h = knot[j + 1] - knot[j];
      c.addSegment(p[j], p[j] + velocity(j) * (h / S(3)), p[j + 1] - velocity(j + 1) * (h / S(3)), p[j + 1]);
    }
    return c;
  }

  /// Kochanek-Bartels (TCB): tension, continuity and bias in [-1, 1]; all zero is uniform
  /// Catmull-Rom. Same end condition as catmullRom().
  static PositionCurve kochanekBartels(const std::vector<Vector3<S>>& points, S tension, S continuity, S bias) {
    requirePoints(points, 2, "a Kochanek-Bartels curve");
    for (S v : {tension, continuity, bias}) {
      if (!(v >= S(-1) && v <= S(1))) throw InvalidInput("Kochanek-Bartels tension, continuity and bias must be in [-1, 1]");
    }
    const std::size_t n = points.size();
    auto at = [&](long i) -> Vector3<S> {
      if (i < 0) return S(2) * points[0] - points[1];
      if (i >= long(n)) return S(2) * points[n - 1] - points[n - 2];
      return points[static_cast<std::size_t>(i)];
    };
    const S t = tension, c = continuity, b = bias;
    PositionCurve curve;
    for (long i = 0; i + 1 < long(n); ++i) {
      // Outgoing tangent at i, incoming tangent at i + 1.
      const Vector3<S> out = (S(1) - t) * (S(1) + b) * (S(1) + c) / S(2) * (at(i) - at(i - 1)) +
                             (S(1) - t) * (S(1) - b) * (S(1) - c) / S(2) * (at(i + 1) - at(i));
      const Vector3<S> in = (S(1) - t) * (S(1) + b) * (S(1) - c) / S(2) * (at(i + 1) - at(i)) +
                            (S(1) - t) * (S(1) - b) * (S(1) + c) / S(2) * (at(i + 2) - at(i + 1));
      curve.addSegment(at(i), at(i) + out / S(3), at(i + 1) - in / S(3), at(i + 1));
    }
    return curve;
  }

  std::size_t segmentCount() const { return segments_.size(); }
  /// The four Bezier control points of segment i.
  const std::array<Vector3<S>, 4>& segment(std::size_t i) const { return segments_.at(i); }

  /// The segment holding u and the local parameter in it.
  std::pair<std::size_t, S> locate(S u) const {
    const S n = S(segments_.size());
    const S x = std::clamp(u, S(0), S(1)) * n;
    const std::size_t i = std::min(static_cast<std::size_t>(x), segments_.size() - 1);
    return {i, x - S(i)};
  }

  Vector3<S> position(S u) const override {
    const auto [i, v] = locate(u);
    return segmentPosition(i, v);
  }

  /// dP/du (u over the whole curve, so n times the segment's own derivative).
  Vector3<S> derivative(S u) const override {
    const auto [i, v] = locate(u);
    return segmentDerivative(i, v) * S(segments_.size());
  }

  /// Segment i at its own parameter v in [0, 1]. Near u = 1 a double resolves only steps of
  /// about 1e-16 in u, a whole segment on a curve of 1e5; in v it resolves 1e-16 of one segment.
  Vector3<S> segmentPosition(std::size_t i, S v) const {
    const auto& p = segments_[i];
    const S w = S(1) - v;
    return p[0] * (w * w * w) + p[1] * (S(3) * w * w * v) + p[2] * (S(3) * w * v * v) + p[3] * (v * v * v);
  }
  /// dP/dv of segment i at its own parameter v.
  Vector3<S> segmentDerivative(std::size_t i, S v) const {
    const auto& p = segments_[i];
    const S w = S(1) - v;
    return (p[1] - p[0]) * (S(3) * w * w) + (p[2] - p[1]) * (S(6) * w * v) + (p[3] - p[2]) * (S(3) * v * v);
  }

 private:
  PositionCurve() = default;
  static void requirePoints(const std::vector<Vector3<S>>& points, std::size_t minimum, const char* what) {
    if (points.size() < minimum) {
      throw InvalidInput(std::string(what) + " needs at least " + std::to_string(minimum) + " points, got " +
                         std::to_string(points.size()));
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!points[i].allFinite()) throw InvalidInput(std::string(what) + ": point " + std::to_string(i) + " is not finite");
    }
  }
  void addSegment(const Vector3<S>& a, const Vector3<S>& b, const Vector3<S>& c, const Vector3<S>& d) {
    segments_.push_back({a, b, c, d});
  }
  std::vector<std::array<Vector3<S>, 4>> segments_;
};

}  // namespace quatviz
