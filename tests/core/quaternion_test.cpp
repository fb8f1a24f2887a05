// Quaternion algebra as the lecture states it, and exp/log/pow/distances accurate at the edges.
#include "quatviz/quaternion.hpp"

#include "test_support.hpp"

namespace quatviz {
namespace {

using test::quatNear;
using test::randomUnit;
using test::Tolerance;

template <typename S>
class QuaternionTest : public ::testing::Test {};
TYPED_TEST_SUITE(QuaternionTest, test::Scalars);

TYPED_TEST(QuaternionTest, HamiltonBasisTable) {
  using S = TypeParam;
  const Quaternion<S> one(1, 0, 0, 0), i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  EXPECT_TRUE(quatNear(i * i, -one, S(0)));
  EXPECT_TRUE(quatNear(j * j, -one, S(0)));
  EXPECT_TRUE(quatNear(k * k, -one, S(0)));
  EXPECT_TRUE(quatNear(i * j * k, -one, S(0)));
  EXPECT_TRUE(quatNear(i * j, k, S(0)));
  EXPECT_TRUE(quatNear(j * k, i, S(0)));
  EXPECT_TRUE(quatNear(k * i, j, S(0)));
  EXPECT_TRUE(quatNear(j * i, -k, S(0)));
  EXPECT_TRUE(quatNear(k * j, -i, S(0)));
  EXPECT_TRUE(quatNear(i * k, -j, S(0)));
}

TYPED_TEST(QuaternionTest, ProductMatchesTheExpandedFormulaAndIsNotCommutative) {
  using S = TypeParam;
  for (int n = 0; n < 100; ++n) {
    const auto p = randomUnit<S>() * S(2), q = randomUnit<S>() * S(0.5);
    const S a1 = p.w(), b1 = p.x(), c1 = p.y(), d1 = p.z(), a2 = q.w(), b2 = q.x(), c2 = q.y(), d2 = q.z();
    const Quaternion<S> expanded(a1 * a2 - (b1 * b2 + c1 * c2 + d1 * d2), a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2,
                                 a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2, a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2);
    EXPECT_TRUE(quatNear(p * q, expanded, Tolerance<S>::tight));
    EXPECT_TRUE(quatNear(p * q, Quaternion<S>::fromEigen(p.toEigen() * q.toEigen()), Tolerance<S>::tight));
    // pq - qp = [0, 2 v1 x v2], non-zero unless the vector parts are parallel.
    EXPECT_GT((p * q - q * p).norm(), S(1e-3));
  }
}

TYPED_TEST(QuaternionTest, ArithmeticConjugateNormInverse) {
  using S = TypeParam;
  const Quaternion<S> p(1, 2, 3, 4), q(-2, 0.5, 1, -1);
  EXPECT_TRUE(quatNear(p + q, Quaternion<S>(-1, 2.5, 4, 3), S(0)));
  EXPECT_TRUE(quatNear(S(2) * p, Quaternion<S>(2, 4, 6, 8), S(0)));
  EXPECT_TRUE(quatNear(p.conjugate(), Quaternion<S>(1, -2, -3, -4), S(0)));
  EXPECT_NEAR(p.norm(), std::sqrt(S(30)), Tolerance<S>::tight * 10);
  EXPECT_NEAR((p * p.conjugate()).w(), S(30), Tolerance<S>::tight * 100);
  EXPECT_NEAR((p * q).norm(), p.norm() * q.norm(), Tolerance<S>::tight * 100);  // the norm is multiplicative
  EXPECT_NEAR((S(-3) * p).norm(), S(3) * p.norm(), Tolerance<S>::tight * 100);
  EXPECT_TRUE(quatNear(p * p.inverse(), Quaternion<S>::identity(), Tolerance<S>::tight));
  EXPECT_TRUE(quatNear(p.inverse() * p, Quaternion<S>::identity(), Tolerance<S>::tight));
  EXPECT_NEAR(p.normalized().norm(), S(1), Tolerance<S>::tight);
  EXPECT_THROW((void)Quaternion<S>(0, 0, 0, 0).normalized(), InvalidInput);
  EXPECT_THROW((void)Quaternion<S>(std::numeric_limits<S>::quiet_NaN(), 0, 0, 0).normalized(), InvalidInput);
  // Tiny and huge quaternions still normalize (no underflow or overflow of the squares).
  EXPECT_NEAR(Quaternion<S>(0, std::numeric_limits<S>::denorm_min(), 0, 0).normalized().x(), S(1), S(0));
  EXPECT_NEAR(Quaternion<S>(std::numeric_limits<S>::max() / 4, std::numeric_limits<S>::max() / 4, 0, 0).normalized().w(),
              std::sqrt(S(0.5)), Tolerance<S>::tight);
}

TYPED_TEST(QuaternionTest, DotAndCrossThroughQuaternionProducts) {
  using S = TypeParam;
  for (int n = 0; n < 50; ++n) {
    const Vector3<S> a = test::randomUnitVector<S>() * S(3), b = test::randomUnitVector<S>();
    EXPECT_NEAR(pureDot(a, b), a.dot(b), Tolerance<S>::tight * 10);
    EXPECT_LT((pureCross(a, b) - a.cross(b)).norm(), Tolerance<S>::tight * 10);
    // [s1 s2 - v1.v2, s2 v1 + s1 v2 + v1 x v2] for pure quaternions is [-a.b, a x b].
    const auto product = Quaternion<S>::pure(a) * Quaternion<S>::pure(b);
    EXPECT_NEAR(product.w(), -a.dot(b), Tolerance<S>::tight * 10);
  }
}

TYPED_TEST(QuaternionTest, RotationIsQvQinverseAndCompositionIsTheProduct) {
  using S = TypeParam;
  for (int n = 0; n < 50; ++n) {
    const auto q1 = randomUnit<S>(), q2 = randomUnit<S>();
    const Vector3<S> v = test::randomUnitVector<S>() * S(2);
    const Vector3<S> expected = q1.toEigen().toRotationMatrix() * v;
    EXPECT_LT((rotate(q1, v) - expected).norm(), Tolerance<S>::tight * 10);
    EXPECT_LT((rotate(q1, rotate(q2, v)) - rotate(q1 * q2, v)).norm(), Tolerance<S>::tight * 10);
    EXPECT_LT((rotate(q1 * S(7), v) - rotate(q1, v)).norm(), Tolerance<S>::tight * 10);  // R_kq = R_q
    EXPECT_LT((rotate(-q1, v) - rotate(q1, v)).norm(), Tolerance<S>::tight * 10);        // antipodes
    // Order matters: q1 q2 and q2 q1 are different rotations in general.
    EXPECT_GT((rotate(q1 * q2, v) - rotate(q2 * q1, v)).norm(), S(1e-4));
  }
}

TYPED_TEST(QuaternionTest, ExpLogPowRoundTripsIncludingNearIdentityAndPi) {
  using S = TypeParam;
  for (int n = 0; n < 200; ++n) {
    const auto q = randomUnit<S>();
    EXPECT_TRUE(quatNear(exp(log(q)), q, Tolerance<S>::tight));
    EXPECT_TRUE(quatNear(pow(q, S(0.5)) * pow(q, S(0.5)), q, Tolerance<S>::tight));
    EXPECT_TRUE(quatNear(pow(q, S(1)), q, Tolerance<S>::tight));
    EXPECT_TRUE(quatNear(pow(q, S(0)), Quaternion<S>::identity(), Tolerance<S>::tight));
  }
  // A rotation of 1e-12 rad (or 1e-6 rad in float): log keeps the full relative precision.
  const S tiny = test::isDouble<S> ? S(1e-12) : S(1e-6);
  const Vector3<S> axis = test::randomUnitVector<S>();
  const Quaternion<S> small(std::cos(tiny / 2), axis * std::sin(tiny / 2));
  EXPECT_NEAR(log(small).v().norm() / (tiny / 2), S(1), Tolerance<S>::tight);
  EXPECT_NEAR(pow(small, S(0.25)).v().norm() / std::sin(tiny / 8), S(1), Tolerance<S>::tight);
  // Exactly pi (a half turn): |log| = pi/2, and pow halves it to a quarter turn.
  const Quaternion<S> halfTurn(0, axis);
  EXPECT_NEAR(log(halfTurn).v().norm(), Constants<S>::pi / 2, Tolerance<S>::tight);
  EXPECT_TRUE(quatNear(pow(halfTurn, S(0.5)), Quaternion<S>(std::sqrt(S(0.5)), axis * std::sqrt(S(0.5))),
                       Tolerance<S>::tight));
  // The negative real axis: deterministic and finite.
  const auto minusOne = log(Quaternion<S>(-1, 0, 0, 0));
  EXPECT_TRUE(minusOne.isFinite());
  EXPECT_NEAR(minusOne.v().norm(), Constants<S>::pi, Tolerance<S>::tight);
  EXPECT_TRUE(quatNear(exp(minusOne), Quaternion<S>(-1, 0, 0, 0), Tolerance<S>::tight));
}

TYPED_TEST(QuaternionTest, DistancesAreAccurateForTinyAngles) {
  using S = TypeParam;
  const Vector3<S> axis = test::randomUnitVector<S>();
  const S smallest = test::isDouble<S> ? S(1e-7) : S(1e-2);
  for (S angle : {smallest, S(1e-2), S(1), S(3), Constants<S>::pi}) {
    const auto a = randomUnit<S>();
    const auto b = Quaternion<S>(std::cos(angle / 2), axis * std::sin(angle / 2)) * a;
    EXPECT_NEAR(rotationDistance(a, b).radians() / angle, S(1), test::isDouble<S> ? S(1e-8) : S(2e-3))
        << "angle " << angle;
    EXPECT_NEAR(rotationDistance(a, -b).radians(), rotationDistance(a, b).radians(), Tolerance<S>::tight);
    EXPECT_NEAR(sphereAngle(a, b).radians(), angle / 2, Tolerance<S>::loose);
    EXPECT_NEAR(rotationAngle(b * a.conjugate()).radians(), angle, Tolerance<S>::loose * 10);
  }
  EXPECT_EQ(rotationDistance(Quaternion<S>(1, 0, 0, 0), Quaternion<S>(1, 0, 0, 0)).radians(), S(0));
}

TEST(QuaternionDouble, ExpOfAHugeFiniteVectorPartIsAUnitQuaternionNotNaN) {
  // |v| = 1.7e308 overflows when squared; the angle is still a number, and cos and sin of it.
  const Quaternion<double> q = exp(Quaternion<double>(0, 1e308, 1e308, 1e308));
  ASSERT_TRUE(q.isFinite());
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  const double angle = Vector3<double>(1e308, 1e308, 1e308).stableNorm();
  EXPECT_EQ(q.w(), std::cos(angle));
  EXPECT_NEAR(q.x(), std::sin(angle) / std::sqrt(3.0), 1e-15);
}

}  // namespace
}  // namespace quatviz
