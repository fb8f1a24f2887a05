#pragma once
/// @file spacetime.hpp
/// @brief Space-time optimization of an orientation path: of all paths through the keys, the one
/// that minimizes the integral of the squared angular acceleration, discretized on S^3 and solved
/// on the manifold by Gauss-Newton (Eigen sparse Cholesky in the tangent spaces).
///
/// The path is N + 1 unit quaternions q_0 .. q_N at times t_0 .. t_N, each key a grid point (its
/// segment cut into steps in proportion to its duration). Between samples the body turns at
/// w_{i+1/2} = log(q_i^-1 q_{i+1}) / h_i (rotation vector, body frame); at sample i its angular
/// acceleration is a_i = (w_{i+1/2} - w_{i-1/2}) / c_i with c_i = (h_{i-1} + h_i) / 2, and the
/// energy is E = sum c_i |a_i|^2. Free ends add nothing at the ends (the discrete natural spline);
/// rest ends start and stop at angular velocity 0 (a mirrored sample beyond each end).

#include <vector>

#include "quatviz/quaternion.hpp"

namespace quatviz {

enum class EndCondition { Free, Rest };

struct SpaceTimePath {
  std::vector<double> times;
  std::vector<Quaternion<double>> samples;
  /// sum c_i |a_i|^2, in rad^2 / time^3 (infinite when that overflows a double: keys 1e-100 apart).
  double energy = 0;
  /// The largest |a_i|, in rad / time^2 (infinite likewise).
  double maxAcceleration = 0;
  int iterations = 0;
  /// Whether Gauss-Newton reached its optimum (a step under 1e-12 rad) within
  /// kSpaceTimeIterations; false when it stopped at the cap or no step lowered the energy.
  bool converged = false;
  /// The samples between keys that were optimized. 0 when the grid has one step per segment:
  /// every sample is a key, and the path is the keys joined by slerp.
  std::size_t freeSamples = 0;
  /// The largest angle between the path and a key at the key's time (rad).
  double keyResidual = 0;
  /// The size of the last Gauss-Newton step (rad): under 1e-12 when converged.
  double lastStep = 0;
};

/// The sample times: every key time, each segment cut into steps in proportion to its duration
/// (at least one), `steps` in all (at least one per segment).
std::vector<double> spaceTimeGrid(const std::vector<double>& keyTimes, int steps);

/// The energy and largest angular acceleration of any path sampled at `times`, as above.
struct AccelerationMeasure {
  double energy = 0, maxAcceleration = 0;
};
AccelerationMeasure measureAcceleration(const std::vector<Quaternion<double>>& samples, const std::vector<double>& times, EndCondition ends);

/// |a_i| at every inner sample (rad / time^2), as measureAcceleration has them.
std::vector<double> angularAccelerations(const std::vector<Quaternion<double>>& samples, const std::vector<double>& times);

/// The optimal path through unit `keys` at strictly increasing `keyTimes` with `steps` steps
/// (one per segment to kMaxSpaceTimeSteps); the same path, whatever the unit of time. Each key is put on the side of the one before (the short way)
/// unless `chainKeys` is false (the keys' signs already arranged). Throws InvalidInput for bad
/// keys, times or step counts.
SpaceTimePath optimizeSpaceTime(const std::vector<Quaternion<double>>& keys, const std::vector<double>& keyTimes, int steps,
                                EndCondition ends, bool chainKeys = true);

}  // namespace quatviz
