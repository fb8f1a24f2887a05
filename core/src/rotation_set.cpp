#include "quatviz/rotation_set.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "quatviz/key_times.hpp"
#include "quatviz/metrics.hpp"
#include "quatviz/number_text.hpp"

namespace quatviz {

namespace {

constexpr double kPi = 3.14159265358979323846;

Quaternion<double> unit(const Quaternion<double>& q, const std::string& what) {
  const double n = q.norm();
  if (!(n > 0) || !std::isfinite(n)) throw InvalidInput(what + " is zero or not finite");
  return q / n;
}

/// The rotation vector of the shorter of r and -r.
Vector3<double> rotationVectorOf(const Quaternion<double>& r) { return log(canonical(r)).v() * 2.0; }

std::vector<double> checkedWeights(const std::vector<Quaternion<double>>& rotations, const std::vector<double>& weights) {
  if (rotations.empty()) throw InvalidInput("a mean needs at least one rotation");
  if (weights.empty()) return std::vector<double>(rotations.size(), 1.0);
  if (weights.size() != rotations.size()) {
    throw InvalidInput("a mean needs one weight per rotation: " + std::to_string(rotations.size()) + " rotations, " + std::to_string(weights.size()) + " weights");
  }
  double total = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (!(weights[i] >= 0) || !std::isfinite(weights[i])) throw InvalidInput("weight " + std::to_string(i) + " must be finite and >= 0, got " + formatNumber(weights[i]));
    total += weights[i];
  }
  if (!(total > 0)) throw InvalidInput("the weights of a mean must not all be zero");
  // Only the weights' ratios matter: scaled by the largest, sums of 1e308-sized weights stay finite.
  const double largest = *std::max_element(weights.begin(), weights.end());
  std::vector<double> scaled(weights.size());
  for (std::size_t i = 0; i < weights.size(); ++i) scaled[i] = weights[i] / largest;
  return scaled;
}

/// The times mapped to [0, 1]: differences that are subnormal (or squares of them that would be)
/// become ordinary numbers, and the results are scaled back by the span.
std::vector<double> unitSpan(const std::vector<double>& times) {
  const double start = times.front(), span = times.back() - start;
  std::vector<double> u;
  u.reserve(times.size());
  for (double t : times) u.push_back((t - start) / span);
  u.back() = 1;
  return u;
}

/// `values` divided by `span` `power` times, or InvalidInput when a quotient overflows.
std::vector<Vector3<double>> perTime(std::vector<Vector3<double>> values, double span, int power, const char* what) {
  for (auto& v : values) {
    for (int k = 0; k < power; ++k) v /= span;
    if (!v.allFinite()) {
      throw InvalidInput(std::string("times are too close together: the ") + what + " (per unit of the times) overflows a double");
    }
  }
  return values;
}

/// The time derivative of a sequence of vectors, second order on uneven times (as numpy's gradient with edge_order 2).
std::vector<Vector3<double>> derivative(const std::vector<Vector3<double>>& f, const std::vector<double>& t) {
  const std::size_t n = f.size();
  std::vector<Vector3<double>> d(n);
  if (n == 2) {
    d[0] = d[1] = (f[1] - f[0]) / (t[1] - t[0]);
    return d;
  }
  // Second order at the ends too: the one-sided differences through three samples.
  auto edge = [&](std::size_t a, std::size_t b, std::size_t c) -> Vector3<double> {
    const double h1 = t[b] - t[a], h2 = t[c] - t[a];
    return ((f[b] - f[a]) * (h2 * h2) - (f[c] - f[a]) * (h1 * h1)) / (h1 * h2 * (h2 - h1));
  };
  d[0] = edge(0, 1, 2);
  d[n - 1] = edge(n - 1, n - 2, n - 3);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h1 = t[i] - t[i - 1], h2 = t[i + 1] - t[i];
    d[i] = (f[i + 1] * (h1 * h1) - f[i - 1] * (h2 * h2) + f[i] * (h2 * h2 - h1 * h1)) / (h1 * h2 * (h1 + h2));
  }
  return d;
}

}  // namespace

double geodesicDistance(const Quaternion<double>& a, const Quaternion<double>& b) {
  return rotationDistance(unit(a, "the first rotation"), unit(b, "the second rotation")).radians();
}

double chordalDistance(const Quaternion<double>& a, const Quaternion<double>& b) {
  return 2 * std::sqrt(2.0) * std::sin(geodesicDistance(a, b) / 2);
}

double quaternionDistance(const Quaternion<double>& a, const Quaternion<double>& b) {
  const Quaternion<double> ua = unit(a, "the first rotation"), ub = unit(b, "the second rotation");
  return std::min((ua - ub).norm(), (ua + ub).norm());
}

Quaternion<double> chordalMean(const std::vector<Quaternion<double>>& rotations, const std::vector<double>& weights) {
  const std::vector<double> w = checkedWeights(rotations, weights);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  for (std::size_t i = 0; i < rotations.size(); ++i) {
    const Vector4<double> q = unit(rotations[i], "rotation " + std::to_string(i)).coeffs();
    m += w[i] * q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(m);
  const auto& values = eigen.eigenvalues();  // increasing
  if (values(3) - values(2) <= 1e-12 * values(3)) throw InvalidInput("these rotations have no unique mean (they are spread symmetrically)");
  return canonical(Quaternion<double>::fromCoeffs(eigen.eigenvectors().col(3)).normalized());
}

GeodesicMean geodesicMean(const std::vector<Quaternion<double>>& rotations, const std::vector<double>& weights, double tolerance, int maxIterations) {
  if (!(tolerance > 0)) throw InvalidInput("the tolerance of a geodesic mean must be > 0");
  const std::vector<double> w = checkedWeights(rotations, weights);
  double total = 0;
  for (double x : w) total += x;
  std::vector<Quaternion<double>> q;
  for (std::size_t i = 0; i < rotations.size(); ++i) q.push_back(unit(rotations[i], "rotation " + std::to_string(i)));
  GeodesicMean result{chordalMean(q, w)};
  for (int k = 1; k <= maxIterations; ++k) {
    // The weighted mean of the rotation vectors from the current mean, and a step along it.
    Vector3<double> step = Vector3<double>::Zero();
    for (std::size_t i = 0; i < q.size(); ++i) step += w[i] * rotationVectorOf(result.mean.conjugate() * q[i]);
    step /= total;
    result.mean = canonical((result.mean * exp(Quaternion<double>::pure(step / 2))).normalized());
    result.iterations = k;
    result.lastStep = step.norm();
    // A step at rounding level cannot shrink further.
    if (result.lastStep <= tolerance) return result;
  }
  throw InvalidInput("the geodesic mean did not converge in " + std::to_string(maxIterations) + " iterations (last step " + formatNumber(result.lastStep) +
                     " rad); the rotations may be spread too widely for a unique mean");
}

std::vector<Quaternion<double>> randomRotations(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  // 53 random bits per number, the same on every platform (std's distributions are not).
  auto uniform = [&] { return double(engine() >> 11) * 0x1.0p-53; };
  std::vector<Quaternion<double>> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double u1 = uniform(), u2 = uniform(), u3 = uniform();
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    out.push_back(canonical(Quaternion<double>(b * std::cos(2 * kPi * u3), a * std::sin(2 * kPi * u2), a * std::cos(2 * kPi * u2), b * std::sin(2 * kPi * u3))));
  }
  return out;
}

Vector3<double> slerpAngularVelocity(const Quaternion<double>& q0, const Quaternion<double>& q1, AngularFrame frame, Arc arc) {
  const Quaternion<double> a = unit(q0, "q0");
  const Quaternion<double> b = chooseEndpoint(a, unit(q1, "q1"), arc);
  // log of the relative quaternion as it is (not its canonical form): the arc slerp takes.
  return (frame == AngularFrame::World ? log(b * a.conjugate()) : log(a.conjugate() * b)).v() * 2.0;
}

namespace {
/// The angular velocities per unit of the time `times` give (see angularVelocities).
std::vector<Vector3<double>> velocitiesAt(const std::vector<Quaternion<double>>& samples, const std::vector<double>& times, AngularFrame frame) {
  std::vector<Quaternion<double>> q;
  q.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) q.push_back(unit(samples[i], "sample " + std::to_string(i)));
  // The rotation vector from sample i to sample j, in the frame asked for.
  auto turn = [&](std::size_t i, std::size_t j) -> Vector3<double> {
    return rotationVectorOf(frame == AngularFrame::World ? q[j] * q[i].conjugate() : q[i].conjugate() * q[j]);
  };
  auto between = [&](std::size_t i, std::size_t j) -> Vector3<double> { return turn(i, j) / (times[j] - times[i]); };
  const std::size_t n = q.size();
  std::vector<Vector3<double>> w(n);
  // Inside, the turns back and forward, r(-h1) and r(h2) with r(h) = h w + h^2 w'/2 + O(h^3),
  // weighted to cancel the h^2 term on uneven times too.
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h1 = times[i] - times[i - 1], h2 = times[i + 1] - times[i];
    w[i] = (turn(i, i + 1) * (h1 * h1) - turn(i, i - 1) * (h2 * h2)) / (h1 * h2 * (h1 + h2));
  }
  if (n == 2) {
    w[0] = w[1] = between(0, 1);
    return w;
  }
  // At the ends, the rotation vectors to the next two samples, r(h) = h w + h^2 w'/2 + O(h^3),
  // combined to cancel the h^2 term: second order as inside.
  auto edge = [&](std::size_t a, std::size_t b, std::size_t c) -> Vector3<double> {
    const double h1 = times[b] - times[a], h2 = times[c] - times[a];
    return (between(a, b) * h1 * (h2 * h2) - between(a, c) * h2 * (h1 * h1)) / (h1 * h2 * (h2 - h1));
  };
  w[0] = edge(0, 1, 2);
  w[n - 1] = edge(n - 1, n - 2, n - 3);
  return w;
}
}  // namespace

std::vector<Vector3<double>> angularVelocities(const std::vector<Quaternion<double>>& samples, const std::vector<double>& times, AngularFrame frame) {
  checkSampleTimes(samples.size(), times);
  return perTime(velocitiesAt(samples, unitSpan(times), frame), times.back() - times.front(), 1, "angular velocity");
}

std::vector<Vector3<double>> angularAccelerations(const std::vector<Quaternion<double>>& samples, const std::vector<double>& times, AngularFrame frame) {
  checkSampleTimes(samples.size(), times);
  const std::vector<double> u = unitSpan(times);
  return perTime(derivative(velocitiesAt(samples, u, frame), u), times.back() - times.front(), 2, "angular acceleration");
}

std::size_t makeSignContinuous(std::vector<Quaternion<double>>& rotations) {
  std::size_t flipped = 0;
  for (std::size_t i = 1; i < rotations.size(); ++i) {
    if (rotations[i].dot(rotations[i - 1]) < 0) {
      rotations[i] = -rotations[i];
      ++flipped;
    }
  }
  return flipped;
}

void unwrapEuler(std::vector<Vector3<double>>& angles, const AxisOrder& order) {
  auto nearest = [](double angle, double to) { return angle + 2 * kPi * std::round((to - angle) / (2 * kPi)); };
  for (std::size_t i = 0; i < angles.size(); ++i) {
    if (!angles[i].allFinite()) throw InvalidInput("Euler triad " + std::to_string(i) + " is not finite");
  }
  for (std::size_t i = 1; i < angles.size(); ++i) {
    const Vector3<double>& before = angles[i - 1];
    const Vector3<double> a = angles[i];
    const Vector3<double> other(a[0] + kPi, order.isProper() ? -a[1] : kPi - a[1], a[2] + kPi);
    Vector3<double> best = a;
    double bestDistance = HUGE_VAL;
    for (const Vector3<double>& candidate : {a, other}) {
      Vector3<double> c;
      for (int k = 0; k < 3; ++k) c[k] = nearest(candidate[k], before[k]);
      const double distance = (c - before).cwiseAbs().sum();
      if (distance < bestDistance) best = c, bestDistance = distance;
    }
    angles[i] = best;
  }
}

}  // namespace quatviz
