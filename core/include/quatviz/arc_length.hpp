#pragma once
/// @file arc_length.hpp
/// @brief LENGTH(u1, u2) = integral of |dP/du| by the lecture's two methods -- the forward
/// differencing table (summed chords) and Gaussian quadrature (Gauss-Legendre, fixed or adaptive)
/// -- their inverses (bisection on the table, safeguarded Newton-bisection on the quadrature),
/// and the arc-length reparametrization P(G^-1(s)).

#include <algorithm>
#include <limits>
#include <vector>

#include "quatviz/position_curve.hpp"

namespace quatviz {

/// @brief A length and the number of curve evaluations (positions or derivatives) it cost.
template <typename S>
struct LengthEstimate {
  S length = 0;
  long long evaluations = 0;
};

namespace detail {
/// |v| at any scale: the plain norm squares the coordinates, which overflows beyond about 1e154
/// and underflows below about 1e-154; Eigen's scaled norm is used only there.
template <typename S>
S safeNorm(const Vector3<S>& v) {
  const S n = v.norm();
  if (n > S(1e-150) && n < S(1e150)) return n;
  return v.stableNorm();
}
}  // namespace detail

/// The length of the curve's control polygon, an upper bound of its arc length, and never 0: the
/// scale that relative length tolerances are taken of.
template <typename S>
S controlPolygonLength(const PositionCurve<S>& c) {
  S total = 0;
  for (std::size_t i = 0; i < c.segmentCount(); ++i) {
    for (int k = 0; k < 3; ++k) total += detail::safeNorm(Vector3<S>(c.segment(i)[k + 1] - c.segment(i)[k]));
  }
  return std::max(total, std::numeric_limits<S>::min());
}

/// Gauss-Legendre nodes and weights on [-1, 1] (Golub-Welsch: eigen-decomposition of the Jacobi
/// matrix with Eigen, in solvers.cpp), cached per order.
const std::pair<std::vector<double>, std::vector<double>>& gaussLegendre(int order);

/// Gauss-Legendre of `order` points applied to |P'(u)| on [u1, u2].
template <typename S>
LengthEstimate<S> gaussLength(const ParametricCurve<S>& curve, S u1, S u2, int order = 5) {
  const auto& [nodes, weights] = gaussLegendre(order);
  const S half = (u2 - u1) / S(2), mid = (u1 + u2) / S(2);
  S sum = 0;
  for (int k = 0; k < order; ++k) {
    const Vector3<S> d = curve.derivative(mid + half * S(nodes[k]));
    const S speed = detail::safeNorm(d);
    sum += S(weights[k]) * speed;
  }
  return {sum * half, order};
}

namespace detail {
/// Segment i of a PositionCurve as a curve of its own parameter v in [0, 1].
template <typename S>
class SegmentOf final : public ParametricCurve<S> {
 public:
  SegmentOf(const PositionCurve<S>& curve, std::size_t index) : curve_(curve), index_(index) {}
  Vector3<S> position(S v) const override { return curve_.segmentPosition(index_, v); }
  Vector3<S> derivative(S v) const override { return curve_.segmentDerivative(index_, v); }

 private:
  const PositionCurve<S>& curve_;
  std::size_t index_;
};

/// The adaptive rule on [a, b], where the speed is smooth, added to `total` (see
/// adaptiveGaussLength).
template <typename S>
void adaptivePiece(const ParametricCurve<S>& curve, S a, S b, S tolerance, int maxDepth, long long maxEvaluations,
                   LengthEstimate<S>& total) {
  struct Piece {
    S a, b, whole, tol;
    int depth;
  };
  const auto first = gaussLength(curve, a, b);
  total.evaluations += first.evaluations;
  std::vector<Piece> stack{{a, b, first.length, tolerance, 0}};
  while (!stack.empty()) {
    const Piece p = stack.back();
    stack.pop_back();
    const S m = (p.a + p.b) / S(2);
    const auto left = gaussLength(curve, p.a, m), right = gaussLength(curve, m, p.b);
    total.evaluations += left.evaluations + right.evaluations;
    const S refined = left.length + right.length;
    if (!std::isfinite(refined)) throw InvalidInput("too large to measure: the length overflows");
    const S roundingFloor = S(64) * Constants<S>::epsilon * std::abs(refined);
    if (std::abs(refined - p.whole) <= std::max(p.tol, roundingFloor) || p.depth >= maxDepth || total.evaluations >= maxEvaluations) {
      total.length += refined;
    } else {
      stack.push_back({p.a, m, left.length, p.tol / S(2), p.depth + 1});
      stack.push_back({m, p.b, right.length, p.tol / S(2), p.depth + 1});
    }
  }
}
}  // namespace detail

/// Adaptive Gauss-Legendre: a 5-point rule on each piece, split in two until the two halves agree
/// with the whole to `tolerance` (absolute, shared out over the pieces), or to what rounding
/// allows for a piece that long (64 ulps of it), whichever is larger. For a PositionCurve the
/// pieces start at its segment boundaries, where the speed is only piecewise smooth, and each is
/// integrated in its segment's own parameter, so that a short piece keeps its digits however many
/// segments there are; only the segments within [u1, u2] cost anything. The work is bounded: past
/// `maxEvaluations` curve evaluations no piece is split again (best effort, the pieces so far
/// summed). Throws InvalidInput when the length overflows.
template <typename S>
LengthEstimate<S> adaptiveGaussLength(const ParametricCurve<S>& curve, S u1, S u2, S tolerance, int maxDepth = 40,
                                      long long maxEvaluations = 4'000'000) {
  if (!(tolerance > S(0))) throw InvalidInput("arc length tolerance must be positive");
  if (!std::isfinite(u1) || !std::isfinite(u2)) throw InvalidInput("arc length: the curve parameters must be finite");
  LengthEstimate<S> total;
  if (u2 == u1) return total;
  const S sign = u2 > u1 ? S(1) : S(-1);
  const S lo = std::min(u1, u2), hi = std::max(u1, u2);
  const auto* pc = dynamic_cast<const PositionCurve<S>*>(&curve);
  if (!pc) {
    detail::adaptivePiece(curve, lo, hi, tolerance, maxDepth, maxEvaluations, total);
    total.length *= sign;
    return total;
  }
  const std::size_t n = pc->segmentCount();
  const S count = S(n);
  // v of u in segment i: u n - i rounded once (fma), and exactly 0 and 1 at the boundaries as
  // spelt here (i / n), so that pieces meeting at a boundary neither overlap nor leave a gap.
  auto local = [&](S u, std::size_t i) {
    if (u == S(i) / count) return S(0);
    if (u == S(i + 1) / count) return S(1);
    return std::clamp(std::fma(u, count, -S(i)), S(0), S(1));
  };
  for (std::size_t i = pc->locate(lo).first; i < n; ++i) {
    const S start = S(i) / count, end = S(i + 1) / count;
    const S a = std::max(lo, start), b = std::min(hi, end);
    const S va = local(a, i), vb = local(b, i);
    if (va < vb) {
      const S share = tolerance * (b - a) / (hi - lo);
      detail::adaptivePiece<S>(detail::SegmentOf<S>(*pc, i), va, vb, share, maxDepth, maxEvaluations, total);
    }
    if (!(end < hi)) break;
  }
  total.length *= sign;
  return total;
}

namespace detail {
/// The k with table[k] <= s < table[k + 1] in an increasing table, for table[0] < s < table.back().
template <typename S>
std::size_t bracketOf(const std::vector<S>& table, S s) {
  return static_cast<std::size_t>(std::upper_bound(table.begin(), table.end(), s) - table.begin()) - 1;
}
}  // namespace detail

/// @brief The lecture's forward-differencing table: G(u_k) = sum of chord lengths over a uniform
/// grid of `intervals` steps; LENGTH and its inverse by interpolation in the table.
template <typename S>
class ArcLengthTable {
 public:
  ArcLengthTable(const ParametricCurve<S>& curve, int intervals) {
    if (intervals < 1 || intervals > 100'000'000) throw InvalidInput("arc length table needs 1..1e8 intervals");
    cumulative_.reserve(static_cast<std::size_t>(intervals) + 1);
    cumulative_.push_back(S(0));
    Vector3<S> previous = curve.position(S(0));
    for (int k = 1; k <= intervals; ++k) {
      const Vector3<S> p = curve.position(k == intervals ? S(1) : S(k) / S(intervals));
      cumulative_.push_back(cumulative_.back() + detail::safeNorm(Vector3<S>(p - previous)));
      previous = p;
    }
    evaluations_ = intervals + 1;
    if (!std::isfinite(cumulative_.back())) throw InvalidInput("too large to measure: the length overflows");
  }
  /// G(u): the tabulated length from 0 to u, interpolated linearly between grid points.
  S lengthTo(S u) const {
    const S x = std::clamp(u, S(0), S(1)) * S(cumulative_.size() - 1);
    const std::size_t k = std::min(static_cast<std::size_t>(x), cumulative_.size() - 2);
    return mix(cumulative_[k], cumulative_[k + 1], x - S(k));
  }
  S length(S u1, S u2) const { return lengthTo(u2) - lengthTo(u1); }
  S totalLength() const { return cumulative_.back(); }
  /// G^-1(s): binary search for the bracket, linear interpolation inside it.
  S parameterAt(S s) const {
    if (!(s > S(0))) return S(0);
    if (!(s < totalLength())) return S(1);
    const std::size_t k = detail::bracketOf(cumulative_, s);
    const S span = cumulative_[k + 1] - cumulative_[k];
    const S frac = span > S(0) ? (s - cumulative_[k]) / span : S(0);
    return (S(k) + frac) / S(cumulative_.size() - 1);
  }
  long long evaluations() const { return evaluations_; }

 private:
  std::vector<S> cumulative_;
  long long evaluations_ = 0;
};

/// @brief P(G^-1(s)) by quadrature: positions at given arc lengths, to `tolerance` in length.
/// G is tabulated once at piece boundaries (each piece within one segment of a PositionCurve), so
/// G(u), LENGTH(u1, u2) and G^-1(s) each integrate over one or two pieces, not the whole curve.
template <typename S>
class ArcLengthParametrization {
 public:
  ArcLengthParametrization(const ParametricCurve<S>& curve, S tolerance = S(1e-12))
      : curve_(curve), tolerance_(tolerance) {
    // At least 64 pieces; for a PositionCurve a multiple of its segment count, so that no piece
    // straddles a boundary where the speed is only piecewise smooth.
    std::size_t pieces = 64;
    if (const auto* pc = dynamic_cast<const PositionCurve<S>*>(&curve)) {
      const std::size_t n = pc->segmentCount();
      pieces = n * ((64 + n - 1) / n);
    }
    pieceTolerance_ = tolerance_ / S(pieces);
    grid_.reserve(pieces + 1);
    knots_.reserve(pieces + 1);
    grid_.push_back(S(0));
    knots_.push_back(S(0));
    for (std::size_t k = 1; k <= pieces; ++k) {
      const S a = knots_.back(), b = k == pieces ? S(1) : S(k) / S(pieces);
      const auto piece = adaptiveGaussLength(curve_, a, b, pieceTolerance_);
      evaluations_ += piece.evaluations;
      knots_.push_back(b);
      grid_.push_back(grid_.back() + piece.length);
    }
  }
  S totalLength() const { return grid_.back(); }
  /// G^-1(s) by safeguarded Newton-bisection: Newton steps on G(u) - s with G' = |P'(u)|, falling
  /// back to bisection whenever a step leaves the bracket (zero-speed points included).
  S parameterAt(S s) const {
    if (!(s > S(0))) return S(0);
    if (!(s < totalLength())) return S(1);
    const std::size_t k = detail::bracketOf(grid_, s);
    S lo = knots_[k], hi = knots_[k + 1];
    S base = grid_[k];  // G(lo)
    S u = lo + (hi - lo) * (s - grid_[k]) / (grid_[k + 1] - grid_[k]);
    for (int iteration = 0; iteration < 100; ++iteration) {
      const auto piece = adaptiveGaussLength(curve_, lo, u, pieceTolerance_);
      evaluations_ += piece.evaluations;
      const S f = base + piece.length - s;
      // Not finer than rounding allows at this length.
      if (std::abs(f) <= std::max(tolerance_, S(64) * Constants<S>::epsilon * totalLength())) return u;
      if (f > S(0)) {
        hi = u;
      } else {
        lo = u;
        base += piece.length;
      }
      const S speed = curve_.derivative(u).norm();
      ++evaluations_;
      S next = speed > S(0) ? u - f / speed : (lo + hi) / S(2);
      if (!(next > lo && next < hi)) next = (lo + hi) / S(2);
      if (hi - lo <= Constants<S>::epsilon * S(4)) return next;
      u = next;
    }
    return u;
  }
  Vector3<S> positionAtLength(S s) const { return curve_.position(parameterAt(s)); }
  /// G(u) = LENGTH(0, u), u clamped to [0, 1]: the table up to u's piece, quadrature within it.
  S lengthTo(S u) const {
    if (!(u > S(0))) return S(0);
    if (!(u < S(1))) return totalLength();
    const std::size_t k = detail::bracketOf(knots_, u);
    return grid_[k] + lengthWithin(knots_[k], u);
  }
  /// LENGTH(u1, u2) (negative when u2 < u1), ends clamped to [0, 1]. Ends in one piece are
  /// integrated between them directly, so a short step keeps its digits.
  S length(S u1, S u2) const {
    if (u2 < u1) return -length(u2, u1);
    const S a = std::clamp(u1, S(0), S(1)), b = std::clamp(u2, S(0), S(1));
    if (!(a < b)) return S(0);
    const std::size_t ka = detail::bracketOf(knots_, a), kb = b < S(1) ? detail::bracketOf(knots_, b) : knots_.size() - 2;
    if (ka == kb) return lengthWithin(a, b);
    return lengthWithin(a, knots_[ka + 1]) + (grid_[kb] - grid_[ka + 1]) + lengthWithin(knots_[kb], b);
  }
  /// Curve evaluations spent so far (building and inverting).
  long long evaluations() const { return evaluations_; }

 private:
  /// LENGTH(a, b) for a <= b within one piece.
  S lengthWithin(S a, S b) const {
    const auto piece = adaptiveGaussLength(curve_, a, b, pieceTolerance_);
    evaluations_ += piece.evaluations;
    return piece.length;
  }

  const ParametricCurve<S>& curve_;
  S tolerance_;
  /// The share of the tolerance of one piece.
  S pieceTolerance_;
  /// G at the piece boundaries knots_ (knots_[0] = 0, knots_.back() = 1).
  std::vector<S> grid_, knots_;
  mutable long long evaluations_ = 0;
};

}  // namespace quatviz
