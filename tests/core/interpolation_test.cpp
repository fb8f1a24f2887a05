// Properties every two-key method must have, and the facts the lecture states about each.
#include "quatviz/interpolation.hpp"

#include "quatviz/metrics.hpp"
#include "test_support.hpp"

namespace quatviz {
namespace {

using test::quatNear;
using test::randomUnit;
using test::sameRotation;
using test::Tolerance;

template <typename S>
class InterpolationTest : public ::testing::Test {};
TYPED_TEST_SUITE(InterpolationTest, test::Scalars);

std::vector<Method> allMethods() {
  std::vector<Method> methods;
  for (const char* name : {"lerp", "nlerp", "slerp", "slerp-power", "axis-angle", "matrix"}) {
    methods.push_back(Method::parse(name));
  }
  for (const AxisOrder& order : AxisOrder::all()) {
    methods.push_back(Method{MethodKind::Euler, order});
    methods.push_back(Method{MethodKind::Fixed, order});
  }
  return methods;
}

/// Key pairs that break careless implementations: identical, 1e-12 apart, a rounded dot just
/// above 1, exactly antipodal, a half turn apart, and random.
template <typename S>
std::vector<std::pair<Quaternion<S>, Quaternion<S>>> edgeCasePairs() {
  std::vector<std::pair<Quaternion<S>, Quaternion<S>>> pairs;
  const auto q = randomUnit<S>();
  pairs.emplace_back(Quaternion<S>(), Quaternion<S>());
  pairs.emplace_back(q, q);
  pairs.emplace_back(q, -q);
  const S tiny = test::isDouble<S> ? S(1e-12) : S(1e-6);
  pairs.emplace_back(q, Quaternion<S>(std::cos(tiny), std::sin(tiny), 0, 0) * q);
  // (1 + eps, 0, 0, 0) normalizes to exactly 1 but a hand-built dot would exceed 1.
  pairs.emplace_back(Quaternion<S>(1, 0, 0, 0), Quaternion<S>(1, std::numeric_limits<S>::epsilon(), 0, 0).normalized());
  pairs.emplace_back(Quaternion<S>(), Quaternion<S>(0, 0, 0, 1));
  for (int n = 0; n < 20; ++n) pairs.emplace_back(randomUnit<S>(), randomUnit<S>());
  return pairs;
}

TYPED_TEST(InterpolationTest, EveryMethodIsFiniteHitsTheKeysAndStaysUnitExceptLerp) {
  using S = TypeParam;
  for (const Method& m : allMethods()) {
    for (const auto& [q1, q2] : edgeCasePairs<S>()) {
      for (Arc arc : {Arc::Shortest, Arc::Longest}) {
        const auto k1 = KeyRotation<S>::fromQuaternion(q1), k2 = KeyRotation<S>::fromQuaternion(q2);
        if (m.kind == MethodKind::Nlerp && (q1 + chooseEndpoint(q1, q2, arc)).norm() == S(0)) {
          EXPECT_THROW(makePath(m, k1, k2, arc), InvalidInput) << "nlerp through the origin must be refused";
          continue;
        }
        const auto path = makePath(m, k1, k2, arc);
        const auto samples = path->sample(16);
        ASSERT_EQ(samples.size(), 17u);
        for (const auto& s : samples) {
          ASSERT_TRUE(s.isFinite()) << m.name();
          if (m.kind != MethodKind::Lerp) {
            EXPECT_NEAR(s.norm(), S(1), Tolerance<S>::tight * 10) << m.name();
          }
        }
        const S tol = test::isDouble<S> ? S(1e-9) : S(2e-3);
        EXPECT_TRUE(sameRotation(samples.front().normalized(), q1, tol)) << m.name();
        EXPECT_TRUE(sameRotation(samples.back().normalized(), q2, tol)) << m.name();
      }
    }
  }
}

TYPED_TEST(InterpolationTest, QuaternionMethodsHitTheKeysExactly) {
  using S = TypeParam;
  for (const char* name : {"lerp", "nlerp", "slerp", "slerp-power"}) {
    for (int n = 0; n < 20; ++n) {
      const auto q1 = randomUnit<S>(), q2 = randomUnit<S>();
      const auto path = makePath(Method::parse(name), KeyRotation<S>::fromQuaternion(q1),
                                 KeyRotation<S>::fromQuaternion(q2));
      EXPECT_TRUE(quatNear(path->value(0), KeyRotation<S>::fromQuaternion(q1).quaternion(), S(0)));
      EXPECT_TRUE(quatNear(path->value(1), chooseEndpoint(q1, KeyRotation<S>::fromQuaternion(q2).quaternion(),
                                                           Arc::Shortest), S(0)));
    }
  }
}

TYPED_TEST(InterpolationTest, SlerpHasConstantAngularSpeedAndBothFormsAgree) {
  using S = TypeParam;
  const S speedTol = test::isDouble<S> ? S(1e-12) : S(1e-4);
  const S formTol = test::isDouble<S> ? S(1e-14) : S(2e-6);
  for (int n = 0; n < 200; ++n) {
    const auto q1 = randomUnit<S>(), q2 = randomUnit<S>();
    for (Arc arc : {Arc::Shortest, Arc::Longest}) {
      const SlerpPath<S> sine(q1, q2, arc);
      const SlerpPowerPath<S> power(q1, q2, arc);
      const S omega = sine.sphereAngle().radians();
      // Nearly antipodal keys define their great circle poorly; the forms may pick different ones.
      if (Constants<S>::pi - omega < S(1e-3)) continue;
      const auto samples = sine.sample(64);
      const auto metrics = measurePath(samples);
      for (S step : metrics.stepAngles) EXPECT_NEAR(step, S(2) * omega / 64, speedTol);
      for (int i = 0; i <= 64; ++i) {
        const S t = S(i) / S(64);
        EXPECT_TRUE(quatNear(sine.value(t), power.value(t), formTol)) << "t = " << t;
      }
    }
  }
}

TYPED_TEST(InterpolationTest, SlerpIsInvariantUnderLeftAndRightMultiplication) {
  using S = TypeParam;
  for (int n = 0; n < 100; ++n) {
    const auto q1 = randomUnit<S>(), q2 = randomUnit<S>(), a = randomUnit<S>();
    const S t = test::uniform<S>(0, 1);
    EXPECT_TRUE(quatNear(slerp(a * q1, a * q2, t), a * slerp(q1, q2, t), Tolerance<S>::tight * 10));
    EXPECT_TRUE(quatNear(slerp(q1 * a, q2 * a, t), slerp(q1, q2, t) * a, Tolerance<S>::tight * 10));
  }
}

TEST(InterpolationDouble, SlerpShortWayMatchesEigen) {
  for (int n = 0; n < 500; ++n) {
    const auto q1 = test::randomUnit<double>(), q2 = test::randomUnit<double>();
    const double t = test::uniform<double>(0, 1);
    const auto ours = slerp(q1, q2, t);
    const auto eigen = Quaternion<double>::fromEigen(q1.toEigen().slerp(t, q2.toEigen()));
    EXPECT_TRUE(quatNear(ours, eigen, 1e-13));
  }
}

TYPED_TEST(InterpolationTest, TheLongWayTurnsTheRestOfTheCircle) {
  using S = TypeParam;
  for (int n = 0; n < 50; ++n) {
    const auto q1 = randomUnit<S>(), q2 = randomUnit<S>();
    const S shortAngle = rotationDistance(q1, q2).radians();
    const auto shortPath = SlerpPath<S>(q1, q2, Arc::Shortest).sample(256);
    const auto longPath = SlerpPath<S>(q1, q2, Arc::Longest).sample(256);
    S shortTotal = 0, longTotal = 0;
    for (S s : measurePath(shortPath).stepAngles) shortTotal += s;
    for (S s : measurePath(longPath).stepAngles) longTotal += s;
    EXPECT_NEAR(shortTotal, shortAngle, Tolerance<S>::loose * 100);
    EXPECT_NEAR(longTotal, S(2) * Constants<S>::pi - shortAngle, Tolerance<S>::loose * 100);
    EXPECT_TRUE(sameRotation(longPath.back(), shortPath.back(), Tolerance<S>::tight));
  }
}

TYPED_TEST(InterpolationTest, AntipodalAndIdenticalKeysAreDeterministic) {
  using S = TypeParam;
  const auto q = randomUnit<S>();
  // Identical keys: constant.
  for (const auto& s : SlerpPath<S>(q, q).sample(8)) EXPECT_TRUE(quatNear(s, q, Tolerance<S>::tight));
  // q to -q the long way: a full turn about the global x axis, through [0, x] q at the middle.
  const SlerpPath<S> full(q, -q, Arc::Longest);
  EXPECT_TRUE(quatNear(full.value(S(0.5)), Quaternion<S>::pure(Vector3<S>::UnitX()) * q, Tolerance<S>::tight));
  EXPECT_TRUE(quatNear(SlerpPowerPath<S>(q, -q, Arc::Longest).value(S(0.5)), full.value(S(0.5)),
                       Tolerance<S>::tight));
  // Shortest arc between q and -q is no motion at all.
  for (const auto& s : SlerpPath<S>(q, -q, Arc::Shortest).sample(8)) EXPECT_TRUE(quatNear(s, q, Tolerance<S>::tight));
}

TYPED_TEST(InterpolationTest, LerpNormDipsAndNlerpSpacingIsUneven) {
  using S = TypeParam;
  for (S degrees : {S(30), S(90), S(150), S(179)}) {
    const auto q1 = Quaternion<S>(), q2 = quaternionFromAxisAngle(Vector3<S>(1, 2, 2), Angle<S>::degrees(degrees));
    const LerpPath<S> lerp(q1, q2);
    // ||lerp(1/2)|| = cos(w/2) with w = phi/2 on S^3.
    EXPECT_NEAR(lerp.norm(S(0.5)), std::cos(Angle<S>::degrees(degrees).radians() / 4), Tolerance<S>::tight * 10);
    const auto metrics = measurePath(NlerpPath<S>(q1, q2).sample(2000));
    EXPECT_NEAR(metrics.spacingRatio, nlerpSpeedRatio(Angle<S>::degrees(degrees)), S(2e-3)) << degrees;
    EXPECT_GT(metrics.coefficientOfVariation, S(1e-3));
    EXPECT_NEAR(measurePath(lerp.sample(2000)).maxNormError, S(1) - lerp.norm(S(0.5)), Tolerance<S>::loose * 10);
    const auto slerpMetrics = measurePath(SlerpPath<S>(q1, q2).sample(2000));
    EXPECT_NEAR(slerpMetrics.spacingRatio, S(1), test::isDouble<S> ? S(1e-9) : S(0.05));
  }
  EXPECT_NEAR(nlerpSpeedRatio(Angle<double>::degrees(180)), 2.0, 1e-15);
  EXPECT_NEAR(nlerpSpeedRatio(Angle<double>::degrees(90)), 1.0 / std::pow(std::cos(Constants<double>::pi / 8), 2), 1e-15);
}

TYPED_TEST(InterpolationTest, AxisAngleFollowsTheLectureFormula) {
  using S = TypeParam;
  const Vector3<S> a1 = Vector3<S>::UnitX(), a2 = Vector3<S>::UnitY();
  const auto k1 = KeyRotation<S>::fromAxisAngle(a1, Angle<S>::degrees(30));
  const auto k2 = KeyRotation<S>::fromAxisAngle(a2, Angle<S>::degrees(90));
  const AxisAnglePath<S> path(k1, k2);
  // Halfway: the axis turned 45 deg about B = A1 x A2 = z, the angle halfway between 30 and 90.
  const Vector3<S> mid = Vector3<S>(1, 1, 0).normalized();
  EXPECT_LT((path.axis(S(0.5)) - mid).norm(), Tolerance<S>::tight);
  EXPECT_TRUE(quatNear(path.value(S(0.5)), quaternionFromAxisAngle(mid, Angle<S>::degrees(60)), Tolerance<S>::tight));
  // Parallel axes: the angle alone changes.
  const AxisAnglePath<S> parallel(k1, KeyRotation<S>::fromAxisAngle(a1 * S(3), Angle<S>::degrees(130)));
  EXPECT_TRUE(quatNear(parallel.value(S(0.5)), quaternionFromAxisAngle(a1, Angle<S>::degrees(80)), Tolerance<S>::tight));
  // Antiparallel axes: turned through a perpendicular, finite, ending at the second key.
  const AxisAnglePath<S> opposite(k1, KeyRotation<S>::fromAxisAngle(-a1, Angle<S>::degrees(40)));
  EXPECT_NEAR(path.axis(S(0.5)).norm(), S(1), Tolerance<S>::tight);
  EXPECT_NEAR(opposite.axis(S(0.5)).dot(a1), S(0), Tolerance<S>::tight);
  EXPECT_TRUE(sameRotation(opposite.value(1), quaternionFromAxisAngle(-a1, Angle<S>::degrees(40)), Tolerance<S>::tight));
  // The representation matters: 270 about z and 90 about -z are one rotation, two paths.
  const auto identity = KeyRotation<S>::fromQuaternion(Quaternion<S>());  // no axis: takes the other key's
  const AxisAnglePath<S> big(identity, KeyRotation<S>::fromAxisAngle(Vector3<S>::UnitZ(), Angle<S>::degrees(270)));
  const AxisAnglePath<S> small(identity, KeyRotation<S>::fromAxisAngle(-Vector3<S>::UnitZ(), Angle<S>::degrees(90)));
  EXPECT_TRUE(sameRotation(big.value(1), small.value(1), Tolerance<S>::tight));
  EXPECT_NEAR(rotationDistance(big.value(S(0.5)), small.value(S(0.5))).degrees(), S(180), Tolerance<S>::loose * 1000);
}

TYPED_TEST(InterpolationTest, EulerInterpolationReproducesGimbalLock) {
  using S = TypeParam;
  const AxisOrder xyz = AxisOrder::parse("XYZ");
  auto key = [&](S a, S b, S g) {
    EulerAngles<S> e;
    e.order = xyz;
    e.angles = {Angle<S>::degrees(a), Angle<S>::degrees(b), Angle<S>::degrees(g)};
    return KeyRotation<S>::fromEuler(e);
  };
  // The middle angle passes 90 deg halfway: there the first and third axes coincide.
  const EulerAnglePath<S> path(key(0, 60, 0), key(40, 120, 20), AngleConvention::Euler, xyz);
  EXPECT_TRUE(path.angles(S(0.5)).gimbalLocked);
  EXPECT_FALSE(path.angles(S(0.25)).gimbalLocked);
  // At lock only a + g matters: turning a up and g down by the same amount changes nothing.
  EXPECT_TRUE(sameRotation(quaternionFromEuler(path.angles(S(0.5))),
                           key(20 + 15, 90, 10 - 15).quaternion(), Tolerance<S>::tight * 10));
  // Angles are used as given: keys typed as euler:XYZ interpolate their own triads.
  const EulerAnglePath<S> given(key(0, 0, 170), key(0, 0, -170), AngleConvention::Euler, xyz);
  EXPECT_NEAR(rotationDistance(given.value(S(0.5)), Quaternion<S>()).degrees(), S(0), Tolerance<S>::loose * 100)
      << "170 -> -170 goes the long way through 0, as the angles say";
  // Fixed and Euler in opposite orders are the same interpolation.
  const auto k1 = KeyRotation<S>::fromQuaternion(randomUnit<S>()), k2 = KeyRotation<S>::fromQuaternion(randomUnit<S>());
  const EulerAnglePath<S> fixed(k1, k2, AngleConvention::Fixed, AxisOrder::parse("ZYX"));
  const EulerAnglePath<S> euler(k1, k2, AngleConvention::Euler, xyz);
  for (S t : {S(0.2), S(0.5), S(0.9)}) EXPECT_TRUE(sameRotation(fixed.value(t), euler.value(t), Tolerance<S>::tight * 10));
}

TYPED_TEST(InterpolationTest, MatrixInterpolationCollapsesBetweenOppositeTurns) {
  using S = TypeParam;
  const auto k1 = KeyRotation<S>::fromAxisAngle(Vector3<S>::UnitZ(), Angle<S>::degrees(90));
  const auto k2 = KeyRotation<S>::fromAxisAngle(Vector3<S>::UnitZ(), Angle<S>::degrees(-90));
  const MatrixPath<S> path(k1, k2);
  // Rz(90) -> Rz(-90): the midpoint is diag(0, 0, 1), singular.
  EXPECT_NEAR(path.determinant(S(0.5)), S(0), Tolerance<S>::tight);
  EXPECT_NEAR(path.orthogonalityError(S(0.5)), std::sqrt(S(2)), Tolerance<S>::tight);
  EXPECT_NEAR(path.orthogonalityError(S(0)), S(0), Tolerance<S>::tight * 10);
  EXPECT_LT(path.determinant(S(0.25)), S(1));
  // The re-orthonormalized variant is a rotation everywhere, and a unit quaternion.
  for (S t : {S(0.1), S(0.3), S(0.5), S(0.7)}) {
    EXPECT_TRUE(isRotationMatrix(path.orthonormalized(t), Tolerance<S>::tight * 10));
    EXPECT_NEAR(path.value(t).norm(), S(1), Tolerance<S>::tight);
  }
  // Keys close together: matrix interpolation is nearly a rotation.
  const auto q = randomUnit<S>();
  const MatrixPath<S> near(KeyRotation<S>::fromQuaternion(q),
                           KeyRotation<S>::fromQuaternion(quaternionFromAxisAngle(Vector3<S>::UnitX(), Angle<S>::degrees(2)) * q));
  EXPECT_LT(near.orthogonalityError(S(0.5)), S(1e-3));
}

TEST(Interpolation, NonFiniteOrZeroKeysAreRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const char* name : {"lerp", "nlerp", "slerp", "slerp-power"}) {
    for (const auto& bad : {Quaternion<double>(nan, 0, 0, 0), Quaternion<double>(0, 0, 0, 0),
                            Quaternion<double>(1, std::numeric_limits<double>::infinity(), 0, 0)}) {
      const Method m = Method::parse(name);
      EXPECT_THROW(LerpPath<double>(Quaternion<double>(), bad), InvalidInput);
      EXPECT_THROW(SlerpPath<double>(bad, Quaternion<double>()), InvalidInput);
      EXPECT_THROW(SlerpPowerPath<double>(Quaternion<double>(), bad), InvalidInput);
      EXPECT_THROW(KeyRotation<double>::fromQuaternion(bad), InvalidInput) << m.name();
    }
  }
}

TEST(Interpolation, StepsBelowOneAreRefused) {
  const SlerpPath<double> path(Quaternion<double>(), Quaternion<double>(0, 1, 0, 0));
  EXPECT_THROW(path.sample(0), InvalidInput);
  EXPECT_THROW(path.sample(-3), InvalidInput);
}

}  // namespace
}  // namespace quatviz
