// Projections of S^3: stereographic maps great circles to circles and lines and preserves angles;
// the balls split paths at their boundary; the Hopf map collapses fibres.
#include "quatviz/projection.hpp"

#include <gmock/gmock.h>

#include "quatviz/interpolation.hpp"
#include "quatviz/sample_csv.hpp"
#include "test_support.hpp"

#include <random>
#include <sstream>

namespace quatviz {
namespace {

TEST(Projection, StereographicBasicsAndInverse) {
  const Quaternion<double> pole(-1, 0, 0, 0);
  EXPECT_LT(stereographic(Quaternion<double>(), pole).norm(), 1e-300);
  bool clamped = false;
  const auto far = stereographic(pole, pole, &clamped);
  EXPECT_TRUE(clamped);
  EXPECT_TRUE(far.allFinite());
  EXPECT_NEAR(far.norm(), kStereographicLimit, 1e-9);
  // The w = 0 great sphere goes to the unit sphere.
  EXPECT_NEAR(stereographic(Quaternion<double>(0, 0.6, 0, 0.8), pole).norm(), 1.0, 1e-15);
  for (int n = 0; n < 100; ++n) {
    const auto q = test::randomUnit<double>();
    const auto p = test::randomUnit<double>();
    bool c = true;
    const auto x = stereographic(q, p, &c);
    if (c) continue;
    EXPECT_TRUE(test::quatNear(inverseStereographic(x, p), q, 1e-9));
    EXPECT_LT(stereographic(-p, p).norm(), 1e-12) << "the antipode of the pole goes to the origin";
  }
}

TEST(Projection, GreatCirclesBecomeCircles) {
  for (int n = 0; n < 30; ++n) {
    const auto a = test::randomUnit<double>(), b = test::randomUnit<double>();
    const auto pole = n % 2 ? Quaternion<double>(-1, 0, 0, 0) : test::randomUnit<double>();
    const SlerpPath<double> circle(a, b, Arc::Longest);
    std::vector<Vector3<double>> p;
    for (int i = 0; i < 9; ++i) p.push_back(stereographic(circle.value(i / 8.0), pole));
    // Circumcircle of the first three, then every other point on it.
    const Vector3<double> u = p[1] - p[0], v = p[2] - p[0], w = u.cross(v);
    const Vector3<double> center = p[0] + (w.cross(u) * v.squaredNorm() + v.cross(w) * u.squaredNorm()) / (2 * w.squaredNorm());
    const double radius = (p[0] - center).norm();
    for (const auto& x : p) {
      EXPECT_NEAR((x - center).norm() / radius, 1.0, 1e-8);
      EXPECT_NEAR(w.normalized().dot(x - p[0]) / radius, 0.0, 1e-8);
    }
  }
}

TEST(Projection, StereographicIsConformal) {
  for (int n = 0; n < 50; ++n) {
    const auto q = test::randomUnit<double>();
    // Two unit tangents at q with a known angle between them.
    auto tangent = [&] {
      Vector4<double> t = test::randomUnit<double>().coeffs();
      t -= q.coeffs() * q.coeffs().dot(t);
      return t.normalized();
    };
    const Vector4<double> t1 = tangent(), t2 = tangent();
    const double angle = std::acos(t1.dot(t2));
    const double h = 1e-6;
    const Quaternion<double> pole(-1, 0, 0, 0);
    if (q.w() < -0.9) continue;  // far from the pole, where finite differences are well scaled
    auto image = [&](const Vector4<double>& t) -> Vector3<double> {
      return stereographic(Quaternion<double>::fromCoeffs(q.coeffs() * std::cos(h) + t * std::sin(h)), pole) -
             stereographic(q, pole);
    };
    const Vector3<double> d1 = image(t1), d2 = image(t2);
    EXPECT_NEAR(std::acos(d1.normalized().dot(d2.normalized())), angle, 1e-5);
  }
}

TEST(Projection, BallsSplitPathsAtTheBoundary) {
  // 170 deg -> 190 deg about z: the rotation angle passes pi, the image jumps across the ball.
  const auto a = quaternionFromAxisAngle(Vector3<double>::UnitZ(), Angle<double>::degrees(170));
  const auto b = quaternionFromAxisAngle(Vector3<double>::UnitZ(), Angle<double>::degrees(190));
  const auto samples = SlerpPath<double>(a, b).sample(10);
  for (ProjectionKind kind : {ProjectionKind::LogBall, ProjectionKind::Hemisphere}) {
    Projection projection;
    projection.kind = kind;
    const auto path = project(samples, projection);
    int breaks = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double limit = kind == ProjectionKind::LogBall ? Constants<double>::pi : 1.0;
      EXPECT_LE(path.points[i].norm(), limit + 1e-12);
      if (path.flags[i] & kBreakBefore) {
        ++breaks;
        EXPECT_GT((path.points[i] - path.points[i - 1]).norm(), limit) << "a real jump";
      } else if (i > 0) {
        EXPECT_LT((path.points[i] - path.points[i - 1]).norm(), 0.2 * limit);
      }
    }
    EXPECT_EQ(breaks, 1);
  }
  Projection logBall;
  logBall.kind = ProjectionKind::LogBall;
  const auto v = project(std::vector<Quaternion<double>>{a}, logBall).points[0];
  EXPECT_NEAR(v.z(), Constants<double>::pi * 170 / 180, 1e-14);
}

TEST(Projection, HopfMapCollapsesFibres) {
  Projection hopf;
  hopf.kind = ProjectionKind::Hopf;
  for (int n = 0; n < 20; ++n) {
    const auto q = test::randomUnit<double>();
    std::vector<Quaternion<double>> fibre;
    for (double theta : {0.0, 0.7, 2.0, 5.0}) fibre.push_back(q * quaternionFromAxisAngle(Vector3<double>::UnitZ(), Angle<double>::radians(theta)));
    const auto path = project(fibre, hopf);
    for (const auto& p : path.points) {
      EXPECT_NEAR(p.norm(), 1.0, 1e-14);
      EXPECT_LT((p - path.points[0]).norm(), 1e-14);
    }
  }
}

TEST(Projection, RefusesZeroSamplesAndBadPoles) {
  Projection p;
  EXPECT_THROW(project(std::vector<Quaternion<double>>{Quaternion<double>(0, 0, 0, 0)}, p), InvalidInput);
  p.pole = Quaternion<double>(2, 0, 0, 0);
  EXPECT_THROW(project(std::vector<Quaternion<double>>{Quaternion<double>()}, p), InvalidInput);
}

TEST(SampleCsv, AnEndlessLineIsRefusedNotReadWhole) {
  std::istringstream in("t,w,x,y,z\n0,1,0,0,0\n" + std::string(kMaxCsvLine + 10, '1') + "\n");
  EXPECT_THAT([&] { (void)readSampleCsv(in); },
              ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("line 3 is longer than 65536 characters")));
  std::istringstream last("t,w,x,y,z\n0,1,0,0,0\n1,0,1,0,0");  // no newline at the end
  EXPECT_EQ(readSampleCsv(last).size(), 2u);
}

TEST(SampleCsv, ReadsWhatSamplePrintsAndNamesBadLines) {
  std::istringstream good("t,w,x,y,z,orth_error,det\n0,1,0,0,0,0,1\n\n0.5,0,1,0,0,0,1\r\n");
  const auto s = readSampleCsv(good);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].t, 0.5);
  EXPECT_EQ(s[1].q.x(), 1.0);
  auto error = [](const std::string& text) {
    std::istringstream in(text);
    try {
      readSampleCsv(in);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(error("").find("empty"), std::string::npos);
  EXPECT_NE(error("a,b\n").find("header"), std::string::npos);
  EXPECT_NE(error("t,w,x,y,z\n0,1,0,0\n").find("line 2: expected 5 columns"), std::string::npos);
  EXPECT_NE(error("t,w,x,y,z\n0,1,0,0,0\n1,1,0,nan,0\n").find("line 3: column y"), std::string::npos);
}

}  // namespace
}  // namespace quatviz

namespace quatviz {
namespace {

TEST(Projection, InverseProjectUndoesEveryInvertibleProjection) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (ProjectionKind kind : {ProjectionKind::Stereographic, ProjectionKind::LogBall, ProjectionKind::Hemisphere}) {
    Projection projection;
    projection.kind = kind;
    projection.pole = Quaternion<double>(0.5, 0.5, -0.5, 0.5);
    for (int i = 0; i < 200; ++i) {
      Quaternion<double> q(normal(rng), normal(rng), normal(rng), normal(rng));
      q = q.normalized();
      const ProjectedPath<double> p = project(std::vector<Quaternion<double>>{q}, projection);
      const Quaternion<double> back = inverseProject(p.points[0], projection);
      EXPECT_NEAR(back.norm(), 1, 1e-12);
      // The balls keep one of q and -q (the same rotation); the stereographic map keeps q itself.
      const double gap = kind == ProjectionKind::Stereographic ? (back - q).norm() : std::min((back - q).norm(), (back + q).norm());
      EXPECT_LT(gap, 1e-9) << int(kind) << " " << i;
    }
  }
  Projection hopf;
  hopf.kind = ProjectionKind::Hopf;
  EXPECT_THROW(inverseProject(Vector3<double>(0, 0, 1), hopf), InvalidInput);
  EXPECT_THROW(inverseProject(Vector3<double>(NAN, 0, 1), Projection{}), InvalidInput);
}

TEST(Projection, LiftHopfReachesThePointAndKeepsThePlaceOnTheFibre) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  Projection hopf;
  hopf.kind = ProjectionKind::Hopf;
  hopf.referenceAxis = Vector3<double>(1, 2, -0.5);
  const Vector3<double> k = hopf.referenceAxis.normalized();
  for (int i = 0; i < 200; ++i) {
    const Quaternion<double> q = Quaternion<double>(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
    const Vector3<double> target(normal(rng), normal(rng), normal(rng));
    const Quaternion<double> lifted = liftHopf(target, q, hopf);
    EXPECT_NEAR(lifted.norm(), 1, 1e-14);
    // Its image is the point (projected back to the sphere).
    EXPECT_LT((project(std::vector<Quaternion<double>>{lifted}, hopf).points[0] - target.normalized()).norm(), 1e-12);
    // The turn from q is the shortest one: about an axis square to both images, by the angle between them.
    const Vector3<double> from = rotate(q, k);
    const Quaternion<double> turn = lifted * q.conjugate();
    EXPECT_NEAR(turn.v().dot(from), 0, 1e-12);
    EXPECT_NEAR(rotationDistance(q, lifted).radians(), std::acos(std::clamp(from.dot(target.normalized()), -1.0, 1.0)), 1e-9);
  }
  // Onto its own image: unchanged; onto the opposite point: half a turn; the centre: refused.
  const Quaternion<double> q = Quaternion<double>(0.5, 0.5, -0.5, 0.5);
  EXPECT_LT((liftHopf(Vector3<double>(rotate(q, k) * 3.0), q, hopf) - q).norm(), 1e-15);
  EXPECT_LT((project(std::vector<Quaternion<double>>{liftHopf(Vector3<double>(-rotate(q, k)), q, hopf)}, hopf).points[0] + rotate(q, k)).norm(), 1e-12);
  EXPECT_THROW(liftHopf(Vector3<double>(Vector3<double>::Zero()), q, hopf), InvalidInput);
}

TEST(Projection, InverseProjectOfHugeOrTinyFinitePointsIsAUnitQuaternion) {
  for (ProjectionKind kind : {ProjectionKind::Stereographic, ProjectionKind::LogBall, ProjectionKind::Hemisphere}) {
    Projection projection;
    projection.kind = kind;
    for (const Vector3<double>& x : {Vector3<double>(1e308, 1e308, 1e308), Vector3<double>(-1e200, 0, 1e200),
                                     Vector3<double>(1e-320, 0, 0), Vector3<double>(3e-310, -3e-310, 0)}) {
      const Quaternion<double> q = inverseProject(x, projection);
      ASSERT_TRUE(q.isFinite()) << int(kind) << " " << x.transpose();
      EXPECT_NEAR(q.norm(), 1.0, 1e-15) << int(kind) << " " << x.transpose();
    }
  }
  // The right points: the rotation vector (1e308, 1e308, 1e308) pulled back to a half turn about
  // (1, 1, 1); far out on the stereographic picture is near the pole; the hemisphere's rim.
  Projection logBall;
  logBall.kind = ProjectionKind::LogBall;
  EXPECT_TRUE(test::sameRotation(inverseProject(Vector3<double>(1e308, 1e308, 1e308), logBall),
                                 quaternionFromAxisAngle<double>(Vector3<double>(1, 1, 1), Angle<double>::degrees(180)), 1e-15));
  Projection stereographic;
  EXPECT_LT((inverseProject(Vector3<double>(1e308, 1e308, 1e308), stereographic).coeffs() - stereographic.pole.coeffs()).norm(), 1e-15);
  Projection hemisphere;
  hemisphere.kind = ProjectionKind::Hemisphere;
  EXPECT_LT((inverseProject(Vector3<double>(-1e200, 0, 1e200), hemisphere).coeffs() - Vector4<double>(0, -std::sqrt(0.5), 0, std::sqrt(0.5))).norm(), 1e-15);
  Projection hopf;
  hopf.kind = ProjectionKind::Hopf;
  const Quaternion<double> lifted = liftHopf(Vector3<double>(1e308, 0, 0), Quaternion<double>(), hopf);
  EXPECT_LT((rotate(lifted, hopf.referenceAxis) - Vector3<double>(1, 0, 0)).norm(), 1e-15);
}

}  // namespace
}  // namespace quatviz
