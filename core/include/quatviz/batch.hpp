#pragma once
/// @file batch.hpp
/// @brief Whole paths written into caller-provided buffers of (w, x, y, z) coefficients: the hot
/// loop of every edit. Uniform slerp uses a rotation recurrence of the (q1, u) frame, re-anchored
/// to the exact angle every kSlerpAnchorInterval samples so its error stays at rounding level.

#include <span>

#include "quatviz/orientation_curve.hpp"

namespace quatviz {

/// Samples between exact re-anchors of the slerp recurrence.
inline constexpr std::size_t kSlerpAnchorInterval = 64;

/// @brief Slerp between two keys prepared once: the frame (q1, u) with q2 = cos(w) q1 + sin(w) u.
template <typename S>
class SlerpFrame {
 public:
  SlerpFrame(const Quaternion<S>& q1, const Quaternion<S>& q2, Arc arc = Arc::Shortest) {
    // The path validates the keys, picks the end, the well-conditioned angle and the frame.
    const SlerpPath<S> path(q1, q2, arc);
    omega_ = path.sphereAngle().radians();
    q1_ = q1.coeffs();
    end_ = path.end().coeffs();
    u_ = path.tangentDirection().coeffs();
    identical_ = u_.squaredNorm() == S(0);
  }

  /// The exact sample at t: cos(t w) q1 + sin(t w) u.
  Vector4<S> at(S t) const {
    if (identical_) return (q1_ * (S(1) - t) + end_ * t).normalized();
    return q1_ * std::cos(t * omega_) + u_ * std::sin(t * omega_);
  }

  /// out.size() samples at t = i / (n - 1) (one sample: q1). Exact at both ends.
  void sampleUniform(std::span<Vector4<S>> out) const {
    const std::size_t n = out.size();
    if (n == 0) return;
    if (n == 1 || identical_) {
      for (std::size_t i = 0; i < n; ++i) out[i] = n == 1 ? q1_ : at(S(i) / S(n - 1));
      if (n > 1) out[n - 1] = end_;
      return;
    }
    const S h = omega_ / S(n - 1);
    const S ch = std::cos(h), sh = std::sin(h);
    for (std::size_t start = 0; start < n; start += kSlerpAnchorInterval) {
      // Exact cos and sin at the anchor, then rotate (c, s) by h per sample.
      const S angle = omega_ * (S(start) / S(n - 1));
      S c = std::cos(angle), s = std::sin(angle);
      const std::size_t stop = std::min(n, start + kSlerpAnchorInterval);
      for (std::size_t i = start; i < stop; ++i) {
        out[i] = q1_ * c + u_ * s;
        const S next = c * ch - s * sh;
        s = s * ch + c * sh;
        c = next;
      }
    }
    out[0] = q1_;
    out[n - 1] = end_;
  }

  /// One exact sample per time in `times` (eased or uneven timing).
  void sampleAt(std::span<const S> times, std::span<Vector4<S>> out) const {
    if (times.size() != out.size()) throw InvalidInput("sampleAt: times and output differ in length");
    for (std::size_t i = 0; i < times.size(); ++i) {
      out[i] = times[i] == S(0) ? q1_ : times[i] == S(1) ? end_ : at(times[i]);
    }
  }

 private:
  Vector4<S> q1_, u_, end_;
  S omega_ = S(0);
  bool identical_ = false;
};

/// Normalized lerp at t = i / (n - 1) into `out`. Refuses keys whose lerp passes through 0.
template <typename S>
void sampleNlerpUniform(const Quaternion<S>& q1, const Quaternion<S>& q2, Arc arc, std::span<Vector4<S>> out) {
  const NlerpPath<S> check(q1, q2, arc);  // validates
  const Vector4<S> a = q1.coeffs(), b = chooseEndpoint(q1, q2, arc).coeffs();
  const std::size_t n = out.size();
  for (std::size_t i = 0; i < n; ++i) {
    const S t = n == 1 ? S(0) : S(i) / S(n - 1);
    const Vector4<S> v = a + (b - a) * t;
    out[i] = v / std::sqrt(v.squaredNorm());
  }
  if (n > 1) out[n - 1] = b;
  if (n > 0) out[0] = a;
}

/// A curve (squad, B-spline, ...) at n samples evenly spread over its key times.
template <typename S>
void sampleCurveUniform(const OrientationCurve<S>& curve, std::span<Vector4<S>> out) {
  const std::size_t n = out.size();
  if (n == 0) return;
  if (n == 1) {
    out[0] = curve.value(curve.times().front()).coeffs();
    return;
  }
  const int steps = static_cast<int>(n - 1);
  for (std::size_t i = 0; i < n; ++i) out[i] = curve.value(curve.timeOfSample(static_cast<int>(i), steps)).coeffs();
}

}  // namespace quatviz
