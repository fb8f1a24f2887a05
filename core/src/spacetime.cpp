#include "quatviz/spacetime.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>

#include "quatviz/interpolation.hpp"
#include "quatviz/key_times.hpp"
#include "quatviz/limits.hpp"
#include "quatviz/metrics.hpp"

namespace quatviz {

namespace {

using Vec3 = Vector3<double>;
using Mat3 = Matrix3<double>;

/// The rotation vector of a unit quaternion, the short way (|result| <= pi).
Vec3 rotationVector(Quaternion<double> r) {
  if (r.w() < 0) r = -r;
  const double s = r.v().norm();
  if (s < 1e-300) return 2 * r.v();
  return r.v() * (2 * std::atan2(s, r.w()) / s);
}

Quaternion<double> fromRotationVector(const Vec3& phi) {
  const double angle = phi.norm();
  if (angle < 1e-300) return Quaternion<double>(1, 0, 0, 0);
  return Quaternion<double>(std::cos(angle / 2), phi * (std::sin(angle / 2) / angle));
}

Mat3 hat(const Vec3& v) {
  Mat3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// The inverse of SO(3)'s right Jacobian: log(exp(phi) exp(d)) = phi + J_r^-1(phi) d + O(d^2); the
/// left one is the same with -phi.
Mat3 inverseRightJacobian(const Vec3& phi) {
  const double theta = phi.norm();
  const Mat3 k = hat(phi);
  // The coefficient of [phi]x^2, by its series near 0 (1/12 + theta^2/720).
  const double c = theta < 1e-4 ? 1.0 / 12 + theta * theta / 720
                                : 1 / (theta * theta) - (1 + std::cos(theta)) / (2 * theta * std::sin(theta));
  return Mat3::Identity() + 0.5 * k + c * k * k;
}

/// The residual blocks of a grid: the energy is their sum of squares.
struct Problem {
  std::vector<double> t, h;
  EndCondition ends;

  std::size_t n() const { return t.size() - 1; }

  /// Residual blocks (3 each) r_i = sqrt(weight_i) a_i, in order: the rest end at 0, interior
  /// samples, the rest end at N.
  std::vector<Vec3> residuals(const std::vector<Vec3>& phi) const {
    std::vector<Vec3> r;
    const std::size_t N = n();
    if (ends == EndCondition::Rest) r.push_back(std::sqrt(h[0] / 2) * 2 * phi[0] / (h[0] * h[0]));
    for (std::size_t i = 1; i < N; ++i) {
      const double c = (h[i - 1] + h[i]) / 2;
      // sqrt(c) a_i with a_i = (w_{i+1/2} - w_{i-1/2}) / c.
      r.push_back((phi[i] / h[i] - phi[i - 1] / h[i - 1]) / std::sqrt(c));
    }
    if (ends == EndCondition::Rest) r.push_back(-std::sqrt(h[N - 1] / 2) * 2 * phi[N - 1] / (h[N - 1] * h[N - 1]));
    return r;
  }
};

std::vector<Vec3> stepVectors(const std::vector<Quaternion<double>>& q) {
  std::vector<Vec3> phi(q.size() - 1);
  for (std::size_t i = 0; i + 1 < q.size(); ++i) phi[i] = rotationVector(q[i].conjugate() * q[i + 1]);
  return phi;
}

double energyOf(const std::vector<Vec3>& r) {
  double e = 0;
  for (const auto& x : r) e += x.squaredNorm();
  return e;
}

}  // namespace

std::vector<double> spaceTimeGrid(const std::vector<double>& keyTimes, int steps) {
  checkSampleTimes(keyTimes.size(), keyTimes, "keyTimes");
  const std::size_t segments = keyTimes.size() - 1;
  if (steps < int(segments) || steps > kMaxSpaceTimeSteps) {
    throw InvalidInput("space-time optimization needs " + std::to_string(segments) + " to " + std::to_string(kMaxSpaceTimeSteps) +
                       " steps, got " + std::to_string(steps));
  }
  const double total = keyTimes.back() - keyTimes.front();
  std::vector<int> counts(segments);
  int sum = 0;
  for (std::size_t k = 0; k < segments; ++k) {
    counts[k] = std::max(1, int(std::lround(steps * (keyTimes[k + 1] - keyTimes[k]) / total)));
    sum += counts[k];
  }
  // Exactly `steps`: take from the segments with the shortest steps, give to the longest.
  auto stepOf = [&](std::size_t k) { return (keyTimes[k + 1] - keyTimes[k]) / counts[k]; };
  while (sum > steps) {
    std::size_t best = segments;
    for (std::size_t k = 0; k < segments; ++k) {
      if (counts[k] > 1 && (best == segments || stepOf(k) < stepOf(best))) best = k;
    }
    --counts[best], --sum;
  }
  while (sum < steps) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < segments; ++k) {
      if (stepOf(k) > stepOf(best)) best = k;
    }
    ++counts[best], ++sum;
  }
  std::vector<double> t{keyTimes.front()};
  for (std::size_t k = 0; k < segments; ++k) {
    for (int j = 1; j < counts[k]; ++j) t.push_back(keyTimes[k] + (keyTimes[k + 1] - keyTimes[k]) * j / counts[k]);
    t.push_back(keyTimes[k + 1]);
  }
  return t;
}

AccelerationMeasure measureAcceleration(const std::vector<Quaternion<double>>& samples, const std::vector<double>& times, EndCondition ends) {
  if (samples.size() != times.size() || samples.size() < 3) throw InvalidInput("measuring acceleration needs 3 or more samples with their times");
  Problem p{times, {}, ends};
  for (std::size_t i = 0; i + 1 < times.size(); ++i) p.h.push_back(times[i + 1] - times[i]);
  std::vector<Quaternion<double>> q;
  for (const auto& s : samples) q.push_back(s.normalized());
  const auto r = p.residuals(stepVectors(q));
  AccelerationMeasure m;
  m.energy = energyOf(r);
  // |a_i| = |r_i| / sqrt(weight_i).
  std::size_t row = 0;
  const std::size_t N = p.n();
  auto weightAt = [&](std::size_t block) {
    if (ends == EndCondition::Rest) {
      if (block == 0) return p.h[0] / 2;
      if (block == r.size() - 1) return p.h[N - 1] / 2;
      const std::size_t i = block;
      return (p.h[i - 1] + p.h[i]) / 2;
    }
    const std::size_t i = block + 1;
    return (p.h[i - 1] + p.h[i]) / 2;
  };
  for (; row < r.size(); ++row) m.maxAcceleration = std::max(m.maxAcceleration, r[row].norm() / std::sqrt(weightAt(row)));
  return m;
}

std::vector<double> angularAccelerations(const std::vector<Quaternion<double>>& samples, const std::vector<double>& times) {
  if (samples.size() != times.size() || samples.size() < 3) throw InvalidInput("angular accelerations need 3 or more samples with their times");
  std::vector<Quaternion<double>> q;
  for (const auto& s : samples) q.push_back(s.normalized());
  const std::vector<Vec3> phi = stepVectors(q);
  std::vector<double> a;
  for (std::size_t i = 1; i + 1 < q.size(); ++i) {
    const double h0 = times[i] - times[i - 1], h1 = times[i + 1] - times[i];
    a.push_back((phi[i] / h1 - phi[i - 1] / h0).norm() / ((h0 + h1) / 2));
  }
  return a;
}

SpaceTimePath optimizeSpaceTime(const std::vector<Quaternion<double>>& keys, const std::vector<double>& keyTimes, int steps, EndCondition ends,
                                bool chainKeys) {
  if (keys.size() != keyTimes.size()) throw InvalidInput("space-time optimization: " + std::to_string(keys.size()) + " keys but " +
                                                         std::to_string(keyTimes.size()) + " key times");
  std::vector<Quaternion<double>> chained;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (!keys[k].isFinite() || !(keys[k].coeffs().cwiseAbs().maxCoeff() > 0)) {
      throw InvalidInput("space-time optimization: key " + std::to_string(k) + " is not a rotation (zero or not finite)");
    }
    Quaternion<double> q = keys[k].normalized();
    // Each key on the side of the one before: the path takes the short way between keys.
    if (chainKeys && !chained.empty() && chained.back().dot(q) < 0) q = -q;
    chained.push_back(q);
  }
  SpaceTimePath out;
  out.times = spaceTimeGrid(keyTimes, steps);
  const std::size_t N = out.times.size() - 1;
  // Optimized over a unit span: the optimum does not depend on the time scale, while steps of
  // 1e-150 would overflow in the 1/h^2 of the accelerations. Energies are scaled back at the end.
  const double start = out.times.front(), span = out.times.back() - start;
  std::vector<double> unitTimes;
  unitTimes.reserve(N + 1);
  for (double t : out.times) unitTimes.push_back((t - start) / span);
  unitTimes.back() = 1;
  Problem p{unitTimes, {}, ends};
  for (std::size_t i = 0; i < N; ++i) p.h.push_back(unitTimes[i + 1] - unitTimes[i]);

  // Start from slerp between consecutive keys; the keys are fixed, the rest are the unknowns.
  std::vector<int> unknown(N + 1, -1);
  std::vector<Quaternion<double>>& q = out.samples;
  q.resize(N + 1);
  int F = 0;
  for (std::size_t i = 0, k = 0; i <= N; ++i) {
    while (k + 1 < keyTimes.size() - 1 && out.times[i] >= keyTimes[k + 1]) ++k;
    const bool isKey = std::find(keyTimes.begin(), keyTimes.end(), out.times[i]) != keyTimes.end();
    const double u = (out.times[i] - keyTimes[k]) / (keyTimes[k + 1] - keyTimes[k]);
    q[i] = slerp(chained[k], chained[k + 1], std::clamp(u, 0.0, 1.0), Arc::AsGiven);
    if (isKey) {
      q[i] = chained[std::size_t(std::find(keyTimes.begin(), keyTimes.end(), out.times[i]) - keyTimes.begin())];
    } else {
      unknown[i] = F++;
    }
  }

  std::vector<Vec3> phi = stepVectors(q);
  std::vector<Vec3> r = p.residuals(phi);
  double energy = energyOf(r);
  double damping = 0;
  const int blocks = int(r.size());
  out.freeSamples = std::size_t(F);
  // Nothing to move, or a path without acceleration already: the optimum as it stands.
  out.converged = F == 0 || energy == 0;
  for (int iteration = 0; iteration < kSpaceTimeIterations && !out.converged; ++iteration) {
    out.iterations = iteration + 1;
    // The Jacobian of the residual blocks in the free samples' tangent spaces (q_i exp(d_i)).
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(std::size_t(blocks) * 27);
    auto add = [&](int block, std::size_t sample, const Mat3& m) {
      if (unknown[sample] < 0) return;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) entries.emplace_back(3 * block + a, 3 * unknown[sample] + b, m(a, b));
    };
    int block = 0;
    // d phi_i = J_r^-1(phi_i) d_{i+1} - J_l^-1(phi_i) d_i, with J_l^-1(phi) = J_r^-1(-phi).
    auto addStep = [&](int row, std::size_t i, double scale) {
      add(row, i + 1, scale * inverseRightJacobian(phi[i]));
      add(row, i, -scale * inverseRightJacobian(-phi[i]));
    };
    if (ends == EndCondition::Rest) addStep(block++, 0, std::sqrt(p.h[0] / 2) * 2 / (p.h[0] * p.h[0]));
    for (std::size_t i = 1; i < N; ++i, ++block) {
      const double c = (p.h[i - 1] + p.h[i]) / 2, s = 1 / std::sqrt(c);
      addStep(block, i, s / p.h[i]);
      addStep(block, i - 1, -s / p.h[i - 1]);
    }
    if (ends == EndCondition::Rest) addStep(block++, N - 1, -std::sqrt(p.h[N - 1] / 2) * 2 / (p.h[N - 1] * p.h[N - 1]));
    Eigen::SparseMatrix<double> J(3 * blocks, 3 * F);
    J.setFromTriplets(entries.begin(), entries.end());
    Eigen::VectorXd residual(3 * blocks);
    for (int b = 0; b < blocks; ++b) residual.segment<3>(3 * b) = r[std::size_t(b)];
    const Eigen::SparseMatrix<double> normal = Eigen::SparseMatrix<double>(J.transpose()) * J;
    const Eigen::VectorXd gradient = J.transpose() * residual;
    // Gauss-Newton, damped (Levenberg) only when a full step would not lower the energy.
    bool accepted = false;
    for (int attempt = 0; attempt < 40 && !accepted; ++attempt) {
      Eigen::SparseMatrix<double> system = normal;
      if (damping > 0) {
        for (int k = 0; k < system.rows(); ++k) system.coeffRef(k, k) += damping;
      }
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
      if (solver.info() != Eigen::Success) {
        damping = std::max(damping * 10, 1e-12 * normal.diagonal().maxCoeff());
        continue;
      }
      const Eigen::VectorXd step = -solver.solve(gradient);
      std::vector<Quaternion<double>> trial = q;
      for (std::size_t i = 0; i <= N; ++i) {
        if (unknown[i] >= 0) trial[i] = (q[i] * fromRotationVector(step.segment<3>(3 * unknown[i]))).normalized();
      }
      const std::vector<Vec3> trialPhi = stepVectors(trial);
      const std::vector<Vec3> trialR = p.residuals(trialPhi);
      const double trialEnergy = energyOf(trialR);
      out.lastStep = step.cwiseAbs().maxCoeff();
      // Near the optimum the energy changes by less than its rounding: a step that does not
      // raise it beyond that is taken, and the steps shrink to rounding size.
      if (trialEnergy <= energy * (1 + 1e-13)) {
        q = std::move(trial), phi = trialPhi, r = trialR;
        energy = trialEnergy;
        damping /= 4;
        accepted = true;
        if (out.lastStep < 1e-12) out.converged = true;
      } else {
        damping = std::max(damping * 4, 1e-9 * normal.diagonal().maxCoeff());
      }
    }
    if (!accepted) break;
  }
  // E = sum c |a|^2 with c in time and a in 1/time^2: E / span^3, |a| / span^2 (each division
  // alone, so that a span of 1e-100 overflows to infinity rather than its cube to 0 first).
  const AccelerationMeasure measure = measureAcceleration(q, unitTimes, ends);
  out.energy = measure.energy / span / span / span;
  out.maxAcceleration = measure.maxAcceleration / span / span;
  for (std::size_t k = 0; k < keyTimes.size(); ++k) {
    const std::size_t i = std::size_t(std::find(out.times.begin(), out.times.end(), keyTimes[k]) - out.times.begin());
    out.keyResidual = std::max(out.keyResidual, rotationDistance(q[i], keys[k].normalized()).radians());
  }
  return out;
}

}  // namespace quatviz
