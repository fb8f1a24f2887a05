#pragma once
/// @file track.hpp
/// @brief Keyframe tracks for every parameter the lecture lists: shape, colour, light intensity
/// and camera zoom here; position in position_track.hpp, orientation in orientation_track.hpp. Keys have strictly increasing times; each segment has
/// its interpolation mode and its easing; times outside the key range clamp to the first or last
/// key.

#include <Eigen/Core>
#include <vector>

#include "quatviz/easing.hpp"
#include "quatviz/key_times.hpp"
#include "quatviz/quaternion.hpp"

namespace quatviz {

enum class Interpolation {
  Step,    ///< hold the segment's first key until the next key
  Linear,  ///< (1 - u) a + u b
  Cubic,   ///< Catmull-Rom through the keys (tangents from the neighbouring keys, scaled by time)
};

/// @brief Segment timing shared by every track: key times, per-segment mode and easing.
template <typename S>
class TrackTiming {
 public:
  TrackTiming(std::vector<S> times, const char* what) : TrackTiming(KeyTimes<S>(std::move(times), what)) {}
  explicit TrackTiming(KeyTimes<S> times) : times_(std::move(times)) {
    modes_.assign(times_.segments(), Interpolation::Linear);
    easings_.assign(times_.segments(), Easing<S>::linear());
  }
  void setInterpolation(std::size_t segment, Interpolation mode) { modes_.at(segment) = mode; }
  void setInterpolation(Interpolation mode) { modes_.assign(modes_.size(), mode); }
  void setEasing(std::size_t segment, const Easing<S>& easing) { easings_.at(segment) = easing; }
  void setEasing(const Easing<S>& easing) { easings_.assign(easings_.size(), easing); }
  Interpolation interpolation(std::size_t segment) const { return modes_.at(segment); }
  const KeyTimes<S>& keyTimes() const { return times_; }
  const std::vector<S>& times() const { return times_.values(); }
  bool single() const { return times_.size() == 1; }
  /// Every segment linear with no easing: u is the plain fraction of the segment.
  bool plain() const {
    return std::all_of(modes_.begin(), modes_.end(), [](Interpolation m) { return m == Interpolation::Linear; }) &&
           std::all_of(easings_.begin(), easings_.end(), [](const Easing<S>& e) { return e.kind() == EaseKind::Linear; });
  }

  /// Where t falls, with u eased by the segment's easing (and held at 0 until the next key for a
  /// step segment).
  KeyLocation<S> locate(S t) const {
    KeyLocation<S> at = times_.locate(t);
    if (single()) return at;
    if (modes_[at.segment] == Interpolation::Step) {
      at.u = at.u < S(1) ? S(0) : S(1);
      return at;
    }
    at.u = easings_[at.segment].position(at.u);
    return at;
  }

 private:
  KeyTimes<S> times_;
  std::vector<Interpolation> modes_;
  std::vector<Easing<S>> easings_;
};

/// @brief A track of values with vector-space operations (scalars, Eigen vectors and matrices).
template <typename V, typename S = double>
class KeyTrack {
 public:
  KeyTrack(std::vector<S> times, std::vector<V> values, const char* what = "track")
      : timing_(std::move(times), what), values_(std::move(values)) {
    if (values_.size() != timing_.times().size()) throw InvalidInput(std::string(what) + " needs one value per key time");
  }
  TrackTiming<S>& timing() { return timing_; }
  const TrackTiming<S>& timing() const { return timing_; }
  const std::vector<V>& values() const { return values_; }

  V value(S t) const {
    if (timing_.single()) return values_[0];
    const KeyLocation<S> at = timing_.locate(t);
    const std::size_t i = at.segment;
    const V& a = values_[i];
    const V& b = values_[i + 1];
    switch (timing_.interpolation(i)) {
      case Interpolation::Step: return at.u < S(1) ? a : b;
      case Interpolation::Linear: return at.u == S(1) ? b : V(a + (b - a) * at.u);
      case Interpolation::Cubic: {
        // Hermite with Catmull-Rom tangents per unit time, scaled by this segment's duration.
        const auto& keyTimes = timing_.times();
        const S h = keyTimes[i + 1] - keyTimes[i];
        const V m0 = tangent(i) * h, m1 = tangent(i + 1) * h;
        const S u = at.u, u2 = u * u, u3 = u2 * u;
        return V(a * (S(2) * u3 - S(3) * u2 + S(1)) + m0 * (u3 - S(2) * u2 + u) + b * (S(3) * u2 - S(2) * u3) +
                 m1 * (u3 - u2));
      }
    }
    return a;
  }

 private:
  V tangent(std::size_t i) const {
    const auto& t = timing_.times();
    const std::size_t last = t.size() - 1;
    if (i == 0) return V((values_[1] - values_[0]) / (t[1] - t[0]));
    if (i == last) return V((values_[last] - values_[last - 1]) / (t[last] - t[last - 1]));
    return V((values_[i + 1] - values_[i - 1]) / (t[i + 1] - t[i - 1]));
  }
  TrackTiming<S> timing_;
  std::vector<V> values_;
};

// ---------------------------------------------------------------------------------------------
// Colour

/// sRGB transfer function, per channel in [0, 1].
template <typename S>
S srgbToLinear(S c) {
  return c <= S(0.04045) ? c / S(12.92) : std::pow((c + S(0.055)) / S(1.055), S(2.4));
}
template <typename S>
S linearToSrgb(S c) {
  c = std::clamp(c, S(0), S(1));
  return c <= S(0.0031308) ? c * S(12.92) : S(1.055) * std::pow(c, S(1) / S(2.4)) - S(0.055);
}

/// Linear RGB -> OKLab (Ottosson 2020).
template <typename S>
Vector3<S> linearToOklab(const Vector3<S>& rgb) {
  Matrix3<S> m1, m2;
  m1 << 0.4122214708, 0.5363325363, 0.0514459929, 0.2119034982, 0.6806995451, 0.1073969566, 0.0883024619,
      0.2817188376, 0.6299787005;
  m2 << 0.2104542553, 0.7936177850, -0.0040720468, 1.9779984951, -2.4285922050, 0.4505937099, 0.0259040371,
      0.7827717662, -0.8086757660;
  const Vector3<S> lms = m1 * rgb;
  return m2 * lms.unaryExpr([](S v) { return std::cbrt(v); });
}
template <typename S>
Vector3<S> oklabToLinear(const Vector3<S>& lab) {
  Matrix3<S> m1, m2;
  m1 << 1.0, 0.3963377774, 0.2158037573, 1.0, -0.1055613458, -0.0638541728, 1.0, -0.0894841775, -1.2914855480;
  m2 << 4.0767416621, -3.3077115913, 0.2309699292, -1.2684380046, 2.6097574011, -0.3413193965, -0.0041960863,
      -0.7034186147, 1.7076147010;
  const Vector3<S> lms = (m1 * lab).unaryExpr([](S v) { return v * v * v; });
  return m2 * lms;
}

enum class ColourSpace {
  LinearRgb,  ///< physically even mixing of light
  Oklab,      ///< perceptually even steps
};

/// @brief Colours keyed in sRGB (components in [0, 1]), interpolated in linear RGB or OKLab --
/// never in gamma-encoded sRGB -- and returned in sRGB.
template <typename S = double>
class ColourTrack {
 public:
  ColourTrack(std::vector<S> times, const std::vector<Vector3<S>>& srgb, ColourSpace space = ColourSpace::LinearRgb)
      : space_(space), track_(std::move(times), encode(srgb, space), "colour track") {}
  Vector3<S> value(S t) const {
    const Vector3<S> v = track_.value(t);
    const Vector3<S> linear = space_ == ColourSpace::Oklab ? oklabToLinear(v) : v;
    return linear.unaryExpr([](S c) { return linearToSrgb(c); });
  }
  TrackTiming<S>& timing() { return track_.timing(); }

 private:
  static std::vector<Vector3<S>> encode(const std::vector<Vector3<S>>& srgb, ColourSpace space) {
    std::vector<Vector3<S>> out;
    for (std::size_t i = 0; i < srgb.size(); ++i) {
      if (!srgb[i].allFinite() || srgb[i].minCoeff() < S(0) || srgb[i].maxCoeff() > S(1)) {
        throw InvalidInput("colour track: key " + std::to_string(i) + " needs sRGB components in [0, 1]");
      }
      const Vector3<S> linear = srgb[i].unaryExpr([](S c) { return srgbToLinear(c); });
      out.push_back(space == ColourSpace::Oklab ? linearToOklab(linear) : linear);
    }
    return out;
  }
  ColourSpace space_;
  KeyTrack<Vector3<S>, S> track_;
};

// ---------------------------------------------------------------------------------------------
// Scalars with constraints

/// @brief Light intensity: non-negative keys; a cubic overshoot below zero is clamped to 0.
template <typename S = double>
class IntensityTrack {
 public:
  IntensityTrack(std::vector<S> times, std::vector<S> values) : track_(std::move(times), check(values), "intensity track") {}
  S value(S t) const { return std::max(S(0), track_.value(t)); }
  TrackTiming<S>& timing() { return track_.timing(); }

 private:
  static std::vector<S> check(std::vector<S> v) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i]) || v[i] < S(0)) throw InvalidInput("intensity track: key " + std::to_string(i) + " must be finite and >= 0");
    }
    return v;
  }
  KeyTrack<S, S> track_;
};

/// @brief Camera zoom or view angle: positive keys interpolated in log space, so equal times give
/// equal zoom ratios (a zoom from 1x to 4x passes 2x halfway).
template <typename S = double>
class ZoomTrack {
 public:
  ZoomTrack(std::vector<S> times, const std::vector<S>& values) : track_(std::move(times), logs(values), "zoom track") {}
  S value(S t) const { return std::exp(track_.value(t)); }
  TrackTiming<S>& timing() { return track_.timing(); }

 private:
  static std::vector<S> logs(const std::vector<S>& v) {
    std::vector<S> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i]) || !(v[i] > S(0))) throw InvalidInput("zoom track: key " + std::to_string(i) + " must be finite and > 0");
      out.push_back(std::log(v[i]));
    }
    return out;
  }
  KeyTrack<S, S> track_;
};

// ---------------------------------------------------------------------------------------------
// Shape

/// @brief Keyframe shapes: 3 x N vertex matrices of one topology (same N), blended per vertex.
template <typename S = double>
class ShapeTrack {
 public:
  using Shape = Eigen::Matrix<S, 3, Eigen::Dynamic>;
  ShapeTrack(std::vector<S> times, std::vector<Shape> shapes) : track_(std::move(times), check(shapes), "shape track") {}
  Shape value(S t) const { return track_.value(t); }
  TrackTiming<S>& timing() { return track_.timing(); }
  const TrackTiming<S>& timing() const { return track_.timing(); }

 private:
  static std::vector<Shape> check(std::vector<Shape> shapes) {
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      if (shapes[i].cols() != shapes[0].cols()) {
        throw InvalidInput("shape track: key " + std::to_string(i) + " has " + std::to_string(shapes[i].cols()) +
                           " vertices, key 0 has " + std::to_string(shapes[0].cols()) + " (the topology must match)");
      }
      if (!shapes[i].allFinite()) throw InvalidInput("shape track: key " + std::to_string(i) + " has a non-finite vertex");
    }
    return shapes;
  }
  KeyTrack<Shape, S> track_;
};

}  // namespace quatviz
