#include "quatviz/rbf.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <map>
#include <utility>

#include "quatviz/number_text.hpp"

namespace quatviz {

TriangleMesh icosphere(int levels) {
  if (levels < 0 || levels > 5) throw InvalidInput("icosphere: levels must be 0 to 5, got " + std::to_string(levels));
  const double g = (1 + std::sqrt(5.0)) / 2;
  TriangleMesh mesh;
  for (const auto& v : {Vector3<double>(-1, g, 0), Vector3<double>(1, g, 0), Vector3<double>(-1, -g, 0), Vector3<double>(1, -g, 0),
                        Vector3<double>(0, -1, g), Vector3<double>(0, 1, g), Vector3<double>(0, -1, -g), Vector3<double>(0, 1, -g),
                        Vector3<double>(g, 0, -1), Vector3<double>(g, 0, 1), Vector3<double>(-g, 0, -1), Vector3<double>(-g, 0, 1)}) {
    mesh.vertices.push_back(v.normalized());
  }
  mesh.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                    {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    // Each triangle into four, the new vertices (shared along an edge) pushed out to the sphere.
    std::map<std::pair<int, int>, int> middles;
    auto middle = [&](int a, int b) {
      const auto edge = std::minmax(a, b);
      if (const auto it = middles.find(edge); it != middles.end()) return it->second;
      mesh.vertices.push_back((mesh.vertices[std::size_t(a)] + mesh.vertices[std::size_t(b)]).normalized());
      return middles[edge] = int(mesh.vertices.size() - 1);
    };
    std::vector<std::array<int, 3>> finer;
    finer.reserve(mesh.triangles.size() * 4);
    for (const auto& [a, b, c] : mesh.triangles) {
      const int ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
      finer.push_back({a, ab, ca});
      finer.push_back({b, bc, ab});
      finer.push_back({c, ca, bc});
      finer.push_back({ab, bc, ca});
    }
    mesh.triangles = std::move(finer);
  }
  return mesh;
}

const std::vector<RbfKernel>& allRbfKernels() {
  static const std::vector<RbfKernel> all = {RbfKernel::Gaussian, RbfKernel::Multiquadric, RbfKernel::InverseMultiquadric, RbfKernel::ThinPlate};
  return all;
}

std::string rbfKernelFormula(RbfKernel kernel) {
  switch (kernel) {
    case RbfKernel::Gaussian: return "exp(−r²/s²)";
    case RbfKernel::Multiquadric: return "√(r² + s²)";
    case RbfKernel::InverseMultiquadric: return "1/√(r² + s²)";
    case RbfKernel::ThinPlate: return "r";
  }
  return "?";
}

RbfKernel parseRbfKernel(const std::string& name) {
  for (RbfKernel k : allRbfKernels()) {
    if (rbfKernelName(k) == name) return k;
  }
  throw InvalidInput("unknown RBF kernel " + quoted(name) + " (expected gaussian, multiquadric, inverse-multiquadric or thin-plate)");
}

std::string rbfKernelName(RbfKernel kernel) {
  switch (kernel) {
    case RbfKernel::Gaussian: return "gaussian";
    case RbfKernel::Multiquadric: return "multiquadric";
    case RbfKernel::InverseMultiquadric: return "inverse-multiquadric";
    case RbfKernel::ThinPlate: return "thin-plate";
  }
  return "?";
}

double RbfDeformation::kernel(double r) const {
  const double s = options_.scale;
  switch (options_.kernel) {
    case RbfKernel::Gaussian: return std::exp(-(r * r) / (s * s));
    case RbfKernel::Multiquadric: return std::sqrt(r * r + s * s);
    case RbfKernel::InverseMultiquadric: return 1 / std::sqrt(r * r + s * s);
    // The polyharmonic spline of 3D shape editing: phi(r) = r (the biharmonic kernel in R^3; r^2 log r
    // is its 2D counterpart), conditionally positive definite of order 1, hence the affine part.
    case RbfKernel::ThinPlate: return r;
  }
  return 0;
}

RbfDeformation::RbfDeformation(std::vector<Vector3<double>> handles, const std::vector<Vector3<double>>& moved, RbfOptions options)
    : handles_(std::move(handles)), options_(options) {
  if (options_.kernel == RbfKernel::ThinPlate) options_.affine = true;
  if (!(options_.scale > 0) || !std::isfinite(options_.scale)) throw InvalidInput("RBF scale must be a positive number");
  const std::size_t n = handles_.size();
  if (moved.size() != n) throw InvalidInput("RBF editing: " + std::to_string(n) + " handles but " + std::to_string(moved.size()) + " moved points");
  if (n == 0) throw InvalidInput("RBF editing needs at least one handle");
  for (std::size_t i = 0; i < n; ++i) {
    if (!handles_[i].allFinite() || !moved[i].allFinite()) throw InvalidInput("RBF editing: handle " + std::to_string(i) + " is not finite");
  }
  // Coincident handles make two equal rows: refused by name, not by a condition number.
  double extent = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < i; ++j) extent = std::max(extent, (handles_[i] - handles_[j]).norm());
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if ((handles_[i] - handles_[j]).norm() <= 1e-12 * std::max(extent, 1.0)) {
        throw InvalidInput("RBF editing: handles " + std::to_string(j) + " and " + std::to_string(i) + " coincide");
      }
    }
  }
  const std::size_t extra = options_.affine ? 4 : 0;
  if (options_.affine) {
    // The affine part needs 4 handles not in one plane (else A is not determined).
    Eigen::MatrixXd spread(3, n);
    for (std::size_t i = 0; i < n; ++i) spread.col(long(i)) = handles_[i] - handles_[0];
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(spread);
    const auto& sigma = svd.singularValues();
    if (n < 4 || sigma.size() < 3 || sigma(2) <= 1e-9 * std::max(sigma(0), 1e-300)) {
      throw InvalidInput("RBF editing with an affine part needs 4 handles not all in one plane; handles 0 to " + std::to_string(n - 1) +
                         (n < 4 ? " are too few" : " lie in a plane"));
    }
  }
  const long size = long(n + extra);
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(size, size);
  Eigen::Matrix<double, Eigen::Dynamic, 3> rhs = Eigen::Matrix<double, Eigen::Dynamic, 3>::Zero(size, 3);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) system(long(i), long(j)) = kernel((handles_[i] - handles_[j]).norm());
    rhs.row(long(i)) = (moved[i] - handles_[i]).transpose();
    if (options_.affine) {
      for (int a = 0; a < 3; ++a) system(long(i), long(n) + a) = system(long(n) + a, long(i)) = handles_[i][a];
      system(long(i), long(n) + 3) = system(long(n) + 3, long(i)) = 1;
    }
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(system);
  const auto& sigma = svd.singularValues();
  condition_ = sigma(sigma.size() - 1) > 0 ? sigma(0) / sigma(sigma.size() - 1) : HUGE_VAL;
  if (!(condition_ <= options_.maxCondition)) {
    throw InvalidInput("RBF editing: the system for handles 0 to " + std::to_string(n - 1) + " is ill-conditioned (condition number " +
                       formatNumber(condition_) + " over " + formatNumber(options_.maxCondition) + "); move the handles apart or change the scale");
  }
  coefficients_ = system.fullPivLu().solve(rhs);
}

Vector3<double> RbfDeformation::apply(const Vector3<double>& x) const {
  const std::size_t n = handles_.size();
  Vector3<double> d = Vector3<double>::Zero();
  for (std::size_t j = 0; j < n; ++j) d += coefficients_.row(long(j)).transpose() * kernel((x - handles_[j]).norm());
  if (options_.affine) {
    for (int a = 0; a < 3; ++a) d += coefficients_.row(long(n) + a).transpose() * x[a];
    d += coefficients_.row(long(n) + 3).transpose();
  }
  return x + d;
}

std::vector<Vector3<double>> RbfDeformation::apply(const std::vector<Vector3<double>>& points) const {
  std::vector<Vector3<double>> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(apply(p));
  return out;
}

}  // namespace quatviz
