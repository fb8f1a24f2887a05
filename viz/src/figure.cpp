#include "quatviz/viz/figure.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>

namespace quatviz::viz {

std::pair<Point, Point> figureBounds(const Figure& figure) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Point lo = Point::Constant(inf), hi = Point::Constant(-inf);
  auto add = [&](const Point& p, double r) {
    lo = lo.cwiseMin(p - Point::Constant(r));
    hi = hi.cwiseMax(p + Point::Constant(r));
  };
  for (const auto& l : figure.lines)
    for (const auto& p : l.points) add(p, 0);
  for (const auto& m : figure.markers)
    for (const auto& p : m.centres) add(p, 0);
  for (const auto& g : figure.glyphs) add(g.position, 0);
  for (const auto& m : figure.meshes)
    for (const auto& p : m.vertices) add(p, 0);
  if (!(lo.x() <= hi.x())) return {Point::Constant(-1), Point::Constant(1)};
  return {lo, hi};
}

void highlightMethod(Figure& figure, const std::string& name) {
  const auto found = std::find(figure.methods.begin(), figure.methods.end(), name);
  if (found == figure.methods.end()) return;
  const int chosen = int(found - figure.methods.begin());
  // Faded, not hidden: the others stay as context for the one looked at.
  constexpr double kFade = 0.75;
  auto other = [&](int method) { return method >= 0 && method != chosen; };
  for (auto& line : figure.lines) {
    if (line.method == chosen) line.width *= 1.4;
    else if (other(line.method)) line.colour = fade(line.colour, figure.theme, kFade);
  }
  for (auto& mesh : figure.meshes) {
    if (other(mesh.method)) mesh.colour = fade(mesh.colour, figure.theme, kFade);
  }
  for (auto& glyph : figure.glyphs) {
    if (other(glyph.method)) glyph.fill = fade(glyph.fill, figure.theme, kFade), glyph.outline = fade(glyph.outline, figure.theme, kFade);
  }
  for (auto& entry : figure.legend) {
    if (other(entry.method)) entry.colour = fade(entry.colour, figure.theme, kFade);
  }
  for (auto& chart : figure.charts) {
    for (auto& series : chart.series) {
      if (series.method == chosen) series.width *= 1.4;
      else if (other(series.method)) series.colour = fade(series.colour, figure.theme, kFade);
    }
  }
}

const std::vector<double>& dashPattern(Dash dash) {
  // On and off lengths, in steps of the pattern unit.
  static const std::vector<double> solid{}, dashed{3, 2}, dotted{0.9, 1.5}, dashDot{3.2, 1.3, 0.9, 1.3};
  switch (dash) {
    case Dash::Solid: break;
    case Dash::Dashed: return dashed;
    case Dash::Dotted: return dotted;
    case Dash::DashDot: return dashDot;
  }
  return solid;
}

std::vector<std::vector<Point>> dashPieces(const std::vector<Point>& points, Dash dash, double unit) {
  const std::vector<double>& pattern = dashPattern(dash);
  if (pattern.empty() || !(unit > 0)) return points.size() >= 2 ? std::vector<std::vector<Point>>{points} : std::vector<std::vector<Point>>{};
  std::vector<std::vector<Point>> out;
  if (points.size() < 2) return out;
  std::size_t step = 0;
  double left = pattern[0] * unit;  // length left in the current dash or gap
  std::vector<Point> current{points[0]};
  for (std::size_t i = 1; i < points.size(); ++i) {
    Point a = points[i - 1];
    const Point b = points[i];
    double segment = (b - a).norm();
    // Cuts closer than this to a point's end would leave slivers of rounding error.
    while (segment > left + unit * 1e-9) {
      const Point cut = a + (b - a) * (left / segment);
      if (step % 2 == 0) {
        current.push_back(cut);
        out.push_back(std::move(current));
      }
      current = {cut};
      segment -= left;
      a = cut;
      step = (step + 1) % pattern.size();
      left = pattern[step] * unit;
    }
    left -= segment;
    if (step % 2 == 0) current.push_back(b);
  }
  if (step % 2 == 0 && current.size() >= 2) out.push_back(std::move(current));
  return out;
}

Framing framingFrom(double azimuth, double elevation, double zoom) {
  const double az = azimuth * M_PI / 180, el = elevation * M_PI / 180;
  // z is up; azimuth turns about it from the +x side, elevation lifts the eye.
  Framing f;
  f.direction = Point(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  f.viewUp = Point::UnitZ();
  f.zoom = zoom;
  return f;
}

std::vector<Point> corners(const std::pair<Point, Point>& box) {
  std::vector<Point> out;
  for (int corner = 0; corner < 8; ++corner) {
    out.push_back(Point((corner & 1) ? box.second.x() : box.first.x(), (corner & 2) ? box.second.y() : box.first.y(),
                        (corner & 4) ? box.second.z() : box.first.z()));
  }
  return out;
}

CameraSpec frameCamera(const std::vector<Point>& points, const Framing& framing, double aspect) {
  CameraSpec camera;
  camera.direction = framing.direction.normalized();
  camera.viewUp = framing.viewUp.normalized();
  // Tight fit: the points seen along the view direction, centred, with the margin around them.
  const Point right = camera.viewUp.cross(camera.direction).normalized();
  const Point up = camera.direction.cross(right).normalized();
  camera.viewUp = up;
  double loR = 1e300, hiR = -1e300, loU = 1e300, hiU = -1e300;
  for (const Point& p : points) {
    loR = std::min(loR, p.dot(right)), hiR = std::max(hiR, p.dot(right));
    loU = std::min(loU, p.dot(up)), hiU = std::max(hiU, p.dot(up));
  }
  if (!(loR <= hiR)) loR = hiR = loU = hiU = 0;
  Point centre = Point::Zero();
  for (const Point& p : points) centre += p / double(points.size());
  camera.focalPoint = centre + right * ((loR + hiR) / 2 - centre.dot(right)) + up * ((loU + hiU) / 2 - centre.dot(up));
  // Never narrower than a millionth of the scene's own scale: a fit of coinciding points shows
  // a neighbourhood of them, not their rounding.
  const double floor = std::max({framing.minimumHalfHeight, 1e-6 * (1 + camera.focalPoint.norm()), 1e-6});
  const double halfWidth = (hiR - loR) / 2, halfHeight = (hiU - loU) / 2;
  camera.halfHeight = std::max({halfHeight, halfWidth / aspect, floor}) * (1 + framing.margin) / std::max(framing.zoom, 1e-6);
  return camera;
}

}  // namespace quatviz::viz
