// The curve view: the scene's position curve drawn once, large, with the samples the lesson
// compares on it. Without easing (the arc-length lesson): the forward-differencing table's chords,
// the samples it places at "equal" arc length (squares), the ones Gauss quadrature with
// Newton-bisection places (dots), and equal steps in u (ticks across the curve), with how far each
// is from equal arc length. With easing: the eased samples at equal times (dots) against equal arc
// length (ticks), which they crowd before and after.
#include <algorithm>
#include <cmath>

#include "quatviz/arc_length.hpp"
#include "view_support.hpp"

namespace quatviz::viz {

namespace {

}  // namespace

Figure buildCurveFigure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  if (!scene.curve) throw InvalidInput("the curve view needs a \"curve\" in the scene");
  Figure f;
  f.theme = options.theme;
  detail::addSceneText(f, sampled, ViewKind::Curve, scene.curve->easing.kind() != EaseKind::Linear ? "easing on the curve" : "samples on the curve");
  const auto [t0, t1] = timeRange(scene);
  const double now = std::clamp(options.time, t0, t1);
  const double fraction = t1 > t0 ? (now - t0) / (t1 - t0) : 0;
  const CurveSampling& cs = sampled.curveSampling();
  const PositionCurve<double>& curve = cs.curve;
  const double length = cs.length;
  const int n = scene.curve->samples;
  const auto& rows = cs.rows;
  const double nowParameter = cs.easedParameter(fraction);
  const bool eased = cs.easing.kind() != EaseKind::Linear;

  // A curve of any size is drawn at a size the renderers hold (they work in single precision):
  // centred and scaled to about 1 when it is far larger or smaller, which a note says.
  Point lo = Point::Constant(HUGE_VAL), hi = Point::Constant(-HUGE_VAL);
  for (int i = 0; i <= 400; ++i) {
    const Point p = curve.position(i / 400.0);
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  const double extent = std::max({hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z()});
  const bool rescaled = extent > 0 && (extent > 1e4 || extent < 1e-4);
  const Point centre = (lo / 2 + hi / 2);
  auto place = [&](const Point& p) { return rescaled ? Point((p - centre) / extent) : p; };
  auto at = [&](double u) { return place(curve.position(u)); };
  if (rescaled) lo = (lo - centre) / extent, hi = (hi - centre) / extent;
  const double size = std::max((hi - lo).head<2>().maxCoeff(), 1e-9);

  const Rgb ink = f.theme.foreground, tableColour = axisColour(0, f.theme), tickColour = axisColour(2, f.theme);
  Polyline line{{}, fade(ink, f.theme, 0.45), 3};
  for (int i = 0; i <= 600; ++i) line.points.push_back(at(i / 600.0));
  f.lines.push_back(std::move(line));
  f.legend.push_back({.text = "the curve, length " + detail::formatFixed(length, 4) + " by Gauss quadrature", .colour = fade(ink, f.theme, 0.45)});

  auto offEven = [&](const CurveSampling::Row& row) { return cs.offEqualArcLength(row); };
  // Ticks across the curve at a row's samples.
  const double tick = 0.03 * size;
  auto ticks = [&](const CurveSampling::Row& row, const Rgb& colour) {
    for (double u : row.parameters) {
      const Point p = at(u);
      const Point tangent = at(std::min(u + 1e-4, 1.0)) - at(std::max(u - 1e-4, 0.0));
      const Point across(-tangent.y(), tangent.x(), 0);
      if (across.norm() > 0) f.lines.push_back({{p - across.normalized() * tick, p + across.normalized() * tick}, colour, 3.5});
    }
  };
  auto glyphs = [&](const CurveSampling::Row& row, MarkerShape shape, const Rgb& fill, double diameter) {
    for (double u : row.parameters) f.glyphs.push_back({at(u), shape, fill, ink, diameter});
  };
  const CurveSampling::Row& even = rows[0];
  const CurveSampling::Row& table = rows[1];
  const CurveSampling::Row& gauss = rows[2];
  const CurveSampling::Row& easedRow = rows[3];
  const double step = length / double(n - 1);
  const std::string count = std::to_string(n) + " samples";
  if (!eased) {
    // The table's chords: the polygon whose length the table takes for the curve's.
    const int chords = scene.curve->tableIntervals;
    Polyline polygon{{}, tableColour, 2.5, 1, Dash::Dashed};
    for (int k = 0; k <= chords; ++k) polygon.points.push_back(at(double(k) / chords));
    f.lines.push_back(std::move(polygon));
    f.legend.push_back({.text = "the table's " + std::to_string(chords) + " chords, length " + detail::formatFixed(cs.table->totalLength(), 4), .colour = tableColour, .dash = Dash::Dashed});
    ticks(even, tickColour);
    glyphs(table, MarkerShape::Square, tableColour, 19);
    glyphs(gauss, MarkerShape::Circle, ink, 10);
    const double tableOff = offEven(table), gaussOff = offEven(gauss), evenOff = offEven(even);
    f.legend.push_back({.text = count + " evenly in u: off by up to " + detail::formatSmall(evenOff), .colour = tickColour});
    f.legend.push_back({.text = count + " by the table: off by up to " + detail::formatSmall(tableOff), .colour = tableColour, .dash = Dash::Solid, .shape = MarkerShape::Square});
    f.legend.push_back({.text = count + " by Gauss quadrature: off by up to " + detail::formatSmall(gaussOff), .colour = ink, .dash = Dash::Solid, .shape = MarkerShape::Circle});
    f.notes.push_back("Off = distance along the curve from equal steps of arc length (a step is " + detail::formatFixed(step, 4) + "): the table's samples miss by " +
                      detail::formatFixed(100 * tableOff / step, 0) + " % of a step, Gauss's by " + detail::formatSmall(gaussOff) + ".");
  } else {
    ticks(gauss, tickColour);
    glyphs(easedRow, MarkerShape::Circle, ink, 12);
    double shortest = HUGE_VAL, longest = 0;
    for (double s : easedRow.stepLengths) shortest = std::min(shortest, s), longest = std::max(longest, s);
    f.legend.push_back({.text = count + " at equal arc length (no easing)", .colour = tickColour});
    f.legend.push_back({.text = count + " at equal times, eased (" + scene.curve->easingName + ")", .colour = ink, .dash = Dash::Solid, .shape = MarkerShape::Circle});
    f.notes.push_back("Eased steps along the curve from " + detail::formatSmall(shortest) + " (at the ends) to " + detail::formatSmall(longest) + " (in the middle); equal arc length: " +
                      detail::formatFixed(step, 4) + " each.");
  }
  const Rgb nowColour = axisColour(1, f.theme);
  f.glyphs.push_back({at(nowParameter), MarkerShape::Diamond, nowColour, ink, 22});
  f.legend.push_back({.text = "position now", .colour = nowColour, .dash = Dash::Solid, .shape = MarkerShape::Diamond});
  f.legendBelow = true;
  f.notes.insert(f.notes.begin(), detail::formatNow(scene, now));
  if (rescaled) f.notes.push_back("Drawn at 1 : " + detail::formatFixed(extent, 3) + " (the curve's extent), about its centre.");
  if (scene.lightTrack) f.lightIntensity = sampled.lightTrack()->value(now);
  f.framing.direction = Point::UnitZ(), f.framing.viewUp = Point::UnitY(), f.framing.zoom = scene.camera.zoom;
  return f;
}

}  // namespace quatviz::viz
