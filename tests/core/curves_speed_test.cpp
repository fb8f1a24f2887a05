// Position curves, arc length by both of the lecture's methods, their inverses, and easing.
#include "quatviz/arc_length.hpp"
#include "quatviz/easing.hpp"

#include "test_support.hpp"

namespace quatviz {
namespace {

/// A circle arc of radius r over [0, angle] and a helix: lengths known exactly.
class Helix : public ParametricCurve<double> {
 public:
  Helix(double radius, double pitch, double turns) : r_(radius), c_(pitch / (2 * Constants<double>::pi)), turns_(turns) {}
  Vector3<double> position(double u) const override {
    const double a = u * turns_ * 2 * Constants<double>::pi;
    return {r_ * std::cos(a), r_ * std::sin(a), c_ * a};
  }
  Vector3<double> derivative(double u) const override {
    const double k = turns_ * 2 * Constants<double>::pi, a = u * k;
    return Vector3<double>(-r_ * std::sin(a), r_ * std::cos(a), c_) * k;
  }
  double exactLength() const { return turns_ * 2 * Constants<double>::pi * std::sqrt(r_ * r_ + c_ * c_); }

 private:
  double r_, c_, turns_;
};

/// The length of a Bezier to ~1e-15: 60-point Gauss-Legendre on 200 pieces per segment.
double referenceLength(const PositionCurve<double>& c) {
  double total = 0;
  const int pieces = 200 * int(c.segmentCount());
  for (int k = 0; k < pieces; ++k) total += gaussLength(c, double(k) / pieces, double(k + 1) / pieces, 60).length;
  return total;
}

const std::vector<Vector3<double>> kBezier{{0, 0, 0}, {1, 2, 0}, {3, -1, 1}, {4, 1, 0.5}};

TEST(PositionCurves, PassThroughTheirPointsWithStatedTangents) {
  const std::vector<Vector3<double>> p{{0, 0, 0}, {1, 1, 0}, {3, 0, 1}, {4, 2, 2}};
  for (const auto& c : {PositionCurve<double>::linear(p), PositionCurve<double>::catmullRom(p),
                        PositionCurve<double>::catmullRom(p, 0.5), PositionCurve<double>::kochanekBartels(p, 0.3, -0.2, 0.1)}) {
    ASSERT_EQ(c.segmentCount(), 3u);
    for (int i = 0; i < 4; ++i) EXPECT_LT((c.position(i / 3.0) - p[i]).norm(), 1e-14);
  }
  // Uniform Catmull-Rom: tangent at an inner point (p_i+1 - p_i-1)/2 per segment, i.e. 3x that per u.
  const auto cr = PositionCurve<double>::catmullRom(p);
  EXPECT_LT((cr.derivative(1.0 / 3.0) - (p[2] - p[0]) / 2 * 3).norm(), 1e-12);
  // TCB with all zero is Catmull-Rom.
  const auto kb = PositionCurve<double>::kochanekBartels(p, 0, 0, 0);
  for (double u : {0.1, 0.5, 0.77}) EXPECT_LT((kb.position(u) - cr.position(u)).norm(), 1e-14);
  // Hermite: given tangents are honoured.
  const auto h = PositionCurve<double>::hermite({p[0], p[1]}, {{1, 0, 0}, {0, 5, 0}});
  EXPECT_LT((h.derivative(0) - Vector3<double>(1, 0, 0)).norm(), 1e-14);
  EXPECT_LT((h.derivative(1) - Vector3<double>(0, 5, 0)).norm(), 1e-14);
  EXPECT_THROW(PositionCurve<double>::bezier({p[0], p[1], p[2]}), InvalidInput);
  EXPECT_THROW(PositionCurve<double>::catmullRom({p[0], p[0], p[1]}, 0.5), InvalidInput);
  EXPECT_THROW(PositionCurve<double>::linear({p[0]}), InvalidInput);
}

TEST(ArcLength, ClosedFormsByQuadratureAndTable) {
  const auto line = PositionCurve<double>::linear({{0, 0, 0}, {3, 4, 12}});
  EXPECT_NEAR(adaptiveGaussLength(line, 0.0, 1.0, 1e-13).length, 13.0, 1e-12);
  EXPECT_NEAR(ArcLengthTable<double>(line, 10).totalLength(), 13.0, 1e-12);
  const Helix circle(2.0, 0.0, 0.25);  // a quarter circle of radius 2
  EXPECT_NEAR(adaptiveGaussLength(circle, 0.0, 1.0, 1e-13).length, Constants<double>::pi, 1e-12);
  const Helix helix(1.5, 0.7, 3.0);
  EXPECT_NEAR(adaptiveGaussLength(helix, 0.0, 1.0, 1e-12).length / helix.exactLength(), 1.0, 1e-12);
  const ArcLengthTable<double> table(helix, 100000);
  EXPECT_NEAR(table.totalLength() / helix.exactLength(), 1.0, 1e-8);
  EXPECT_LT(table.totalLength(), helix.exactLength()) << "chords are shorter than the arc";
  // LENGTH(u1, u2) is additive and antisymmetric.
  const auto bez = PositionCurve<double>::bezier(kBezier);
  const double a = adaptiveGaussLength(bez, 0.1, 0.4, 1e-13).length, b = adaptiveGaussLength(bez, 0.4, 0.9, 1e-13).length;
  EXPECT_NEAR(a + b, adaptiveGaussLength(bez, 0.1, 0.9, 1e-13).length, 1e-12);
  EXPECT_NEAR(adaptiveGaussLength(bez, 0.9, 0.1, 1e-13).length, -(a + b), 1e-12);
}

TEST(ArcLength, AnyScaleOfCurveIsMeasuredInBoundedWorkOrRefused) {
  // An absolute tolerance below what rounding allows at this scale: the work stays small, and the
  // length is right to rounding, from 1e-300 to 1e300 (lengths past 1e154 square to infinity).
  for (double scale : {1e-300, 1e-5, 1.0, 1e5, 1e154, 1e200, 1e300}) {
    std::vector<Vector3<double>> points;
    for (const auto& p : kBezier) points.push_back(p * scale);
    const auto bez = PositionCurve<double>::bezier(points);
    const auto gauss = adaptiveGaussLength(bez, 0.0, 1.0, 1e-12);
    EXPECT_LT(gauss.evaluations, 20000) << scale;
    const double exact = referenceLength(PositionCurve<double>::bezier(kBezier)) * scale;
    EXPECT_NEAR(gauss.length, exact, std::max(1e-12, 1e-11 * exact)) << scale;
    const ArcLengthParametrization<double> inverse(bez);
    EXPECT_LT(inverse.evaluations(), 200000) << scale;
    const double half = inverse.parameterAt(inverse.totalLength() / 2);
    EXPECT_NEAR(adaptiveGaussLength(bez, 0.0, half, 1e-12).length / inverse.totalLength(), 0.5, std::max(1e-10, 1e-12 / exact)) << scale;
    EXPECT_NEAR(ArcLengthTable<double>(bez, 1000).totalLength() / gauss.length, 1.0, 1e-4) << scale;  // chords: 1/N^2
  }
  // A length past the largest double cannot be measured: refused, not looped on.
  std::vector<Vector3<double>> huge;
  for (const auto& p : kBezier) huge.push_back(p * 4e307);
  const auto bez = PositionCurve<double>::bezier(huge);
  EXPECT_THROW(adaptiveGaussLength(bez, 0.0, 1.0, 1e-12), InvalidInput);
  EXPECT_THROW(ArcLengthTable<double>(bez, 100), InvalidInput);
}

TEST(ArcLength, GaussReachesOneTenBillionthWithFarFewerEvaluationsThanTheTable) {
  const auto bez = PositionCurve<double>::bezier(kBezier);
  const double exact = referenceLength(bez);
  const auto gauss = adaptiveGaussLength(bez, 0.0, 1.0, 1e-11 * exact);
  EXPECT_LT(std::abs(gauss.length - exact) / exact, 1e-10);
  EXPECT_LT(gauss.evaluations, 1000);
  // The table's error falls like 1/N^2: ten thousand evaluations are still short of 1e-10.
  const ArcLengthTable<double> table(bez, 10000);
  EXPECT_GT(std::abs(table.totalLength() - exact) / exact, 1e-10);
  EXPECT_GT(table.evaluations(), 10 * gauss.evaluations);
  const ArcLengthTable<double> coarse(bez, 1000);
  const double ratio = std::abs(coarse.totalLength() - exact) / std::abs(table.totalLength() - exact);
  EXPECT_NEAR(ratio, 100.0, 5.0);
}

TEST(ArcLength, InversesAreMonotoneIncludingAZeroSpeedPoint) {
  // Coincident control points: the speed is zero at u = 0.
  const auto cusp = PositionCurve<double>::bezier({{0, 0, 0}, {0, 0, 0}, {1, 1, 0}, {2, 0, 0}});
  EXPECT_NEAR(cusp.derivative(0).norm(), 0.0, 0.0);
  const ArcLengthParametrization<double> arc(cusp);
  const ArcLengthTable<double> table(cusp, 20000);
  double previousU = -1, previousTableU = -1, previousG = -1;
  for (int k = 0; k <= 200; ++k) {
    const double s = arc.totalLength() * k / 200;
    const double u = arc.parameterAt(s);
    EXPECT_GT(u, previousU - 1e-15);
    EXPECT_NEAR(adaptiveGaussLength(cusp, 0.0, u, 1e-13).length, s, 1e-10);
    const double tu = table.parameterAt(table.totalLength() * k / 200);
    EXPECT_GE(tu, previousTableU);
    EXPECT_NEAR(tu, u, 1e-3);
    const double g = table.lengthTo(k / 200.0);
    EXPECT_GE(g, previousG);
    previousU = u;
    previousTableU = tu;
    previousG = g;
  }
  EXPECT_EQ(arc.parameterAt(-1), 0.0);
  EXPECT_EQ(arc.parameterAt(1e9), 1.0);
}

TEST(ArcLength, ReparametrizationGivesEqualArcLengthSteps) {
  const auto bez = PositionCurve<double>::bezier(kBezier);
  const ArcLengthParametrization<double> arc(bez);
  const int steps = 50;
  std::vector<double> u;
  for (int k = 0; k <= steps; ++k) u.push_back(arc.parameterAt(arc.totalLength() * k / steps));
  for (int k = 0; k < steps; ++k) {
    EXPECT_NEAR(adaptiveGaussLength(bez, u[k], u[k + 1], 1e-13).length, arc.totalLength() / steps, 1e-9 * arc.totalLength());
  }
}

/// A wavy helix through `count` points.
PositionCurve<double> wavyCurve(int count) {
  std::vector<Vector3<double>> points;
  for (int i = 0; i < count; ++i) {
    const double t = i;
    points.push_back({std::cos(0.05 * t) * (1 + 0.2 * std::sin(0.7 * t)), std::sin(0.05 * t), 0.01 * t});
  }
  return PositionCurve<double>::catmullRom(points);
}

/// The same Bezier segments in long double: the reference lengths are measured on.
PositionCurve<long double> inLongDouble(const PositionCurve<double>& c) {
  std::vector<Vector3<long double>> control{c.segment(0)[0].cast<long double>()};
  for (std::size_t i = 0; i < c.segmentCount(); ++i) {
    for (int k = 1; k < 4; ++k) control.push_back(c.segment(i)[k].cast<long double>());
  }
  return PositionCurve<long double>::bezier(control);
}

TEST(ArcLength, APieceOfALongCurveIsMeasuredToRoundingInFewEvaluations) {
  // Near u = 1 a double resolves only ~1e-16 in u, 1e-13 of a segment of a curve of a thousand:
  // measured in the segment's own parameter, a tolerance below rounding stops at rounding.
  const auto curve = wavyCurve(1000);
  const auto piece = adaptiveGaussLength(curve, 0.9371, 0.9376, 1e-18);
  EXPECT_LT(piece.evaluations, 1000);
  const auto reference = adaptiveGaussLength(inLongDouble(curve), (long double)0.9371, (long double)0.9376, 1e-20L);
  EXPECT_NEAR(piece.length / double(reference.length), 1.0, 1e-14);
}

TEST(ArcLength, TheParametrizationsLengthsAgreeWithQuadratureOverTheirWholeSpan) {
  const auto curve = wavyCurve(1000);
  const auto reference = inLongDouble(curve);
  const ArcLengthParametrization<double> arc(curve);
  for (int k = 0; k <= 200; ++k) {
    const double u = 0.999 * k / 200 + 1e-4 * std::sin(k), v = u + 0.0007 * (k % 3);
    const double g = double(adaptiveGaussLength(reference, 0.0L, (long double)u, 1e-15L).length);
    EXPECT_NEAR(arc.lengthTo(u), g, 1e-12 * g) << u;
    if (v > u) {
      const double step = double(adaptiveGaussLength(reference, (long double)u, (long double)v, 1e-15L).length);
      EXPECT_NEAR(arc.length(u, v), step, 1e-12 * step) << u;
      EXPECT_EQ(arc.length(v, u), -arc.length(u, v));
    }
  }
  EXPECT_EQ(arc.lengthTo(0), 0.0);
  EXPECT_EQ(arc.lengthTo(1), arc.totalLength());
  EXPECT_EQ(arc.lengthTo(2), arc.totalLength());
  EXPECT_NEAR(arc.totalLength() / double(adaptiveGaussLength(reference, 0.0L, 1.0L, 1e-18L).length), 1.0, 1e-12);
  // The table is at the segment boundaries: one piece of quadrature per query, whatever u.
  const long long built = arc.evaluations();
  for (int k = 0; k <= 200; ++k) (void)arc.lengthTo(k / 200.0);
  EXPECT_LT(arc.evaluations() - built, 201 * 200);
}

class EasingTest : public ::testing::TestWithParam<int> {};

std::vector<Easing<double>> allEasings() {
  return {Easing<double>::linear(),         Easing<double>::smoothstep(),        Easing<double>::smootherstep(),
          Easing<double>::sine(0.2, 0.7),   Easing<double>::sine(0, 1),          Easing<double>::sine(0.5, 0.5),
          Easing<double>::parabolic(0.3, 0.6), Easing<double>::parabolic(0, 1),
          Easing<double>::profile({0, 0.2, 0.5, 1}, {0, 3, 3, 1})};
}

TEST(Easing, EndpointsMonotoneUnitDistanceAndVelocityIsTheDerivative) {
  for (const auto& e : allEasings()) {
    EXPECT_NEAR(e.position(0), 0.0, 1e-15);
    EXPECT_NEAR(e.position(1), 1.0, 1e-15);
    double previous = 0, integral = 0;
    const int n = 20000;
    for (int k = 1; k <= n; ++k) {
      const double t = double(k) / n;
      EXPECT_GE(e.position(t), previous - 1e-15);
      previous = e.position(t);
      integral += (e.velocity(t - 0.5 / n)) / n;  // midpoint rule
      if (k % 97 == 0 && t < 0.999) {
        const double h = 1e-6;
        EXPECT_NEAR((e.position(t + h) - e.position(t - h)) / (2 * h), e.velocity(t), 1e-5) << int(e.kind()) << " t " << t;
      }
    }
    EXPECT_NEAR(integral, 1.0, 1e-7) << int(e.kind());
  }
}

TEST(Easing, VelocityIsContinuousWherePromisedAndStartsFromRest) {
  const auto sine = Easing<double>::sine(0.2, 0.7), parabolic = Easing<double>::parabolic(0.3, 0.6);
  for (const auto& [e, joints] : {std::pair{sine, std::vector<double>{0.2, 0.7}}, std::pair{parabolic, std::vector<double>{0.3, 0.6}}}) {
    for (double j : joints) EXPECT_NEAR(e.velocity(j - 1e-9), e.velocity(j + 1e-9), 1e-6);
    EXPECT_NEAR(e.velocity(0), 0.0, 1e-15);
    EXPECT_NEAR(e.velocity(1), 0.0, 1e-15);
  }
  EXPECT_NEAR(Easing<double>::smoothstep().velocity(0.5), 1.5, 1e-15);
  EXPECT_THROW(Easing<double>::sine(0.8, 0.2), InvalidInput);
  EXPECT_THROW(Easing<double>::parabolic(-0.1, 0.5), InvalidInput);
  EXPECT_THROW(Easing<double>::profile({0, 1}, {0, 0}), InvalidInput);
  EXPECT_THROW(Easing<double>::profile({0, 0.5, 0.5, 1}, {1, 1, 1, 1}), InvalidInput);
  EXPECT_THROW(Easing<double>::profile({0, 1}, {1, -1}), InvalidInput);
}

}  // namespace
}  // namespace quatviz
