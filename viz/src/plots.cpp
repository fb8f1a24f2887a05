#include "quatviz/viz/plots.hpp"

#include <algorithm>
#include <cmath>

#include "quatviz/spacetime.hpp"
#include "view_support.hpp"

namespace quatviz::viz {

namespace {

constexpr double kDegrees = 180 / M_PI;

/// The key times as marks, named "q0", "q1", ... when there are few enough to read.
std::vector<ChartMark> keyMarks(const Scene& scene) {
  std::vector<ChartMark> marks;
  for (std::size_t i = 0; i < scene.keys.size(); ++i) {
    marks.push_back({scene.keys[i].time, scene.keys.size() <= 8 ? "q" + detail::subscript(int(i)) : std::string()});
  }
  return marks;
}

/// "lerp and nlerp: the same curve" for every group of series that coincide; the earlier ones of
/// a group are drawn wider, so each shows beside the one drawn over it.
std::vector<std::string> coincidences(std::vector<Series>& series, const std::string& what) {
  std::vector<std::string> notes;
  std::vector<bool> grouped(series.size(), false);
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (grouped[i]) continue;
    std::vector<std::string> names{series[i].name};
    for (std::size_t j = i + 1; j < series.size(); ++j) {
      if (grouped[j] || series[j].y.size() != series[i].y.size()) continue;
      double scale = 1e-300, gap = 0;
      for (std::size_t k = 0; k < series[i].y.size(); ++k) {
        scale = std::max({scale, std::abs(series[i].y[k]), std::abs(series[j].y[k])});
        gap = std::max(gap, std::abs(series[i].y[k] - series[j].y[k]));
      }
      if (gap <= 1e-6 * scale) grouped[j] = true, names.push_back(series[j].name);
    }
    if (names.size() < 2) continue;
    std::size_t later = names.size() - 1;
    series[i].width = 3 + 3.5 * double(later);
    for (std::size_t j = i + 1; j < series.size(); ++j) {
      if (grouped[j] && series[j].width == 3 && later > 0) series[j].width = 3 + 3.5 * double(--later);
    }
    notes.push_back(detail::joinedNames(names) + ": the same " + what + " (drawn over each other)");
  }
  return notes;
}

Chart angularSpeedChart(const SampledScene& sampled, const std::vector<MethodStyle>& styles, double now) {
  Chart c{.title = "Angular speed: how fast each method turns", .xLabel = "t", .yLabel = "degrees per unit of t", .logY = false, .cursor = now, .marks = keyMarks(sampled.scene())};
  const auto& paths = sampled.paths();
  for (std::size_t m = 0; m < paths.size(); ++m) {
    const MethodPath& p = paths[m];
    if (!p.metrics) continue;
    const PathMetrics<double>& metrics = *p.metrics;
    Series s{p.method.name(), {}, {}, styles[m].colour, styles[m].dash, int(m)};
    for (std::size_t i = 0; i < metrics.angularSpeed.size(); ++i) {
      // Each step's mean speed, at the middle of its step.
      s.x.push_back((p.times[i] + p.times[i + 1]) / 2), s.y.push_back(metrics.angularSpeed[i] * kDegrees);
    }
    c.series.push_back(std::move(s));
  }
  c.notes = coincidences(c.series, "speed");
  c.xRange = timeRange(sampled.scene());
  c.time = std::pair{0.0, 1.0};
  // Speeds that differ by a few per cent are shown from 0, so that they look it.
  double lo = 1e300, hi = 0;
  for (const auto& s : c.series)
    for (double v : s.y) lo = std::min(lo, v), hi = std::max(hi, v);
  if (hi > 0 && hi - lo < 0.25 * hi) c.yRange = {{0.0, hi}};
  return c;
}

/// Palette colours no method of the figure is drawn in, for the series that are not methods.
std::vector<Rgb> freeColours(const std::vector<MethodStyle>& styles, const Theme& theme) {
  using namespace okabe_ito;
  std::vector<Rgb> free;
  for (const Rgb& c : {bluishGreen, reddishPurple, vermillion, blue, orange, skyBlue, theme.ink}) {
    if (std::none_of(styles.begin(), styles.end(), [&](const MethodStyle& s) { return s.colour == c; })) free.push_back(c);
  }
  // Every palette colour taken: greys no method uses.
  for (const Rgb& grey : {Rgb{0.62, 0.62, 0.62}, Rgb{0.3, 0.3, 0.3}}) {
    if (free.size() < 2) free.push_back(grey);
  }
  return free;
}

/// Matrix interpolation leaves SO(3): det M(t) and ||M^T M - I|| of the raw matrix.
std::optional<Chart> matrixChart(const SampledScene& sampled, const std::vector<MethodStyle>& styles, const Theme& theme, double now) {
  for (const MethodPath& p : sampled.paths()) {
    if (p.method.kind != MethodKind::Matrix) continue;
    Chart c{.title = "The interpolated matrix leaves the rotations", .xLabel = "t", .yLabel = "det M(t) and ‖MᵀM − I‖", .logY = false, .cursor = now, .marks = keyMarks(sampled.scene())};
    const auto colours = freeColours(styles, theme);
    Series det{"det M(t) (1 for a rotation)", {}, {}, colours[0], Dash::Solid};
    Series ortho{"‖M(t)ᵀM(t) − I‖ (0 for a rotation)", {}, {}, colours[1], Dash::Dashed};
    for (const SceneSample& s : p.samples) {
      if (!s.determinant || !s.orthogonalityError) continue;
      det.x.push_back(s.t), det.y.push_back(*s.determinant);
      ortho.x.push_back(s.t), ortho.y.push_back(*s.orthogonalityError);
    }
    c.series = {det, ortho};
    c.xRange = timeRange(sampled.scene());
    c.time = std::pair{0.0, 1.0};
    return c;
  }
  return std::nullopt;
}

/// Beside the space-time optimum, every curve's angular acceleration and the energy it minimizes,
/// all measured on the optimum's own grid (64 steps a segment, every key a sample), so the numbers
/// are the ones the optimization compares and do not change with the scene's step count.
std::optional<Chart> accelerationChart(const SampledScene& sampled, const std::vector<MethodStyle>& styles, double now) {
  const auto& paths = sampled.paths();
  if (std::none_of(paths.begin(), paths.end(), [](const MethodPath& p) { return p.method.kind == MethodKind::SpaceTime; })) return std::nullopt;
  Chart c{.title = "Angular acceleration: the optimum keeps its square least", .xLabel = "t", .yLabel = "radians per unit of t²", .logY = false, .cursor = now, .marks = keyMarks(sampled.scene())};
  const KeyTimes<double>& keys = sampled.keyTimes();
  std::vector<double> keyTimes;
  for (std::size_t k = 0; k < keys.size(); ++k) keyTimes.push_back(keys[k]);
  const std::vector<double> grid = spaceTimeGrid(keyTimes, int(std::min<std::size_t>(64 * (keys.size() - 1), 4096)));
  std::vector<std::pair<double, std::string>> energies;
  std::vector<std::string> unbounded;
  for (std::size_t m = 0; m < paths.size(); ++m) {
    const MethodPath& p = paths[m];
    // Piecewise slerp's speed jumps at every key: its acceleration there (and its energy) has no
    // bound, and any number for it would only measure the grid.
    if (p.method.kind == MethodKind::PiecewiseSlerp || !p.method.isCurve()) {
      unbounded.push_back(p.method.name());
      continue;
    }
    std::vector<Quaternion<double>> q;
    for (double t : grid) q.push_back(p.track.value(t));
    const std::vector<double> a = angularAccelerations(q, grid);
    Series s{p.method.name(), {}, {}, styles[m].colour, styles[m].dash, int(m)};
    for (std::size_t i = 0; i < a.size(); ++i) s.x.push_back(grid[i + 1]), s.y.push_back(a[i]);
    c.series.push_back(std::move(s));
    energies.emplace_back(measureAcceleration(q, grid, EndCondition::Free).energy, p.method.name());
  }
  std::sort(energies.begin(), energies.end());
  std::string line = "∫|angular acceleration|² dt (rad²/t³): ";
  for (std::size_t i = 0; i < energies.size(); ++i) {
    line += (i ? ", " : "") + energies[i].second + " " + detail::formatFixed(energies[i].first, energies[i].first < 100 ? 1 : 0);
  }
  c.notes = {line};
  for (const auto& name : unbounded) c.notes.push_back(name + " is not drawn: its speed jumps at the keys, so its acceleration there has no bound.");
  c.xRange = timeRange(sampled.scene());
  c.time = std::pair{0.0, 1.0};
  return c;
}

/// slerp's sine formula against its power form q1 (q1^-1 q2)^t: the angle between them.
std::optional<Chart> slerpFormsChart(const SampledScene& sampled, const std::vector<MethodStyle>& styles, const Theme& theme) {
  const MethodPath *sine = nullptr, *power = nullptr;
  for (const MethodPath& p : sampled.paths()) {
    if (p.method.kind == MethodKind::Slerp) sine = &p;
    if (p.method.kind == MethodKind::SlerpPower) power = &p;
  }
  if (!sine || !power || sine->quaternions.size() != power->quaternions.size()) return std::nullopt;
  Chart c{.title = "The two slerp formulas agree to rounding", .xLabel = "t", .yLabel = "angle between them (degrees, log scale)", .logY = true, .marks = keyMarks(sampled.scene())};
  Series s{"angle between the sine and the power form", {}, {}, freeColours(styles, theme)[0], Dash::Solid};
  for (std::size_t i = 0; i < sine->quaternions.size(); ++i) {
    const double angle = sphereAngle(sine->quaternions[i].normalized(), power->quaternions[i].normalized()).degrees();
    // A log axis cannot show 0: agreement to the last bit sits at one rounding of a double.
    s.x.push_back(sine->times[i]), s.y.push_back(std::max(angle, 1e-17));
  }
  c.series = {s};
  c.notes = {"Where the two agree to the last bit the angle is 0, drawn at 10⁻¹⁷."};
  c.xRange = timeRange(sampled.scene());
  c.time = std::pair{0.0, 1.0};
  return c;
}

std::vector<Chart> curveCharts(const SampledScene& sampled, double fraction) {
  const CurveSampling& cs = sampled.curveSampling();
  const SceneCurve& curve = *sampled.scene().curve;
  Chart g{.title = "Arc length G(u) along the curve", .xLabel = "curve parameter u", .yLabel = "arc length", .logY = false};
  g.series = {Series{"Gauss quadrature", cs.u, cs.lengthByQuadrature, okabe_ito::blue, Dash::Solid},
              Series{"table of " + std::to_string(curve.tableIntervals) + " chords", cs.u, cs.lengthByTable, okabe_ito::vermillion, Dash::Dashed}};
  g.xRange = {{0.0, 1.0}};

  const bool eased = cs.easing.kind() != EaseKind::Linear;
  Chart motion{.title = eased ? "Ease in, ease out: distance s(t) and speed v(t)" : "No easing: distance s(t) and speed v(t)", .xLabel = "t (fraction of the motion)", .yLabel = "s(t) and v(t)", .logY = false, .cursor = fraction};
  const auto [k1, k2] = cs.easing.phases();
  if (cs.easing.kind() == EaseKind::Sine || cs.easing.kind() == EaseKind::Parabolic) {
    motion.marks = {{k1, "k₁ = " + detail::formatFixed(k1, 2)}, {k2, "k₂ = " + detail::formatFixed(k2, 2)}};
  }
  Series s{"distance s(t)", {}, {}, okabe_ito::bluishGreen, Dash::Solid};
  Series v{"speed v(t)", {}, {}, okabe_ito::reddishPurple, Dash::Dashed};
  constexpr int n = 200;
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n;
    s.x.push_back(t), s.y.push_back(cs.easing.position(t));
    v.x.push_back(t), v.y.push_back(cs.easing.velocity(t));
  }
  motion.series = {s, v};
  motion.xRange = {{0.0, 1.0}};
  const auto [t0, t1] = timeRange(sampled.scene());
  motion.time = std::pair{t0, t1 - t0};
  return {g, motion};
}

/// The drift of the three incremental strategies against frames: distance to the exact rotation,
/// and how far the turned body has sheared or changed size.
std::vector<Chart> incrementalCharts(const SampledScene& sampled) {
  const SceneIncremental& inc = *sampled.scene().incremental;
  const std::string precision = inc.singlePrecision ? "float" : "double";
  Chart error{.title = "Drift from the exact rotation (" + precision + ")", .xLabel = "frame k", .yLabel = "‖Eₖ − R(k·d)‖ (log scale)", .logY = true};
  Chart shear{.title = "Loss of orthogonality (" + precision + ")", .xLabel = "frame k", .yLabel = "‖EₖᵀEₖ − I‖ (log scale)", .logY = true};
  struct Look {
    const char* name;
    Rgb colour;
    Dash dash;
  };
  auto look = [](IncrementalStrategy strategy) {
    switch (strategy) {
      case IncrementalStrategy::RotateObject: return Look{"rotate the object", okabe_ito::vermillion, Dash::Solid};
      case IncrementalStrategy::AccumulateMatrix: return Look{"accumulate the matrix", okabe_ito::orange, Dash::Dashed};
      case IncrementalStrategy::RebuildMatrix: break;
    }
    return Look{"rebuild from the angle", okabe_ito::blue, Dash::DashDot};
  };
  const auto& runs = sampled.incrementalDrift().runs;
  for (auto [chart, errorKind] : {std::pair{&error, 0}, {&shear, 1}}) {
    for (const auto& run : runs) {
      const Look l = look(run.strategy);
      const auto& values = errorKind == 0 ? run.errorToExact : run.orthogonalityError;
      Series series{l.name, {}, {}, l.colour, l.dash};
      // The object and the matrix drift almost alike: the first drawn wide beneath the second.
      if (run.strategy == IncrementalStrategy::RotateObject) series.width = 7;
      // About 400 points a series: the largest value of every stride of frames.
      const std::size_t stride = std::max<std::size_t>(1, values.size() / 400);
      for (std::size_t i = 0; i < values.size(); i += stride) {
        double worst = 0;
        for (std::size_t j = i; j < std::min(values.size(), i + stride); ++j) worst = std::max(worst, values[j]);
        // A log axis cannot show 0: exact frames sit at one rounding of the precision.
        const double floor = inc.singlePrecision ? 1e-8 : 1e-17;
        series.x.push_back(double(i + 1));
        series.y.push_back(std::max(worst, floor));
      }
      chart->series.push_back(std::move(series));
    }
    chart->xRange = {{1.0, double(inc.frames)}};
    chart->notes = coincidences(chart->series, "values");
  }
  return {error, shear};
}

}  // namespace

std::vector<Chart> buildCharts(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  const auto [t0, t1] = timeRange(scene);
  const double now = std::clamp(options.time, t0, t1);
  // Each lesson plots what it is about: the drift, the curve, or the methods' pace.
  if (scene.incremental) return incrementalCharts(sampled);
  if (scene.curve) return curveCharts(sampled, (now - t0) / (t1 - t0));
  std::vector<MethodStyle> styles;
  {
    std::vector<Method> methods;
    for (const auto& p : sampled.paths()) methods.push_back(p.method);
    styles = methodStyles(methods, options.theme);
  }
  std::vector<Chart> charts = {angularSpeedChart(sampled, styles, now)};
  if (auto c = matrixChart(sampled, styles, options.theme, now)) charts.push_back(std::move(*c));
  if (auto c = slerpFormsChart(sampled, styles, options.theme)) charts.push_back(std::move(*c));
  if (auto c = accelerationChart(sampled, styles, now)) charts.push_back(std::move(*c));
  return charts;
}

Figure buildPlotsFigure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  Figure f;
  f.theme = options.theme;
  detail::addSceneText(f, scene, "plots");
  const auto [t0, t1] = timeRange(scene);
  f.charts = buildCharts(sampled, options);
  // One legend for all charts: each series name once.
  for (const auto& c : f.charts) {
    for (const auto& s : c.series) {
      if (std::none_of(f.legend.begin(), f.legend.end(), [&](const LegendEntry& e) { return e.text == s.name; })) {
        f.legend.push_back({s.name, s.colour, s.dash, std::nullopt, 1, s.method});
      }
    }
  }
  for (const auto& p : sampled.paths()) f.methods.push_back(p.method.name());
  if (!scene.incremental) {
    f.notes.push_back(detail::formatNow(scene, std::clamp(options.time, t0, t1)) + " (the solid vertical line)" +
                      (scene.curve ? std::string() : "; dashed lines at the key times; " + std::to_string(scene.steps) + " steps per path"));
  }
  return f;
}

}  // namespace quatviz::viz
