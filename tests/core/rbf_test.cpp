// RBF shape editing: the handles land where they were moved, the thin-plate spline with its
// affine part reproduces any affine deformation exactly, and handle sets that cannot determine the
// deformation are refused by name.
#include "quatviz/rbf.hpp"

#include <gmock/gmock.h>

#include <random>

#include "test_support.hpp"

namespace quatviz {
namespace {

using ::testing::HasSubstr;

std::vector<Vector3<double>> randomPoints(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vector3<double>> p;
  for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), u(rng));
  return p;
}

std::string errorOf(const std::vector<Vector3<double>>& handles, const std::vector<Vector3<double>>& moved, RbfOptions options = {}) {
  try {
    RbfDeformation d(handles, moved, options);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Rbf, EveryKernelPutsTheHandlesWhereTheyWereMoved) {
  std::mt19937 rng(3);
  const auto handles = randomPoints(rng, 12);
  auto moved = handles;
  for (auto& m : moved) m += randomPoints(rng, 1)[0] * 0.3;
  for (RbfKernel kernel : {RbfKernel::Gaussian, RbfKernel::Multiquadric, RbfKernel::InverseMultiquadric, RbfKernel::ThinPlate}) {
    for (bool affine : {false, true}) {
      const RbfDeformation d(handles, moved, {kernel, 0.8, affine});
      for (std::size_t j = 0; j < handles.size(); ++j) {
        EXPECT_LT((d.apply(handles[j]) - moved[j]).norm(), 1e-10) << rbfKernelName(kernel) << " " << affine << " " << j;
      }
      EXPECT_GT(d.condition(), 1);
      EXPECT_TRUE(std::isfinite(d.condition()));
    }
  }
}

TEST(Rbf, TheThinPlateSplineReproducesAnyAffineDeformationExactly) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const auto handles = randomPoints(rng, 8);
    Matrix3<double> a = Matrix3<double>::Random() * 0.5 + Matrix3<double>::Identity();
    const Vector3<double> b = Vector3<double>::Random();
    std::vector<Vector3<double>> moved;
    for (const auto& h : handles) moved.push_back(a * h + b);
    const RbfDeformation d(handles, moved, {RbfKernel::ThinPlate});
    // Everywhere, not only at the handles: the radial weights are zero.
    for (const auto& x : randomPoints(rng, 50)) EXPECT_LT((d.apply(x) - (a * x + b)).norm(), 1e-10);
  }
}

TEST(Rbf, HandleSetsThatCannotDetermineTheDeformationAreRefusedByName) {
  const std::vector<Vector3<double>> four{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  auto twice = four;
  twice.push_back({1, 0, 0});
  EXPECT_THAT(errorOf(twice, twice), HasSubstr("handles 1 and 4 coincide"));
  const std::vector<Vector3<double>> three{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THAT(errorOf(three, three), HasSubstr("needs 4 handles not all in one plane"));
  EXPECT_THAT(errorOf(three, three), HasSubstr("too few"));
  const std::vector<Vector3<double>> flat{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  EXPECT_THAT(errorOf(flat, flat), HasSubstr("lie in a plane"));
  // Without the affine part three handles are fine for a Gaussian.
  EXPECT_EQ(errorOf(three, three, {RbfKernel::Gaussian, 1, false}), "(accepted)");
  // A Gaussian far wider than the handles' spacing: every row nearly the same, refused with its condition number.
  std::vector<Vector3<double>> close;
  for (int i = 0; i < 10; ++i) close.push_back({0.001 * i, 0.0005 * i * i, 0.0001 * i * i * i});
  EXPECT_THAT(errorOf(close, close, {RbfKernel::Gaussian, 100, false}), HasSubstr("ill-conditioned (condition number"));
  EXPECT_THAT(errorOf(four, {{0, 0, 0}}), HasSubstr("4 handles but 1 moved points"));
  EXPECT_THAT(errorOf({{0, 0, NAN}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, four), HasSubstr("handle 0 is not finite"));
  EXPECT_THROW(parseRbfKernel("cubic"), InvalidInput);
  EXPECT_EQ(parseRbfKernel("inverse-multiquadric"), RbfKernel::InverseMultiquadric);
}

}  // namespace
}  // namespace quatviz
