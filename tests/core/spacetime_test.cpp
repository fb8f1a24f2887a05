// Space-time optimization checked against known optima: slerp at constant speed for two keys with
// free ends, slerp timed by 3t^2 - 2t^3 with rest ends, and never more energy than the smooth
// interpolating curves through the same keys.
#include "quatviz/spacetime.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "quatviz/orientation_curve.hpp"
#include "quatviz/interpolation.hpp"
#include "test_support.hpp"

namespace quatviz {
namespace {

Quaternion<double> axisAngle(double x, double y, double z, double degrees) {
  return quaternionFromAxisAngle<double>(Vector3<double>(x, y, z).normalized(), Angle<double>::degrees(degrees));
}

TEST(SpaceTime, TwoKeysWithFreeEndsGiveSlerpAtConstantSpeed) {
  const Quaternion<double> a = axisAngle(1, 2, 3, 20), b = axisAngle(-1, 0.5, 2, 150);
  const SpaceTimePath path = optimizeSpaceTime({a, b}, {0.0, 1.0}, 64, EndCondition::Free);
  ASSERT_EQ(path.samples.size(), 65u);
  for (std::size_t i = 0; i < path.samples.size(); ++i) {
    EXPECT_LT(rotationDistance(path.samples[i], slerp(a, b, path.times[i])).radians(), 1e-6) << i;
  }
  EXPECT_LT(path.energy, 1e-20);
  EXPECT_LE(path.keyResidual, 1e-12);
}

TEST(SpaceTime, TwoKeysWithRestEndsGiveSlerpTimedBySmoothstep) {
  const Quaternion<double> a = axisAngle(0, 0, 1, 0), b = axisAngle(1, 1, 0, 120);
  const SpaceTimePath path = optimizeSpaceTime({a, b}, {0.0, 1.0}, 256, EndCondition::Rest);
  double worst = 0;
  for (std::size_t i = 0; i < path.samples.size(); ++i) {
    const double t = path.times[i];
    worst = std::max(worst, rotationDistance(path.samples[i], slerp(a, b, 3 * t * t - 2 * t * t * t)).radians());
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_LE(path.keyResidual, 1e-12);
  // Its energy is the cubic's: 12 theta^2 for theta over a unit time.
  const double theta = rotationDistance(a, b).radians();
  EXPECT_NEAR(path.energy / (12 * theta * theta), 1.0, 1e-3);
}

TEST(SpaceTime, NeverMoreEnergyThanSquadOrTheBezierThroughTheSameKeys) {
  const std::vector<Quaternion<double>> keys{axisAngle(0, 0, 1, 0), axisAngle(1, 0, 0, 90), axisAngle(0, 1, 1, 160),
                                             axisAngle(1, -1, 0.5, 60), axisAngle(0.3, 0.2, 1, 200)};
  const std::vector<double> times{0, 0.7, 1.5, 2.0, 3.1};
  for (EndCondition ends : {EndCondition::Free, EndCondition::Rest}) {
    const SpaceTimePath path = optimizeSpaceTime(keys, times, 512, ends);
    EXPECT_LE(path.keyResidual, 1e-12);
    EXPECT_LT(path.lastStep, 1e-9) << "converged";
    for (MethodKind kind : {MethodKind::Squad, MethodKind::Bezier}) {
      const OrientationCurve<double> curve(kind, keys, KeyTimes<double>(times), Arc::Shortest);
      std::vector<Quaternion<double>> other;
      for (double t : path.times) other.push_back(curve.value(t));
      const AccelerationMeasure m = measureAcceleration(other, path.times, ends);
      EXPECT_LE(path.energy, m.energy) << int(kind);
    }
  }
}

TEST(SpaceTime, TheOptimumDoesNotDependOnTheUnitOfTime) {
  const std::vector<Quaternion<double>> keys{axisAngle(0, 0, 1, 0), axisAngle(1, 0, 0, 90), axisAngle(0, 1, 1, 160),
                                             axisAngle(1, -1, 0.5, 60)};
  const std::vector<double> unit{0, 0.7, 1.5, 2.0};
  for (EndCondition ends : {EndCondition::Free, EndCondition::Rest}) {
    const SpaceTimePath reference = optimizeSpaceTime(keys, unit, 256, ends);
    EXPECT_TRUE(reference.converged);
    EXPECT_EQ(reference.freeSamples, 256u - 3);
    // Seconds or microseconds, and key times 1e-150 apart, where 1/h^2 of the raw grid overflows.
    for (double scale : {1e-6, 1e6, 1e-150}) {
      std::vector<double> times;
      for (double t : unit) times.push_back(t * scale);
      const SpaceTimePath path = optimizeSpaceTime(keys, times, 256, ends);
      ASSERT_EQ(path.samples.size(), reference.samples.size());
      EXPECT_TRUE(path.converged) << scale;
      for (std::size_t i = 0; i < path.samples.size(); ++i) {
        EXPECT_LT((path.samples[i].coeffs() - reference.samples[i].coeffs()).norm(), 1e-9) << scale << " " << i;
        EXPECT_NEAR(path.times[i], reference.times[i] * scale, 1e-15 * scale);
      }
      EXPECT_LE(path.keyResidual, 1e-12);
      if (scale > 1e-100) {
        // rad^2 / time^3 and rad / time^2.
        EXPECT_NEAR(path.energy * scale * scale * scale / reference.energy, 1.0, 1e-9) << scale;
        EXPECT_NEAR(path.maxAcceleration * scale * scale / reference.maxAcceleration, 1.0, 1e-9) << scale;
      } else {
        EXPECT_EQ(path.energy, std::numeric_limits<double>::infinity()) << "too large for a double, not NaN";
      }
    }
  }
}

TEST(SpaceTime, SaysWhenNoSampleIsFreeToMove) {
  const std::vector<Quaternion<double>> keys{axisAngle(0, 0, 1, 0), axisAngle(1, 0, 0, 90), axisAngle(0, 1, 1, 160)};
  // One step a segment: every sample is a key, the path the keys joined by slerp.
  const SpaceTimePath path = optimizeSpaceTime(keys, {0.0, 1.0, 2.0}, 2, EndCondition::Free);
  EXPECT_EQ(path.freeSamples, 0u);
  EXPECT_TRUE(path.converged);
  EXPECT_EQ(path.iterations, 0);
}

TEST(SpaceTime, BadInputIsRefused) {
  const auto a = axisAngle(0, 0, 1, 0), b = axisAngle(1, 0, 0, 90);
  EXPECT_THROW(optimizeSpaceTime({a}, {0.0}, 10, EndCondition::Free), InvalidInput);
  EXPECT_THROW(optimizeSpaceTime({a, b}, {0.0, 0.0}, 10, EndCondition::Free), InvalidInput);
  EXPECT_THROW(optimizeSpaceTime({a, Quaternion<double>(0, 0, 0, 0)}, {0.0, 1.0}, 10, EndCondition::Free), InvalidInput);
  EXPECT_THROW(optimizeSpaceTime({a, b}, {0.0, 1.0}, 0, EndCondition::Free), InvalidInput);
  EXPECT_THROW(optimizeSpaceTime({a, b}, {0.0, 1.0}, 1000001, EndCondition::Free), InvalidInput);
  // The grid holds every key time, with steps in proportion to the segments.
  const auto grid = spaceTimeGrid({0, 1, 3}, 9);
  EXPECT_EQ(grid.size(), 10u);
  EXPECT_EQ(grid[3], 1.0);
  EXPECT_EQ(grid.back(), 3.0);
}

}  // namespace
}  // namespace quatviz
