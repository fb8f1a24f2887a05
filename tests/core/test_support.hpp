#pragma once
// Shared helpers of the core tests: scalar-dependent tolerances, seeded random inputs, and
// comparisons of quaternions as 4-vectors or as rotations.

#include <gtest/gtest.h>

#include <random>

#include "quatviz/conversions.hpp"

namespace quatviz::test {

template <typename S>
inline constexpr bool isDouble = std::is_same_v<S, double>;

/// Tolerances per scalar: `tight` for a handful of operations, `loose` for long chains.
template <typename S>
struct Tolerance;
template <>
struct Tolerance<double> {
  static constexpr double tight = 1e-13;
  static constexpr double loose = 1e-10;
};
template <>
struct Tolerance<float> {
  static constexpr float tight = 5e-6f;
  static constexpr float loose = 1e-4f;
};

using Scalars = ::testing::Types<float, double>;

/// A fixed-seed generator, so failures reproduce.
inline std::mt19937_64& rng() {
  static std::mt19937_64 engine(20261213);
  return engine;
}

template <typename S>
S uniform(S lo, S hi) {
  return std::uniform_real_distribution<double>(double(lo), double(hi))(rng());
}

/// A uniformly distributed unit quaternion (normalized Gaussian 4-vector).
template <typename S>
Quaternion<S> randomUnit() {
  std::normal_distribution<double> n;
  Vector4<double> c(n(rng()), n(rng()), n(rng()), n(rng()));
  c.normalize();
  return Quaternion<double>::fromCoeffs(c).template cast<S>();
}

template <typename S>
Vector3<S> randomUnitVector() {
  std::normal_distribution<double> n;
  Vector3<double> v(n(rng()), n(rng()), n(rng()));
  return v.normalized().template cast<S>();
}

template <typename S>
::testing::AssertionResult quatNear(const Quaternion<S>& a, const Quaternion<S>& b, S tol) {
  const S d = (a - b).coeffs().cwiseAbs().maxCoeff();
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "quaternions differ by " << d << " > " << tol << "\n  a = "
                                       << a.coeffs().transpose() << "\n  b = " << b.coeffs().transpose();
}

/// Equal as rotations: q and -q count as the same.
template <typename S>
::testing::AssertionResult sameRotation(const Quaternion<S>& a, const Quaternion<S>& b, S tol) {
  const Quaternion<S> bb = a.dot(b) < S(0) ? -b : b;
  return quatNear(a, bb, tol);
}

template <typename S>
::testing::AssertionResult matrixNear(const Matrix3<S>& a, const Matrix3<S>& b, S tol) {
  const S d = (a - b).cwiseAbs().maxCoeff();
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "matrices differ by " << d << " > " << tol << "\n" << a << "\n--\n" << b;
}

}  // namespace quatviz::test
