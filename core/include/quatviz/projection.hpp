#pragma once
/// @file projection.hpp
/// @brief Maps of S^3 (unit quaternions) to 3D, the math of the main view: stereographic
/// projection from a pole, the rotation-vector (log) ball, the hemisphere ball and the Hopf map.

#include <cstdint>
#include <vector>

#include "quatviz/conversions.hpp"
#include "quatviz/names.hpp"
#include "quatviz/quaternion.hpp"

namespace quatviz {

enum class ProjectionKind {
  Stereographic,  ///< from a pole (default -1): the identity at the origin, all of R^3 but one point
  LogBall,        ///< v = theta a, |v| <= pi; opposite boundary points are the same rotation
  Hemisphere,     ///< choose w >= 0 and drop w: the unit ball, boundary points identified likewise
  Hopf,           ///< S^3 -> S^2: where the rotation takes the reference axis
};

/// stereographic, log-ball, hemisphere, hopf.
const NameTable<ProjectionKind>& projectionNames();

/// @brief Flags of a projected point (a bit set).
enum ProjectedFlag : std::uint8_t {
  kClamped = 1,      ///< too close to the stereographic pole: pushed in to kStereographicLimit
  kBreakBefore = 2,  ///< the path jumped across the boundary here: a new piece starts
};

/// Largest distance from the origin a stereographic image is drawn at.
inline constexpr double kStereographicLimit = 1000.0;

struct Projection {
  ProjectionKind kind = ProjectionKind::Stereographic;
  /// Stereographic pole (a unit quaternion): this point goes to infinity, its antipode to the origin.
  Quaternion<double> pole = Quaternion<double>(-1, 0, 0, 0);
  /// Hopf map: the axis whose image is drawn.
  Vector3<double> referenceAxis = Vector3<double>::UnitZ();
};

template <typename S>
struct ProjectedPath {
  std::vector<Vector3<S>> points;
  /// One ProjectedFlag set per point.
  std::vector<std::uint8_t> flags;
};

/// Stereographic image of a unit quaternion q from `pole`: with p = -pole* q (so the pole goes to
/// -1 and its antipode to 1), x = v_p / (1 + w_p). Near the pole the point is clamped to
/// kStereographicLimit and `clamped` set; never inf or NaN.
template <typename S>
Vector3<S> stereographic(const Quaternion<S>& q, const Quaternion<S>& pole, bool* clamped = nullptr) {
  const Quaternion<S> p = -(pole.conjugate() * q);
  const S denominator = S(1) + p.w();
  const S limit = S(kStereographicLimit);
  const S vnorm = p.v().norm();
  // |x| = |v| / (1 + w); beyond the limit (or at the pole itself) keep the direction only.
  const bool tooFar = !(vnorm < limit * denominator);
  if (clamped) *clamped = tooFar;
  if (!tooFar) return p.v() / denominator;
  const Vector3<S> direction = vnorm > S(0) ? Vector3<S>(p.v() / vnorm) : Vector3<S>::UnitX();
  return direction * limit;
}

/// The inverse of stereographic(): x -> q with p = ((1 - |x|^2), 2x) / (1 + |x|^2), q = -pole p.
template <typename S>
Quaternion<S> inverseStereographic(const Vector3<S>& x, const Quaternion<S>& pole) {
  const S r = x.stableNorm();
  if (!(r > S(1))) {
    const S r2 = x.squaredNorm();
    return -(pole * (Quaternion<S>(S(1) - r2, S(2) * x) / (S(1) + r2)));
  }
  // Outside the unit ball in 1/r, where r^2 would overflow: ((1/r^2 - 1), 2 x/r^2) / (1/r^2 + 1).
  const S inverse = S(1) / r, inverse2 = inverse * inverse;
  const Quaternion<S> p = Quaternion<S>(inverse2 - S(1), S(2) * (x * inverse) * inverse) / (inverse2 + S(1));
  return -(pole * p);
}

/// The rotation vector theta a of q, theta in [0, pi] (the log map of the rotation).
template <typename S>
Vector3<S> rotationVector(const Quaternion<S>& q) {
  return log(canonical(q)).v() * S(2);
}

/// Projects whole paths. Samples need not be unit (raw lerp): each is normalized first; a zero or
/// non-finite sample is refused with its index.
template <typename S>
ProjectedPath<S> project(const std::vector<Quaternion<S>>& samples, const Projection& projection) {
  ProjectedPath<S> out;
  out.points.reserve(samples.size());
  out.flags.reserve(samples.size());
  const Quaternion<S> pole = projection.pole.cast<S>();
  const Vector3<S> axis = projection.referenceAxis.cast<S>();
  if (projection.kind == ProjectionKind::Stereographic && !(std::abs(double(pole.norm()) - 1.0) < 1e-6)) {
    throw InvalidInput("the stereographic pole must be a unit quaternion");
  }
  if (projection.kind == ProjectionKind::Hopf && !(axis.norm() > S(0))) {
    throw InvalidInput("the Hopf reference axis must be non-zero");
  }
  bool previousSign = true;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    Quaternion<S> q;
    try {
      q = samples[i].normalized();
    } catch (const InvalidInput&) {
      throw InvalidInput("sample " + std::to_string(i) + " cannot be projected: it is zero or not finite");
    }
    std::uint8_t flags = 0;
    Vector3<S> point;
    switch (projection.kind) {
      case ProjectionKind::Stereographic: {
        bool clamped = false;
        point = stereographic(q, pole, &clamped);
        if (clamped) flags |= kClamped;
        break;
      }
      case ProjectionKind::LogBall:
      case ProjectionKind::Hemisphere: {
        // Both use the representative with w >= 0; where a path crosses w = 0 its image jumps to
        // the opposite boundary point, which is the same rotation: start a new piece there.
        const bool sign = q.w() >= S(0);
        if (i > 0 && sign != previousSign) flags |= kBreakBefore;
        previousSign = sign;
        point = projection.kind == ProjectionKind::LogBall ? rotationVector(q) : canonical(q).v();
        break;
      }
      case ProjectionKind::Hopf: point = rotate(q, axis.normalized()); break;
    }
    out.points.push_back(point);
    out.flags.push_back(flags);
  }
  return out;
}

/// The unit quaternion a point of the projected picture stands for: the inverse of the
/// stereographic map, the rotation whose rotation vector is x (log ball; |x| beyond pi is pulled
/// back to pi), the w >= 0 point over x (hemisphere; |x| beyond 1 is pulled back to the unit
/// sphere). The Hopf map has no inverse (a point of S^2 is a whole circle of rotations): InvalidInput.
template <typename S>
Quaternion<S> inverseProject(const Vector3<S>& x, const Projection& projection) {
  if (!x.allFinite()) throw InvalidInput("the point to map back to S3 is not finite");
  switch (projection.kind) {
    case ProjectionKind::Stereographic: return inverseStereographic(x, projection.pole.cast<S>());
    // Lengths and directions scaled: a point past 1e154 has a length, and one of 1e-320 a direction.
    case ProjectionKind::LogBall: {
      const S angle = std::min(x.stableNorm(), Constants<S>::pi);
      if (!(angle > S(0))) return Quaternion<S>(S(1), S(0), S(0), S(0));
      return Quaternion<S>(std::cos(angle / S(2)), unitDirection<S>(x) * std::sin(angle / S(2)));
    }
    case ProjectionKind::Hemisphere: {
      // Pulled back to the rim, w is 0 exactly (not the square root of a rounding error).
      if (x.stableNorm() > S(1)) return Quaternion<S>(S(0), unitDirection<S>(x));
      return Quaternion<S>(std::sqrt(std::max(S(0), S(1) - x.squaredNorm())), x);
    }
    case ProjectionKind::Hopf: break;
  }
  throw InvalidInput("the Hopf map cannot be undone: a point of its sphere is a whole circle of rotations");
}

/// The Hopf map undone as far as it can be: the rotation nearest `current` whose image of the
/// reference axis is the direction of x. `current` is turned the shortest way, about the axis
/// square to its image and x, so the turn about the image itself (the place on the fibre) is kept.
template <typename S>
Quaternion<S> liftHopf(const Vector3<S>& x, const Quaternion<S>& current, const Projection& projection) {
  if (!x.allFinite() || (x.array() == S(0)).all()) throw InvalidInput("the point to map back to S3 is not finite or is the centre");
  const Vector3<S> from = rotate(current, unitDirection<S>(projection.referenceAxis.cast<S>())), to = unitDirection<S>(x);
  const Vector3<S> across = from.cross(to);
  const S angle = std::atan2(across.norm(), from.dot(to));
  Vector3<S> axis = across;
  if (!(across.norm() > S(0))) {
    if (angle < Constants<S>::pi / S(2)) return current;
    // Half a turn about any axis square to the image.
    axis = from.unitOrthogonal();
  }
  const Quaternion<S> turn(std::cos(angle / S(2)), axis.normalized() * std::sin(angle / S(2)));
  return (turn * current).normalized();
}

}  // namespace quatviz
