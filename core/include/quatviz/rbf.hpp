#pragma once
/// @file rbf.hpp
/// @brief Radial-basis-function shape editing: a few handle points are moved, and every point of
/// the shape moves by the RBF interpolation of the handles' displacements,
///   d(x) = sum_j w_j phi(|x - h_j|) + A x + b,
/// with Gaussian, multiquadric, inverse multiquadric or thin-plate spline kernels. The affine
/// part (A, b) is fitted with the thin-plate spline, which then reproduces any affine deformation
/// exactly; it is optional with the others. The weights solve the (augmented) linear system with
/// Eigen's pivoted LU; its condition number is reported, and a handle set that leaves the system
/// singular or ill-conditioned is refused, naming the handles.

#include <array>
#include <string>
#include <vector>

#include "quatviz/quaternion.hpp"

namespace quatviz {

/// A closed triangle mesh.
struct TriangleMesh {
  std::vector<Vector3<double>> vertices;
  /// Counter-clockwise seen from outside.
  std::vector<std::array<int, 3>> triangles;
};

/// The unit sphere as an icosahedron subdivided `levels` times (0 to 5): 20 * 4^levels triangles
/// of nearly equal size, the shape the RBF lesson edits. Throws InvalidInput outside 0 to 5.
TriangleMesh icosphere(int levels);

enum class RbfKernel { Gaussian, Multiquadric, InverseMultiquadric, ThinPlate };

/// "gaussian", "multiquadric", "inverse-multiquadric", "thin-plate": also the order of allRbfKernels.
RbfKernel parseRbfKernel(const std::string& name);
std::string rbfKernelName(RbfKernel kernel);
const std::vector<RbfKernel>& allRbfKernels();
/// The kernel φ(r) as a formula in r and the scale s, e.g. "exp(−r²/s²)".
std::string rbfKernelFormula(RbfKernel kernel);

struct RbfOptions {
  RbfKernel kernel = RbfKernel::ThinPlate;
  /// The kernels' length scale (Gaussian, multiquadrics), in the handles' units; > 0.
  double scale = 1;
  /// Fit an affine part too (always for the thin-plate spline, which needs it).
  bool affine = true;
  /// Condition numbers above this are refused.
  double maxCondition = 1e12;
};

class RbfDeformation {
 public:
  /// Interpolates displacements `moved[j] - handles[j]` at the handles. Throws InvalidInput for
  /// non-finite points, coincident handles (named), too few handles for the affine part (4 not
  /// all in a plane), or a system whose condition number exceeds options.maxCondition.
  RbfDeformation(std::vector<Vector3<double>> handles, const std::vector<Vector3<double>>& moved, RbfOptions options = {});

  /// Where the point x goes: x + d(x).
  Vector3<double> apply(const Vector3<double>& x) const;
  std::vector<Vector3<double>> apply(const std::vector<Vector3<double>>& points) const;
  /// The 2-norm condition number of the system solved.
  double condition() const { return condition_; }
  const RbfOptions& options() const { return options_; }

 private:
  double kernel(double r) const;
  std::vector<Vector3<double>> handles_;
  RbfOptions options_;
  /// Weights, one row per handle, then the affine part (4 rows: A^T and b) when fitted.
  Eigen::Matrix<double, Eigen::Dynamic, 3> coefficients_;
  double condition_ = 1;
};

}  // namespace quatviz
