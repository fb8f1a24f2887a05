#pragma once
/// @file track.hpp
/// @brief Keyframe tracks for every parameter the lecture lists: position, orientation, shape,
/// colour, light intensity and camera zoom. Keys have strictly increasing times; each segment has
/// its interpolation mode and its easing; times outside the key range clamp to the first or last
/// key.

#include <Eigen/Core>
#include <vector>

#include "quatviz/arc_length.hpp"
#include "quatviz/easing.hpp"
#include "quatviz/interpolation.hpp"

namespace quatviz {

enum class Interpolation {
  Step,    ///< hold the segment's first key until the next key
  Linear,  ///< (1 - u) a + u b
  Cubic,   ///< Catmull-Rom through the keys (tangents from the neighbouring keys, scaled by time)
};

/// Checks key times: at least one key, finite, strictly increasing.
template <typename S>
void requireKeyTimes(const std::vector<S>& times, const char* what) {
  if (times.empty()) throw InvalidInput(std::string(what) + " needs at least one key");
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i])) throw InvalidInput(std::string(what) + ": key " + std::to_string(i) + " has a non-finite time");
    if (i > 0 && !(times[i] > times[i - 1])) {
      throw InvalidInput(std::string(what) + ": key " + std::to_string(i) + " time " + std::to_string(double(times[i])) +
                         " is not after the previous key's");
    }
  }
}

/// @brief Where t falls: the segment (between key i and i+1) and the eased local parameter.
template <typename S>
struct TrackLocation {
  std::size_t segment = 0;
  S u = 0;  ///< eased, in [0, 1]
  bool single = false;  ///< the track has one key
};

/// @brief Segment timing shared by every track: key times, per-segment mode and easing.
template <typename S>
class TrackTiming {
 public:
  TrackTiming(std::vector<S> times, const char* what) : times_(std::move(times)) {
    requireKeyTimes(times_, what);
    const std::size_t segments = times_.size() > 1 ? times_.size() - 1 : 0;
    modes_.assign(segments, Interpolation::Linear);
    easings_.assign(segments, Easing<S>::linear());
  }
  void setInterpolation(std::size_t segment, Interpolation mode) { modes_.at(segment) = mode; }
  void setInterpolation(Interpolation mode) { modes_.assign(modes_.size(), mode); }
  void setEasing(std::size_t segment, const Easing<S>& easing) { easings_.at(segment) = easing; }
  void setEasing(const Easing<S>& easing) { easings_.assign(easings_.size(), easing); }
  Interpolation interpolation(std::size_t segment) const { return modes_.at(segment); }
  const std::vector<S>& times() const { return times_; }

  TrackLocation<S> locate(S t) const {
    if (times_.size() == 1) return {0, S(0), true};
    if (!(t > times_.front())) return {0, S(0), false};
    if (!(t < times_.back())) return {times_.size() - 2, S(1), false};
    const auto it = std::upper_bound(times_.begin(), times_.end(), t);
    const std::size_t i = static_cast<std::size_t>(it - times_.begin()) - 1;
    const S u = (t - times_[i]) / (times_[i + 1] - times_[i]);
    return {i, easings_[i].position(u), false};
  }

 private:
  std::vector<S> times_;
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
    const TrackLocation<S> at = timing_.locate(t);
    if (at.single) return values_[0];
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

// ---------------------------------------------------------------------------------------------
// Position

/// @brief Positions on a curve through the keys: linear or uniform Catmull-Rom (PositionCurve),
/// segment i of the curve between key i and key i+1. With arc-length parametrization, the eased
/// local parameter is a fraction of the segment's length rather than of its curve parameter.
template <typename S = double>
class PositionTrack {
 public:
  PositionTrack(std::vector<S> times, const std::vector<Vector3<S>>& points, Interpolation mode = Interpolation::Cubic,
                bool arcLength = false)
      : timing_(std::move(times), "position track"),
        points_(points),
        curve_(points.size() >= 2 ? (mode == Interpolation::Cubic ? PositionCurve<S>::catmullRom(points)
                                                                  : PositionCurve<S>::linear(points))
                                  : PositionCurve<S>::linear({Vector3<S>::Zero(), Vector3<S>::Zero()})),
        mode_(mode) {
    if (points.size() != timing_.times().size()) throw InvalidInput("position track needs one position per key time");
    if (mode == Interpolation::Cubic && arcLength && points.size() == 2) mode_ = Interpolation::Linear;
    if (arcLength && points.size() >= 2) {
      arc_ = std::make_unique<ArcLengthParametrization<S>>(curve_);
      // G at every key: the lengths of the segments summed (one quadrature per segment).
      const S n = S(curve_.segmentCount());
      boundaries_.push_back(S(0));
      for (std::size_t i = 0; i < curve_.segmentCount(); ++i) {
        boundaries_.push_back(boundaries_.back() + adaptiveGaussLength(curve_, S(i) / n, S(i + 1) / n, S(1e-12)).length);
      }
    }
  }
  TrackTiming<S>& timing() { return timing_; }

  // The arc-length table refers to curve_: the track stays where it was built.
  PositionTrack(const PositionTrack&) = delete;
  PositionTrack& operator=(const PositionTrack&) = delete;

  Vector3<S> value(S t) const {
    const TrackLocation<S> at = timing_.locate(t);
    if (at.single) return points_[0];
    const std::size_t i = at.segment;
    if (mode_ == Interpolation::Step) return at.u < S(1) ? points_[i] : points_[i + 1];
    if (arc_) return curve_.position(arc_->parameterAt(mix(boundaries_[i], boundaries_[i + 1], at.u)));
    return curve_.position((S(i) + at.u) / S(curve_.segmentCount()));
  }

 private:
  TrackTiming<S> timing_;
  std::vector<Vector3<S>> points_;
  PositionCurve<S> curve_;
  Interpolation mode_;
  std::unique_ptr<ArcLengthParametrization<S>> arc_;
  std::vector<S> boundaries_;
};

// ---------------------------------------------------------------------------------------------
// Orientation

/// @brief Orientation keys with a two-key method per segment (slerp by default), at eased times.
template <typename S = double>
class OrientationTrack {
 public:
  OrientationTrack(std::vector<S> times, std::vector<KeyRotation<S>> keys)
      : timing_(std::move(times), "orientation track"), keys_(std::move(keys)) {
    if (keys_.size() != timing_.times().size()) throw InvalidInput("orientation track needs one key rotation per time");
    methods_.assign(keys_.empty() ? 0 : keys_.size() - 1, Method::parse("slerp"));
    rebuild();
  }
  TrackTiming<S>& timing() { return timing_; }
  /// The two-key method of a segment (lerp, nlerp, slerp, slerp-power, axis-angle, euler, fixed, matrix).
  void setMethod(std::size_t segment, const Method& method) {
    methods_.at(segment) = method;
    rebuild();
  }
  Quaternion<S> value(S t) const {
    const TrackLocation<S> at = timing_.locate(t);
    if (at.single) return keys_[0].quaternion();
    if (timing_.interpolation(at.segment) == Interpolation::Step) {
      return at.u < S(1) ? paths_[at.segment]->value(S(0)) : paths_[at.segment]->value(S(1));
    }
    return paths_[at.segment]->value(at.u);
  }

 private:
  void rebuild() {
    paths_.clear();
    const std::vector<KeyRotation<S>> chain = chainHemispheres(keys_, Arc::Shortest);
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) paths_.push_back(makePath(methods_[i], chain[i], chain[i + 1], Arc::AsGiven));
  }
  TrackTiming<S> timing_;
  std::vector<KeyRotation<S>> keys_;
  std::vector<Method> methods_;
  std::vector<std::unique_ptr<OrientationPath<S>>> paths_;
};

}  // namespace quatviz
