// The plots and curve views: each lesson's charts answer its question.
#include <gmock/gmock.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "lessons.hpp"
#include "quatviz/conversions.hpp"
#include "quatviz/viz/layout.hpp"
#include "quatviz/viz/plots.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::viz {
namespace {

using test::at;
using test::lesson;

/// A number to a tenth without a trailing ".0", as the charts write degrees.
std::string tenths(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  std::string s = text;
  if (s.ends_with(".0")) s.resize(s.size() - 2);
  return s;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// The chart whose title has `part`; fails the test when there is none.
const Chart& chartTitled(const std::vector<Chart>& charts, const std::string& part) {
  const auto c = std::find_if(charts.begin(), charts.end(), [&](const Chart& x) { return contains(x.title, part); });
  if (c == charts.end()) throw std::runtime_error("no chart titled \"" + part + "\"");
  return *c;
}

/// The series called `name` exactly; fails the test when there is none.
const Series& series(const Chart& chart, const std::string& name) {
  const auto s = std::find_if(chart.series.begin(), chart.series.end(), [&](const Series& x) { return x.name == name; });
  if (s == chart.series.end()) throw std::runtime_error("chart \"" + chart.title + "\" has no series \"" + name + "\"");
  return *s;
}

const MethodPath& pathOf(const SampledScene& sampled, MethodKind kind) {
  for (const auto& p : sampled.paths())
    if (p.method.kind == kind) return p;
  throw std::runtime_error("no such method in the scene");
}

double maximum(const std::vector<double>& v) {
  double m = -HUGE_VAL;
  for (double x : v)
    if (std::isfinite(x)) m = std::max(m, x);
  return m;
}

std::string allNotes(const Chart& c) {
  std::string s;
  for (const auto& n : c.notes) s += n + "\n";
  for (const auto& m : c.marks) s += m.text + "\n";
  return s + c.title;
}

TEST(LessonCharts, GimbalLockChartsTheAnglesAndMarksTheLockWhereTheMiddleAngleIsNearest90) {
  const SampledScene sampled(lesson("gimbal-lock"));
  const auto charts = buildCharts(sampled, at(sampled.scene(), 0.5));
  const Chart& angles = chartTitled(charts, "angles");
  const MethodPath& fixed = pathOf(sampled, MethodKind::Fixed);
  // The interpolated angles are the fixed path's own triad, one series per axis, in axis colours.
  const char* axes = "xyz";
  for (int k = 0; k < 3; ++k) {
    const Series& s = series(angles, std::string(1, axes[k]) + " angle, interpolated (fixed:XYZ)");
    EXPECT_EQ(s.colour, axisColour(k, Theme::light()));
    ASSERT_EQ(s.y.size(), fixed.samples.size());
    for (std::size_t i = 0; i < s.y.size(); ++i) EXPECT_NEAR(s.y[i], fixed.samples[i].euler->angles[std::size_t(k)].degrees(), 1e-9);
  }
  // The lock mark sits at the sample where |y| is nearest 90°, and names the angle there.
  const Chart& lock = chartTitled(charts, "gimbal lock");
  std::size_t nearest = 0;
  for (std::size_t i = 0; i < fixed.samples.size(); ++i) {
    if (std::abs(std::abs(fixed.samples[i].euler->angles[1].degrees()) - 90) < std::abs(std::abs(fixed.samples[nearest].euler->angles[1].degrees()) - 90)) nearest = i;
  }
  const auto mark = std::find_if(lock.marks.begin(), lock.marks.end(), [](const ChartMark& m) { return m.text.starts_with("lock"); });
  ASSERT_NE(mark, lock.marks.end());
  EXPECT_DOUBLE_EQ(mark->x, fixed.samples[nearest].t);
  EXPECT_THAT(mark->text, testing::HasSubstr("90"));
  // The closeness measure is |cos y|: 0 at the lock, and slerp never gets there.
  const Series& own = series(lock, "fixed:XYZ");
  EXPECT_NEAR(own.y[nearest], std::abs(std::cos(fixed.samples[nearest].euler->angles[1].radians())), 1e-12);
  EXPECT_LT(own.y[nearest], 1e-9);
  EXPECT_GT(*std::min_element(series(lock, "slerp").y.begin(), series(lock, "slerp").y.end()), 0.05);
  EXPECT_FALSE(std::any_of(charts.begin(), charts.end(), [](const Chart& c) { return contains(c.title, "Angular speed"); }));
  // The fastest turn of slerp's outer or inner angle, as the note writes it, from the series drawn.
  double fastest = 0;
  for (const char* name : {"x angle of slerp's path", "z angle of slerp's path"}) {
    const Series& s = series(angles, name);
    for (std::size_t i = 0; i + 1 < s.y.size(); ++i) fastest = std::max(fastest, std::abs(s.y[i + 1] - s.y[i]) / (s.x[i + 1] - s.x[i]));
  }
  EXPECT_GT(fastest, 3 * 60 / (fixed.times.back() - fixed.times.front())) << "slerp's angles swing far faster than the interpolated y's 60°";
  EXPECT_THAT(allNotes(angles), testing::HasSubstr(tenths(fastest) + "°/t"));
}

TEST(LessonCharts, LongWayShowsTheShortWaysSpeedBeside) {
  const SampledScene sampled(lesson("long-way"));
  const auto charts = buildCharts(sampled, at(sampled.scene(), 0.3));
  const Chart& speed = chartTitled(charts, "Angular speed");
  const Scene& scene = sampled.scene();
  const double duration = scene.keys.back().time - scene.keys.front().time;
  const double shortAngle = rotationDistance(scene.keys[0].rotation.quaternion(), scene.keys[1].rotation.quaternion()).degrees();
  const Series& shortWay = series(speed, "slerp the short way (for comparison)");
  const Series& longWay = series(speed, "slerp");
  for (double v : shortWay.y) EXPECT_NEAR(v, shortAngle / duration, 1e-6);
  for (double v : longWay.y) EXPECT_NEAR(v, (360 - shortAngle) / duration, 1e-6);
  EXPECT_LT(shortWay.method, 0);
  EXPECT_THAT(allNotes(speed), testing::HasSubstr(tenths(shortAngle) + "°"));
}

TEST(LessonCharts, CurvesShowTheAngularVelocityJumpingAtKeysOnlyForPiecewiseSlerp) {
  const SampledScene sampled(lesson("curves"));
  const auto charts = buildCharts(sampled, at(sampled.scene(), 0.4));
  const Chart& direction = chartTitled(charts, "Direction of angular velocity");
  const Series& piecewise = series(direction, "piecewise-slerp");
  const KeyTimes<double>& keys = sampled.keyTimes();
  for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
    // The step that starts at the key turns ω's direction by the corner's angle.
    const auto at = std::find_if(piecewise.x.begin(), piecewise.x.end(), [&](double x) { return std::abs(x - keys[k]) < 1e-12; });
    ASSERT_NE(at, piecewise.x.end());
    EXPECT_GT(piecewise.y[std::size_t(at - piecewise.x.begin())], 30) << "key " << k;
  }
  // Between keys piecewise slerp keeps its axis; the smooth curves never jump.
  std::size_t still = 0;
  for (double v : piecewise.y) still += v < 1e-6;
  EXPECT_GE(still, piecewise.y.size() - (keys.size() - 2));
  for (const char* smooth : {"squad", "bezier", "bspline"}) EXPECT_LT(maximum(series(direction, smooth).y), 15) << smooth;
}

TEST(LessonCharts, MatrixCollapseKeepsSlerpReadableAndWritesTheSpike) {
  const SampledScene sampled(lesson("matrix-collapse"));
  const auto charts = buildCharts(sampled, at(sampled.scene(), 0.5));
  const Chart& speed = chartTitled(charts, "Angular speed");
  ASSERT_TRUE(speed.yRange);
  const double slerp = maximum(series(speed, "slerp").y), matrix = maximum(series(speed, "matrix").y);
  // The axis as laid out: the y ticks' largest value.
  Figure f;
  f.charts = {speed};
  const FigureLayout layout = layoutFigure(f, 1200, 900);
  double top = 0;
  for (const auto& t : layout.texts) {
    try {
      std::size_t used = 0;
      const double v = std::stod(t.text, &used);
      if (used == t.text.size()) top = std::max(top, v);
    } catch (const std::exception&) {
    }
  }
  EXPECT_GE(slerp / top, 0.3) << "slerp at " << slerp << " on an axis to " << top;
  EXPECT_GT(matrix, top) << "the spike is cut";
  EXPECT_THAT(allNotes(speed), testing::HasSubstr(tenths(matrix) + "°/t"));
}

TEST(LessonCharts, DriftChartsStartAtZeroOnLinearAxes) {
  const SampledScene sampled(lesson("incremental-drift"));
  const auto charts = buildCharts(sampled, at(sampled.scene(), 0));
  ASSERT_EQ(charts.size(), 2u);
  for (const Chart& c : charts) {
    EXPECT_FALSE(c.logY) << c.title;
    ASSERT_TRUE(c.yRange) << c.title;
    EXPECT_EQ(c.yRange->first, 0) << c.title;
    Figure f;
    f.charts = {c};
    const FigureLayout layout = layoutFigure(f, 1200, 900);
    // The y ticks are the texts right-aligned to the axis.
    EXPECT_TRUE(std::any_of(layout.texts.begin(), layout.texts.end(), [](const PageText& t) {
      return t.anchor == Anchor::Right && !t.text.empty() && t.text.find_first_not_of("0.") == std::string::npos;
    })) << c.title << ": a 0 tick";
  }
  // The note's numbers at the last frame are the series' last points.
  const Chart& drift = chartTitled(charts, "Drift");
  const Series& object = series(drift, "rotate the object");
  EXPECT_EQ(object.x.back(), double(sampled.scene().incremental->frames));
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", object.y.back());
  std::string written = text;
  while (written.ends_with("0")) written.pop_back();
  EXPECT_THAT(allNotes(drift), testing::HasSubstr("rotate the object " + written));
  // The rebuilt matrix stays a rotation: its loss of orthogonality is the chart's floor.
  const Series& rebuilt = series(chartTitled(charts, "orthogonality"), "rebuild from the angle");
  EXPECT_LT(maximum(rebuilt.y), 1e-5);
}

TEST(LessonCharts, CurveLessonsChartOnlyWhatTheyAreAbout) {
  {
    const SampledScene sampled(lesson("arc-length"));
    const auto charts = buildCharts(sampled, at(sampled.scene(), 0.5));
    ASSERT_EQ(charts.size(), 1u);
    const Series& table = series(charts[0], "table of 6 chords");
    const Series& gauss = series(charts[0], "Gauss quadrature");
    EXPECT_NEAR(gauss.y.back(), sampled.curveSampling().length, 1e-9);
    const double shortBy = 100 * (gauss.y.back() - table.y.back()) / gauss.y.back();
    char text[16];
    std::snprintf(text, sizeof text, "%.1f %%", shortBy);
    EXPECT_THAT(allNotes(charts[0]), testing::HasSubstr(text));
  }
  {
    const SampledScene sampled(lesson("ease-in-out"));
    const auto charts = buildCharts(sampled, at(sampled.scene(), 0.5));
    ASSERT_EQ(charts.size(), 1u);
    EXPECT_NO_THROW(series(charts[0], "distance s(t)"));
    EXPECT_NO_THROW(series(charts[0], "speed v(t)"));
  }
}

TEST(LessonCharts, ProjectionsChartDependsOnTheMap) {
  const SampledScene sampled(lesson("projections"));
  const auto charts = buildCharts(sampled, at(sampled.scene(), 0.35));
  ASSERT_EQ(charts.size(), 1u);
  EXPECT_FALSE(contains(charts[0].title, "Angular speed"));
  const Series& stereographic = series(charts[0], "stereographic");
  const Series& logBall = series(charts[0], "log ball");
  ASSERT_EQ(stereographic.y.size(), logBall.y.size());
  double differ = 0, lowest = HUGE_VAL;
  for (std::size_t i = 0; i < stereographic.y.size(); ++i) {
    if (std::isfinite(stereographic.y[i]) && std::isfinite(logBall.y[i])) differ = std::max(differ, std::abs(stereographic.y[i] - logBall.y[i]));
  }
  for (double v : stereographic.y)
    if (std::isfinite(v)) lowest = std::min(lowest, v);
  const double spread = maximum(stereographic.y) - lowest;
  EXPECT_GT(differ, 0.1) << "two maps draw different spacings";
  EXPECT_GT(spread, 0.3) << "the stereographic map stretches slerp's equal steps unevenly";
  EXPECT_NO_THROW(series(charts[0], "hemisphere"));
  EXPECT_NO_THROW(series(charts[0], "Hopf map"));
}

TEST(LessonCharts, ArcLengthCurveTellsTableAndGaussApartWithTheirErrors) {
  const Scene scene = lesson("arc-length");
  const SampledScene sampled(scene);
  const Figure f = buildCurveFigure(sampled, at(scene, 0.5));
  const auto entry = [&](const std::string& part) {
    const auto e = std::find_if(f.legend.begin(), f.legend.end(), [&](const LegendEntry& x) { return contains(x.text, part); });
    if (e == f.legend.end()) throw std::runtime_error("no legend entry " + part);
    return *e;
  };
  const LegendEntry table = entry("samples by the table"), gauss = entry("samples by Gauss quadrature");
  ASSERT_TRUE(table.shape && gauss.shape);
  EXPECT_NE(*table.shape, *gauss.shape);
  EXPECT_NE(table.colour, gauss.colour);
  int tableGlyphs = 0, gaussGlyphs = 0;
  for (const Glyph& g : f.glyphs) {
    tableGlyphs += g.shape == *table.shape && g.fill == table.colour;
    gaussGlyphs += g.shape == *gauss.shape && g.fill == gauss.colour;
  }
  EXPECT_EQ(tableGlyphs, scene.curve->samples);
  EXPECT_EQ(gaussGlyphs, scene.curve->samples);
  // One curve, not a copy per row: every glyph lies on the curve itself.
  const PositionCurve<double> curve = scene.curve->build();
  for (const Glyph& g : f.glyphs) {
    double best = HUGE_VAL;
    for (int i = 0; i <= 4000; ++i) best = std::min(best, (curve.position(i / 4000.0) - g.position).norm());
    EXPECT_LT(best, 5e-3);
  }
  // The table's error, measured here by quadrature, is the number the legend writes.
  const CurveSampling& cs = sampled.curveSampling();
  double worst = 0;
  const auto& u = cs.rows[1].parameters;
  for (std::size_t i = 0; i < u.size(); ++i) worst = std::max(worst, std::abs(cs.gauss->lengthTo(u[i]) - cs.length * double(i) / double(u.size() - 1)));
  char text[16];
  std::snprintf(text, sizeof text, "%.4f", worst);
  EXPECT_THAT(table.text, testing::HasSubstr(text));
  EXPECT_GT(worst, 0.05);
}

TEST(LessonCharts, EveryChartDrawsAMethodOrALessonMeasureInItsOwnColours) {
  for (const auto& file : test::lessons()) {
    const Scene scene = loadScene(file);
    if (std::find(scene.views.begin(), scene.views.end(), ViewKind::Plots) == scene.views.end()) continue;
    for (const Theme& theme : {Theme::light(), Theme::dark()}) {
      const SampledScene sampled(scene);
      ViewOptions options = ViewOptions::of(scene, 4.0 / 3.0);
      options.theme = theme;
      const Figure f = buildPlotsFigure(sampled, options);
      std::vector<Method> methods;
      for (const auto& p : sampled.paths()) methods.push_back(p.method);
      const auto styles = methodStyles(methods, theme);
      ASSERT_FALSE(f.charts.empty()) << file;
      for (const Chart& c : f.charts) {
        int drawn = 0;
        for (const Series& s : c.series) {
          int finite = 0;
          for (std::size_t i = 0; i < s.y.size(); ++i) finite += std::isfinite(s.x[i]) && std::isfinite(s.y[i]);
          drawn += finite >= 2;
          if (s.method >= 0) {
            EXPECT_EQ(s.colour, styles[std::size_t(s.method)].colour) << file << " " << s.name;
          } else {
            const bool own = s.colour == theme.foreground || s.colour == theme.faint || s.colour == axisColour(0, theme) || s.colour == axisColour(1, theme) ||
                             s.colour == axisColour(2, theme);
            EXPECT_TRUE(own) << file.stem() << ": \"" << s.name << "\" is not a method but is drawn in " << hex(s.colour);
          }
        }
        EXPECT_GE(drawn, 1) << file.stem() << ": chart \"" << c.title << "\" draws nothing";
      }
    }
  }
}

}  // namespace
}  // namespace quatviz::viz
