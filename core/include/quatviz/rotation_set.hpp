#pragma once
/// @file rotation_set.hpp
/// @brief Tools for sets and sequences of rotations: distances, means, seeded random rotations,
/// angular velocity and acceleration of a path, quaternion sign continuity and Euler-angle
/// unwrapping.
///
/// Two means, because "the average rotation" has two standard answers:
///  - the chordal L2 mean minimizes the sum of squared Frobenius distances ||R - R_i||^2 between
///    rotation matrices; it has a closed form, the eigenvector of the largest eigenvalue of
///    sum w_i q_i q_i^T (Markley et al. 2007; what scipy's Rotation.mean computes);
///  - the geodesic (Karcher) mean minimizes the sum of squared rotation angles between R and the
///    R_i, the intrinsic distance of SO(3); it is found by averaging in the tangent space and
///    stepping along the mean, until the step is below a tolerance.
/// They agree for rotations close together and differ by O(spread^3) otherwise.

#include <cstdint>
#include <vector>

#include "quatviz/conversions.hpp"
#include "quatviz/interpolation.hpp"

namespace quatviz {

// -- Distances --------------------------------------------------------------------------------

/// The angle of the rotation from a to b, in [0, pi] (the geodesic distance of SO(3)).
double geodesicDistance(const Quaternion<double>& a, const Quaternion<double>& b);
/// ||R(a) - R(b)||_F = 2 sqrt(2) sin(theta / 2), from the quaternions without forming matrices.
double chordalDistance(const Quaternion<double>& a, const Quaternion<double>& b);
/// min(||a - b||, ||a + b||): the quaternion metric, blind to the sign of either.
double quaternionDistance(const Quaternion<double>& a, const Quaternion<double>& b);

// -- Means ------------------------------------------------------------------------------------

/// The chordal L2 mean of unit quaternions with non-negative weights (empty: all 1), with w >= 0.
/// Throws InvalidInput for no rotations, a zero or non-finite quaternion, weights of another
/// count, negative or all-zero weights, or a set with no unique mean (a tie of eigenvalues).
Quaternion<double> chordalMean(const std::vector<Quaternion<double>>& rotations, const std::vector<double>& weights = {});

struct GeodesicMean {
  Quaternion<double> mean;
  int iterations = 0;
  /// The angle of the last step (radians).
  double lastStep = 0;
};

/// The geodesic (Karcher) mean, started from the chordal mean and iterated until a step is under
/// `tolerance` radians. Throws InvalidInput as chordalMean does, and when the iteration does not
/// converge in `maxIterations` (rotations spread over more than a hemisphere of directions).
GeodesicMean geodesicMean(const std::vector<Quaternion<double>>& rotations, const std::vector<double>& weights = {},
                          double tolerance = 1e-14, int maxIterations = 200);

// -- Random rotations -------------------------------------------------------------------------

/// `count` rotations uniform on SO(3) (Shoemake's subgroup algorithm), with w >= 0, from a 64-bit
/// Mersenne twister seeded with `seed`: the same on every platform for the same seed.
std::vector<Quaternion<double>> randomRotations(std::size_t count, std::uint64_t seed);

// -- Angular velocity and acceleration --------------------------------------------------------

enum class AngularFrame { World, Body };

/// The constant angular velocity of slerp from q0 to q1 over a unit of time (rad per unit t):
/// 2 log(q1 q0^-1) in the world frame, 2 log(q0^-1 q1) in the body frame, on the arc slerp takes.
Vector3<double> slerpAngularVelocity(const Quaternion<double>& q0, const Quaternion<double>& q1, AngularFrame frame = AngularFrame::World,
                                     Arc arc = Arc::Shortest);

/// The angular velocity at each sample of a sampled path, from the rotation vectors to its
/// neighbours (2 log(q_{i+1} q_i^-1) forward in the world frame, 2 log(q_i^-1 q_{i+1}) in the body
/// frame) weighted by the uneven times so that the error is second order everywhere, the ends
/// included (one-sided through three samples); exact for a path of constant angular velocity. Throws InvalidInput for fewer
/// than 2 samples, times that do not increase, or zero or non-finite quaternions.
std::vector<Vector3<double>> angularVelocities(const std::vector<Quaternion<double>>& samples, const std::vector<double>& times,
                                               AngularFrame frame = AngularFrame::World);

/// The angular acceleration at each sample: the derivative of angularVelocities by the same
/// differences (world frame; in the body frame the derivative of the body angular velocity).
std::vector<Vector3<double>> angularAccelerations(const std::vector<Quaternion<double>>& samples, const std::vector<double>& times,
                                                  AngularFrame frame = AngularFrame::World);

// -- Sequences --------------------------------------------------------------------------------

/// Flips q_i to -q_i wherever it is on the other side of S^3 from q_{i-1}, so that a sequence of
/// orientations has no sign jumps (the double cover): the same rotations, a continuous path.
/// Returns how many were flipped.
std::size_t makeSignContinuous(std::vector<Quaternion<double>>& rotations);

/// Blender's Euler discontinuity filter: each triad (radians) replaced by the equivalent one --
/// shifted by whole turns, or the other solution of the same rotation, (a + pi, pi - b, c + pi)
/// for Tait-Bryan orders and (a + pi, -b, c + pi) for proper ones -- nearest the triad before it,
/// so that angle curves have no jumps of 2 pi. Every triad still gives its rotation.
void unwrapEuler(std::vector<Vector3<double>>& angles, const AxisOrder& order);

}  // namespace quatviz
