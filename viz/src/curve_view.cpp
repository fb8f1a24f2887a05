// The curve view: one position curve sampled four ways, one row each -- evenly in u, evenly in
// arc length by the forward-differencing table, evenly in arc length by Gauss quadrature with
// Newton-bisection, and with the scene's ease-in/ease-out on arc length.
#include <algorithm>
#include <cmath>

#include "quatviz/arc_length.hpp"
#include "view_support.hpp"

namespace quatviz::viz {

Figure buildCurveFigure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  if (!scene.curve) throw InvalidInput("the curve view needs a \"curve\" in the scene");
  Figure f;
  f.theme = options.theme;
  detail::addSceneText(f, scene, "arc length and easing on a curve");
  const auto [t0, t1] = timeRange(scene);
  const double now = std::clamp(options.time, t0, t1);
  const double fraction = t1 > t0 ? (now - t0) / (t1 - t0) : 0;
  const CurveSampling& cs = sampled.curveSampling();
  const PositionCurve<double>& curve = cs.curve;
  const double length = cs.length;
  const int n = scene.curve->samples;
  const auto& rows = cs.rows;
  const double nowParameter = cs.easedParameter(fraction);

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
  auto at = [&](double u) { return rescaled ? Point((curve.position(u) - centre) / extent) : curve.position(u); };
  if (rescaled) lo = (lo - centre) / extent, hi = (hi - centre) / extent;
  const double size = std::max((hi - lo).head<2>().maxCoeff(), 1e-9);
  const double rowHeight = (hi.y() - lo.y()) + 0.35 * size;
  // Each row its own colour, its samples as ticks across the curve: where they crowd, the
  // samples are close in arc length.
  const Rgb rowColours[] = {okabe_ito::vermillion, okabe_ito::orange, okabe_ito::blue, okabe_ito::bluishGreen, okabe_ito::reddishPurple};
  const double tick = 0.035 * size;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Point offset(0, -double(r) * rowHeight, 0);
    const Rgb colour = rowColours[r % std::size(rowColours)];
    Polyline line{{}, fade(f.theme.faint, f.theme, 0.2), 2.5};
    for (int i = 0; i <= 300; ++i) line.points.push_back(offset + at(i / 300.0));
    f.lines.push_back(std::move(line));
    Markers dots{{}, {}, 9};
    for (int i = 0; i < n; ++i) {
      const double u = rows[r].parameters[static_cast<std::size_t>(i)];
      const Point p = offset + at(u);
      const Point tangent = at(std::min(u + 1e-4, 1.0)) - at(std::max(u - 1e-4, 0.0));
      Point across(-tangent.y(), tangent.x(), 0);
      if (across.norm() > 0) f.lines.push_back({{p - across.normalized() * tick, p + across.normalized() * tick}, colour, 3});
      dots.centres.push_back(p);
      dots.colours.push_back(colour);
    }
    f.markers.push_back(std::move(dots));
    f.labels.push_back({offset + Point(0.5 * (lo.x() + hi.x()), hi.y() + 0.12 * size, 0), rows[r].name, colour, 21, 2, true});
    if (r + 1 == rows.size()) {
      f.glyphs.push_back({offset + at(nowParameter), MarkerShape::Circle, okabe_ito::vermillion, f.theme.foreground, 18});
      f.legend.push_back({.text = "eased position now", .colour = okabe_ito::vermillion, .dash = Dash::Solid, .shape = MarkerShape::Circle});
    }
  }
  f.notes.push_back(detail::formatNow(scene, now) + "; " + std::to_string(n) + " samples a row, each a tick across the curve; length " +
                    detail::formatFixed(length, 4) + " (table: " + detail::formatFixed(cs.table->totalLength(), 4) + ")");
  if (rescaled) f.notes.push_back("Drawn at 1 : " + detail::formatFixed(extent, 3) + " (the curve's extent), about its centre.");
  if (scene.lightTrack) f.lightIntensity = scene.lightTrack->value(now);
  f.framing.direction = Point::UnitZ(), f.framing.viewUp = Point::UnitY(), f.framing.zoom = scene.camera.zoom;
  return f;
}

}  // namespace quatviz::viz
