// Every representation round-trips, Euler and fixed triads are each other in reverse, and gimbal
// lock gives a canonical triad in every order.
#include "quatviz/conversions.hpp"
#include "quatviz/key_rotation.hpp"

#include "test_support.hpp"

namespace quatviz {
namespace {

using test::matrixNear;
using test::randomUnit;
using test::sameRotation;
using test::Tolerance;

template <typename S>
class ConversionsTest : public ::testing::Test {};
TYPED_TEST_SUITE(ConversionsTest, test::Scalars);

template <typename S>
EulerAngles<S> triad(AngleConvention c, const AxisOrder& order, S a, S b, S g) {
  EulerAngles<S> e;
  e.convention = c;
  e.order = order;
  e.angles = {Angle<S>::degrees(a), Angle<S>::degrees(b), Angle<S>::degrees(g)};
  return e;
}

TYPED_TEST(ConversionsTest, AxisAngleIsTheLectureFormulaAndRoundTrips) {
  using S = TypeParam;
  const auto q = quaternionFromAxisAngle(Vector3<S>(0, 0, 2), Angle<S>::degrees(90));
  EXPECT_NEAR(q.w(), std::cos(Constants<S>::pi / 4), Tolerance<S>::tight);
  EXPECT_NEAR(q.z(), std::sin(Constants<S>::pi / 4), Tolerance<S>::tight);
  for (int n = 0; n < 100; ++n) {
    const Vector3<S> axis = test::randomUnitVector<S>();
    const Angle<S> angle = Angle<S>::degrees(test::uniform<S>(1, 359));
    const auto back = axisAngleFromQuaternion(quaternionFromAxisAngle(axis, angle));
    EXPECT_NEAR(back.angle.degrees(), angle.degrees(), Tolerance<S>::loose * 100);
    EXPECT_LT((back.axis - axis).norm(), Tolerance<S>::loose * 10);
  }
  // 270 deg keeps its sign: the quaternion has s < 0 and reads back as 270, not 90 about -axis.
  const auto q270 = quaternionFromAxisAngle(Vector3<S>::UnitZ(), Angle<S>::degrees(270));
  EXPECT_LT(q270.w(), S(0));
  EXPECT_NEAR(axisAngleFromQuaternion(q270).angle.degrees(), S(270), Tolerance<S>::loose * 100);
  EXPECT_THROW(quaternionFromAxisAngle(Vector3<S>::Zero(), Angle<S>::degrees(10)), InvalidInput);
  EXPECT_TRUE(sameRotation(quaternionFromAxisAngle(Vector3<S>::Zero(), Angle<S>::degrees(0)), Quaternion<S>(),
                           S(0)));
}

TYPED_TEST(ConversionsTest, MatrixRoundTripsAndHomogeneousForm) {
  using S = TypeParam;
  // The lecture's Rz(90) and Rz(-90).
  Matrix3<S> rz90;
  rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_TRUE(matrixNear(axisRotation(Axis::Z, Angle<S>::degrees(90)), rz90, Tolerance<S>::tight));
  EXPECT_TRUE(matrixNear(axisRotation(Axis::Z, Angle<S>::degrees(-90)), Matrix3<S>(rz90.transpose()), Tolerance<S>::tight));
  const Matrix4<S> h = homogeneous(rz90);
  EXPECT_EQ(h(3, 3), S(1));
  EXPECT_EQ(h(0, 3), S(0));
  EXPECT_EQ(h(0, 1), S(-1));
  for (int n = 0; n < 100; ++n) {
    const auto q = randomUnit<S>();
    const Matrix3<S> r = matrixFromQuaternion(q);
    EXPECT_TRUE(isRotationMatrix(r, Tolerance<S>::tight * 10));
    const auto back = quaternionFromMatrix(r);
    EXPECT_GE(back.w(), S(0));
    EXPECT_TRUE(sameRotation(back, q, Tolerance<S>::tight * 10));
  }
  // The nearest rotation of a perturbed rotation is close to it and exactly orthogonal.
  const Matrix3<S> r = matrixFromQuaternion(randomUnit<S>());
  Matrix3<S> noisy = r;
  noisy(0, 1) += S(1e-3);
  const Matrix3<S> fixedUp = nearestRotation(noisy);
  EXPECT_TRUE(isRotationMatrix(fixedUp, Tolerance<S>::tight * 10));
  EXPECT_TRUE(matrixNear(fixedUp, r, S(1e-3)));
  // A reflection has no rotation within tolerance.
  EXPECT_FALSE(isRotationMatrix(Matrix3<S>(-Matrix3<S>::Identity()), S(1e-6)));
}

TYPED_TEST(ConversionsTest, ConventionsFollowTheStatedProducts) {
  using S = TypeParam;
  const S a = 10, b = 20, g = 30;
  const auto rx = axisRotation(Axis::X, Angle<S>::degrees(a)), ry = axisRotation(Axis::Y, Angle<S>::degrees(b)),
             rz = axisRotation(Axis::Z, Angle<S>::degrees(g));
  const AxisOrder xyz = AxisOrder::parse("XYZ");
  // Euler x-y-z: P' = Rx(a) Ry(b) Rz(g) P; fixed x-y-z (the lecture's "z-y-x" product): Rz(g) Ry(b) Rx(a).
  EXPECT_TRUE(matrixNear(matrixFromEuler(triad<S>(AngleConvention::Euler, xyz, a, b, g)), Matrix3<S>(rx * ry * rz),
                         Tolerance<S>::tight));
  EXPECT_TRUE(matrixNear(matrixFromEuler(triad<S>(AngleConvention::Fixed, xyz, a, b, g)), Matrix3<S>(rz * ry * rx),
                         Tolerance<S>::tight));
  // Euler: each turn about the already-turned local axis. The body's y axis after Rx(a) is Rx(a) e_y,
  // so turning about it by b is (Rx Ry Rx^T) Rx = Rx Ry.
  const Matrix3<S> aboutLocalY = Eigen::AngleAxis<S>(Angle<S>::degrees(b).radians(), rx * Vector3<S>::UnitY()).toRotationMatrix();
  EXPECT_TRUE(matrixNear(Matrix3<S>(aboutLocalY * rx), Matrix3<S>(rx * ry), Tolerance<S>::tight));
}

TYPED_TEST(ConversionsTest, EulerTriadEqualsFixedTriadInOppositeOrder) {
  using S = TypeParam;
  for (const AxisOrder& order : AxisOrder::all()) {
    for (int n = 0; n < 20; ++n) {
      const S a = test::uniform<S>(-180, 180), b = test::uniform<S>(-180, 180), g = test::uniform<S>(-180, 180);
      const auto euler = triad<S>(AngleConvention::Euler, order, a, b, g);
      const auto fixed = triad<S>(AngleConvention::Fixed, order.reversed(), g, b, a);
      EXPECT_TRUE(matrixNear(matrixFromEuler(euler), matrixFromEuler(fixed), Tolerance<S>::tight * 10)) << order.name();
      EXPECT_TRUE(sameRotation(quaternionFromEuler(euler), quaternionFromEuler(fixed), Tolerance<S>::tight * 10));
      EXPECT_TRUE(sameRotation(quaternionFromEuler(euler), quaternionFromMatrix(matrixFromEuler(euler)),
                               Tolerance<S>::tight * 10));
    }
  }
}

TYPED_TEST(ConversionsTest, DecompositionRoundTripsInEveryOrderAndConvention) {
  using S = TypeParam;
  for (AngleConvention c : {AngleConvention::Euler, AngleConvention::Fixed}) {
    for (const AxisOrder& order : AxisOrder::all()) {
      for (int n = 0; n < 50; ++n) {
        // Principal ranges, away from lock, so the angles themselves must come back.
        const S a = test::uniform<S>(-179, 179), g = test::uniform<S>(-179, 179);
        const S b = order.isProper() ? test::uniform<S>(1, 179) : test::uniform<S>(-89, 89);
        const auto e = triad<S>(c, order, a, b, g);
        const auto back = eulerFromMatrix(matrixFromEuler(e), c, order);
        EXPECT_FALSE(back.gimbalLocked);
        EXPECT_EQ(back.convention, c);
        EXPECT_EQ(back.order, order);
        const S tol = test::isDouble<S> ? S(1e-9) : S(0.05);
        EXPECT_NEAR(back.angles[0].degrees(), a, tol) << order.name();
        EXPECT_NEAR(back.angles[1].degrees(), b, tol) << order.name();
        EXPECT_NEAR(back.angles[2].degrees(), g, tol) << order.name();
      }
      // Any rotation: the matrix comes back even if the angles are other representatives.
      for (int n = 0; n < 50; ++n) {
        const auto q = randomUnit<S>();
        const auto e = eulerFromQuaternion(q, c, order);
        EXPECT_TRUE(sameRotation(quaternionFromEuler(e), q, Tolerance<S>::tight * 10)) << order.name();
        const S mid = e.angles[1].degrees();
        if (order.isProper()) {
          EXPECT_TRUE(mid >= 0 && mid <= 180);
        } else {
          EXPECT_TRUE(mid >= -90 && mid <= 90);
        }
      }
    }
  }
}

TYPED_TEST(ConversionsTest, GimbalLockGivesACanonicalTriadInEveryOrder) {
  using S = TypeParam;
  for (AngleConvention c : {AngleConvention::Euler, AngleConvention::Fixed}) {
    for (const AxisOrder& order : AxisOrder::all()) {
      const std::vector<S> locks = order.isProper() ? std::vector<S>{0, 180} : std::vector<S>{90, -90};
      for (S lock : locks) {
        for (int n = 0; n < 10; ++n) {
          const S a = test::uniform<S>(-170, 170), g = test::uniform<S>(-170, 170);
          const auto e = triad<S>(c, order, a, lock, g);
          EXPECT_TRUE(isGimbalLock(order, e.angles[1], test::isDouble<S> ? S(1e-12) : S(1e-6)));
          const Matrix3<S> r = matrixFromEuler(e);
          const auto back = eulerFromMatrix(r, c, order);
          EXPECT_TRUE(back.gimbalLocked) << order.name() << " " << lock;
          EXPECT_EQ(back.angles[2].radians(), S(0)) << "the third angle is the one set to 0";
          EXPECT_NEAR(back.angles[1].degrees(), lock, Tolerance<S>::loose * 100);
          for (const auto& angle : back.angles) EXPECT_TRUE(std::isfinite(angle.radians()));
          EXPECT_TRUE(matrixNear(matrixFromEuler(back), r, Tolerance<S>::tight * 10)) << order.name();
        }
      }
    }
  }
}

TEST(ConversionsDouble, NearLockStaysAccurate) {
  // cos(b) = 1e-9 is not locked, and is where naive atan2 pairs lose half their digits.
  for (const AxisOrder& order : AxisOrder::all()) {
    const double b = order.isProper() ? 1e-9 : Constants<double>::pi / 2 - 1e-9;
    EulerAngles<double> e;
    e.order = order;
    e.angles = {Angle<double>::degrees(37), Angle<double>::radians(b), Angle<double>::degrees(-71)};
    const Matrix3<double> r = matrixFromEuler(e);
    const auto back = eulerFromMatrix(r, AngleConvention::Euler, order);
    EXPECT_LT((matrixFromEuler(back) - r).cwiseAbs().maxCoeff(), 1e-14) << order.name();
  }
}

TEST(ConversionsDouble, AxisOfAnyFiniteLengthGivesAUnitQuaternion) {
  // The norm of a subnormal axis is rounded to a few bits (|(5e-324, 5e-324, 0)| comes out as
  // 5e-324): the axis is scaled before it is normalized.
  const double half = std::sqrt(0.5);
  for (const auto& [axis, direction] : std::vector<std::pair<Vector3<double>, Vector3<double>>>{
           {{5e-324, 5e-324, 0}, {half, half, 0}},
           {{1e-310, 0, -1e-310}, {half, 0, -half}},
           {{1e-300, 2e-300, 2e-300}, {1.0 / 3, 2.0 / 3, 2.0 / 3}},
           {{1e308, 1e308, 1e308}, Vector3<double>::Constant(1 / std::sqrt(3.0))},
           {{-1.7e308, 0, 1.7e308}, {-half, 0, half}}}) {
    const Quaternion<double> q = quaternionFromAxisAngle<double>(axis, Angle<double>::degrees(90));
    EXPECT_NEAR(q.norm(), 1.0, 1e-15) << axis.transpose();
    EXPECT_LT((q.v() / std::sin(Constants<double>::pi / 4) - direction).norm(), 1e-15) << axis.transpose();
    const auto key = KeyRotation<double>::fromAxisAngle(axis, Angle<double>::degrees(90));
    EXPECT_NEAR(key.axisAngle().axis.norm(), 1.0, 1e-15) << axis.transpose();
  }
  EXPECT_EQ(unitDirection<double>(Vector3<double>::Zero()), Vector3<double>::Zero());
}

TEST(AxisOrderTest, ParsesAndRefusesRepeats) {
  EXPECT_EQ(AxisOrder::parse("zyx").name(), "ZYX");
  EXPECT_TRUE(AxisOrder::parse("XYX").isProper());
  EXPECT_FALSE(AxisOrder::parse("XYZ").isProper());
  EXPECT_EQ(AxisOrder::all().size(), 12u);
  EXPECT_THROW(AxisOrder::parse("XXY"), InvalidInput);
  EXPECT_THROW(AxisOrder::parse("XYY"), InvalidInput);
  EXPECT_THROW(AxisOrder::parse("XY"), InvalidInput);
  EXPECT_THROW(AxisOrder::parse("XYW"), InvalidInput);
}

}  // namespace
}  // namespace quatviz
