#pragma once
/// @file metrics.hpp
/// @brief Measurements of a sampled orientation path: step angles, angular speed, how even the
/// spacing is, and how far samples are from unit norm.

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "quatviz/errors.hpp"
#include "quatviz/key_times.hpp"
#include "quatviz/quaternion.hpp"

namespace quatviz {

template <typename S>
struct PathMetrics {
  /// Rotation angle (radians) from each sample to the next, of the normalized samples.
  std::vector<S> stepAngles;
  /// stepAngles[i] / (t[i+1] - t[i]): radians per unit of t.
  std::vector<S> angularSpeed;
  S maxStep = 0, minStep = 0;
  /// maxStep / minStep (infinite when a step is zero but another is not; 1 for a constant path).
  S spacingRatio = 1;
  /// Standard deviation of the steps over their mean (0 for perfectly even spacing).
  S coefficientOfVariation = 0;
  /// max | ||q_i|| - 1 | over the samples (non-zero for raw lerp).
  S maxNormError = 0;
};

/// The one check of the times of sampled rotations (path metrics, angular velocity, the key
/// times of a space-time optimization): at least `minimum` samples, one time each, finite,
/// strictly increasing, within the key times' bound with spans that are numbers
/// (findKeyTimeProblem). Throws InvalidInput about field `what` for the counts and "WHAT[I]" for
/// the first bad time.
template <typename S>
void checkSampleTimes(std::size_t samples, const std::vector<S>& times, const std::string& what = "times",
                      std::size_t minimum = 2) {
  if (times.size() != samples) {
    throw InvalidInput(what, "needs one time per sample: " + std::to_string(samples) + " samples, " + std::to_string(times.size()) + " times");
  }
  if (samples < minimum) throw InvalidInput(what, "at least " + std::to_string(minimum) + " are needed, got " + std::to_string(samples));
  if (const auto problem = findKeyTimeProblem(times)) throw InvalidInput(what + "[" + std::to_string(problem->key) + "]", problem->message);
}

/// Measures samples taken at `times` (checkSampleTimes).
template <typename S>
PathMetrics<S> measurePath(const std::vector<Quaternion<S>>& samples, const std::vector<S>& times) {
  checkSampleTimes(samples.size(), times);
  PathMetrics<S> m;
  std::vector<Quaternion<S>> unit;
  unit.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const S n = samples[i].norm();
    if (!(n > S(0)) || !std::isfinite(n)) {
      throw InvalidInput("path metrics: sample " + std::to_string(i) + " has no direction (norm " +
                         std::to_string(double(n)) + ")");
    }
    m.maxNormError = std::max(m.maxNormError, std::abs(n - S(1)));
    unit.push_back(samples[i] / n);
  }
  for (std::size_t i = 0; i + 1 < unit.size(); ++i) {
    const S step = rotationDistance(unit[i], unit[i + 1]).radians();
    const S dt = times[i + 1] - times[i];
    m.stepAngles.push_back(step);
    m.angularSpeed.push_back(step / dt);
  }
  const auto [lo, hi] = std::minmax_element(m.stepAngles.begin(), m.stepAngles.end());
  m.minStep = *lo;
  m.maxStep = *hi;
  m.spacingRatio = m.maxStep == S(0) ? S(1) : (m.minStep == S(0) ? std::numeric_limits<S>::infinity() : m.maxStep / m.minStep);
  const S count = S(m.stepAngles.size());
  const S mean = std::accumulate(m.stepAngles.begin(), m.stepAngles.end(), S(0)) / count;
  S variance = 0;
  for (S s : m.stepAngles) variance += (s - mean) * (s - mean);
  variance /= count;
  m.coefficientOfVariation = mean == S(0) ? S(0) : std::sqrt(variance) / mean;
  return m;
}

/// Measures samples taken at t = i / (n - 1).
template <typename S>
PathMetrics<S> measurePath(const std::vector<Quaternion<S>>& samples) {
  std::vector<S> times(samples.size());
  const std::size_t steps = samples.empty() ? 1 : samples.size() - 1;
  for (std::size_t i = 0; i < times.size(); ++i) times[i] = S(i) / S(steps);
  return measurePath(samples, times);
}

/// Fastest over slowest angular speed of nlerp between keys `keyAngle` apart (the rotation angle
/// phi between them, in [0, 180] deg): 1 / cos^2(phi / 4). The speed is sin(w) / ||lerp(t)||^2 with
/// w = phi / 2 on S^3, slowest at the keys and fastest halfway, where ||lerp|| = cos(w / 2).
/// Slerp's ratio is 1 for every angle.
template <typename S>
S nlerpSpeedRatio(Angle<S> keyAngle) {
  const S c = std::cos(keyAngle.radians() / S(4));
  return S(1) / (c * c);
}

}  // namespace quatviz
