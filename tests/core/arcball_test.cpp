// Shoemake's arcball: points land on the ball, a drag turns by twice its arc about the axis
// perpendicular to it, and drags compose.
#include "quatviz/arcball.hpp"

#include <gtest/gtest.h>

#include "quatviz/conversions.hpp"

namespace quatviz {
namespace {

TEST(Arcball, PointsLieOnTheBallAndOutsidePointsOnItsRim) {
  EXPECT_NEAR(arcballPoint(0.3, -0.4).norm(), 1, 1e-15);
  EXPECT_EQ(arcballPoint(0.0, 0.0), Vector3<double>(0, 0, 1));
  const Vector3<double> rim = arcballPoint(3.0, 4.0);
  EXPECT_NEAR((rim - Vector3<double>(0.6, 0.8, 0)).norm(), 0, 1e-15);
  EXPECT_THROW(arcballPoint(std::nan(""), 0.0), InvalidInput);
}

TEST(Arcball, ADragTurnsByTwiceItsArcAboutThePerpendicular) {
  // From the centre to the rim along x: a quarter arc, so half a turn about y.
  const Quaternion<double> q = arcballRotation(arcballPoint(0.0, 0.0), arcballPoint(1.0, 0.0));
  const AxisAngle<double> aa = axisAngleFromQuaternion(q);
  EXPECT_NEAR(aa.angle.degrees(), 180, 1e-12);
  EXPECT_NEAR((aa.axis - Vector3<double>(0, 1, 0)).norm(), 0, 1e-12);
  // The ball's front point follows the drag's direction: rotating a by q moves it past b.
  const Quaternion<double> small = arcballRotation(arcballPoint(0.0, 0.0), arcballPoint(0.1, 0.0));
  EXPECT_GT(rotate(small, Vector3<double>(0, 0, 1)).x(), 0);
}

TEST(Arcball, DragsComposeLikeTheirArcs) {
  const Vector3<double> a = arcballPoint(-0.2, 0.1), b = arcballPoint(0.3, 0.25), c = arcballPoint(0.1, -0.5);
  // Along one great circle, a -> b then b -> c is a -> c.
  const Vector3<double> axis = a.cross(c).normalized();
  const Vector3<double> mid = (a + c).normalized();
  ASSERT_NEAR(mid.dot(axis), 0, 1e-15);
  const Quaternion<double> direct = arcballRotation(a, c);
  const Quaternion<double> stepwise = arcballRotation(mid, c) * arcballRotation(a, mid);
  EXPECT_NEAR(rotationDistance(direct, stepwise).radians(), 0, 1e-7);
  (void)b;
}

}  // namespace
}  // namespace quatviz
