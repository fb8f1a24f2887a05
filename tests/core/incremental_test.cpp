// The three incremental-rotation strategies: all follow the exact rotation, and their drift after
// many frames is measurable and ordered as the lecture suggests.
#include "quatviz/incremental.hpp"
#include "quatviz/interpolation.hpp"

#include "test_support.hpp"

namespace quatviz {
namespace {

template <typename S>
class IncrementalTest : public ::testing::Test {};
TYPED_TEST_SUITE(IncrementalTest, test::Scalars);

TYPED_TEST(IncrementalTest, EveryStrategyFollowsTheExactRotationAtFirst) {
  using S = TypeParam;
  for (auto strategy : {IncrementalStrategy::RotateObject, IncrementalStrategy::AccumulateMatrix,
                        IncrementalStrategy::RebuildMatrix}) {
    const auto run = simulateIncremental<S>(strategy, Vector3<S>(1, 2, 3), Angle<S>::degrees(1), 90);
    ASSERT_EQ(run.errorToExact.size(), 90u);
    EXPECT_LT(run.errorToExact.front(), test::Tolerance<S>::tight * 10);
    EXPECT_LT(run.errorToExact.back(), test::Tolerance<S>::loose * 10);
    // 90 frames of 1 deg about the axis: 90 deg in all.
    const Matrix3<S> expected = Eigen::AngleAxis<S>(Angle<S>::degrees(90).radians(), Vector3<S>(1, 2, 3).normalized())
                                    .toRotationMatrix();
    EXPECT_TRUE(test::matrixNear(run.final, expected, test::Tolerance<S>::loose * 10));
  }
}

TEST(IncrementalDrift, FloatDriftIsMeasurableAndRebuildingStaysOrthogonal) {
  const Vector3<float> axis(1, 2, 3);
  const auto delta = Angle<float>::degrees(0.1f);
  const int frames = 100000;
  const auto object = simulateIncremental<float>(IncrementalStrategy::RotateObject, axis, delta, frames);
  const auto accumulate = simulateIncremental<float>(IncrementalStrategy::AccumulateMatrix, axis, delta, frames);
  const auto rebuild = simulateIncremental<float>(IncrementalStrategy::RebuildMatrix, axis, delta, frames);
  // Repeated products lose orthogonality: the body shears and changes size.
  EXPECT_GT(object.orthogonalityError.back(), 1e-5f);
  EXPECT_GT(accumulate.orthogonalityError.back(), 1e-5f);
  // Rebuilding from the angle gives a rotation every frame; only the summed angle drifts.
  EXPECT_LT(rebuild.orthogonalityError.back(), 1e-5f);
  EXPECT_GT(rebuild.errorToExact.back(), 1e-5f);
  // Double precision drifts too, but by orders of magnitude less.
  const auto objectDouble = simulateIncremental<double>(IncrementalStrategy::RotateObject, axis.cast<double>(),
                                                        Angle<double>::degrees(0.1), frames);
  EXPECT_LT(objectDouble.errorToExact.back(), 1e-9);
  EXPECT_GT(objectDouble.errorToExact.back(), 0.0);
  EXPECT_LT(objectDouble.errorToExact.back() * 1e3, double(object.errorToExact.back()));
}

TEST(IncrementalDrift, BadArgumentsAreRefused) {
  EXPECT_THROW(simulateIncremental<double>(IncrementalStrategy::RebuildMatrix, Vector3<double>::Zero(),
                                           Angle<double>::degrees(1), 10),
               InvalidInput);
  EXPECT_THROW(simulateIncremental<double>(IncrementalStrategy::RebuildMatrix, Vector3<double>::UnitX(),
                                           Angle<double>::degrees(1), 0),
               InvalidInput);
  try {
    (void)simulateIncremental<double>(IncrementalStrategy::RebuildMatrix, Vector3<double>::UnitX(),
                                      Angle<double>::radians(std::numeric_limits<double>::infinity()), 10);
    ADD_FAILURE() << "an infinite angle was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "incremental rotation: the axis must be finite and non-zero, and the angle must be finite");
  }
  // A subnormal axis has a direction too.
  const auto run = simulateIncremental<double>(IncrementalStrategy::RebuildMatrix, Vector3<double>(0, 0, 1e-320),
                                               Angle<double>::degrees(90), 1);
  EXPECT_LT((run.final - axisRotation(Axis::Z, Angle<double>::degrees(90))).norm(), 1e-15);
}

}  // namespace
}  // namespace quatviz

namespace quatviz {
namespace {

TEST(IncrementalPath, FollowsSlerpFrameByFrameButEndsOffTheKeyByTheRounding) {
  const Quaternion<double> q1 = quaternionFromAxisAngle<double>(Vector3<double>(1, 0, 0), Angle<double>::degrees(20));
  const Quaternion<double> q2 = quaternionFromAxisAngle<double>(Vector3<double>(0, 1, 1), Angle<double>::degrees(140));
  const IncrementalPath<double> path(q1, q2);
  const SlerpPath<double> slerp(q1, q2);
  EXPECT_EQ(path.value(0.0).coeffs(), q1.coeffs());
  // Single-precision frames: within a few float roundings per frame of slerp, never exactly on it.
  double worst = 0;
  for (int i = 1; i <= 100; ++i) {
    const double t = i / 100.0;
    worst = std::max(worst, rotationDistance(path.value(t).normalized(), slerp.value(t)).radians());
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(path.endError().radians(), 0.0);
  EXPECT_LT(path.endError().radians(), 1e-3);
  // Not renormalized: the norm wanders from 1 by the rounding too.
  EXPECT_NE(path.value(1.0).norm(), 1.0);
  EXPECT_NEAR(path.value(1.0).norm(), 1.0, 1e-4);
  EXPECT_EQ(makePath(Method::parse("incremental"), KeyRotation<double>::fromQuaternion(q1), KeyRotation<double>::fromQuaternion(q2))
                ->value(0.5)
                .coeffs(),
            path.value(0.5).coeffs());
}

}  // namespace
}  // namespace quatviz
