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
    for (const auto& p : m.centres) add(p, m.radius);
  for (const auto& m : figure.meshes)
    for (const auto& p : m.vertices) add(p, 0);
  for (const auto& l : figure.labels) add(l.position, 0);
  if (!(lo.x() <= hi.x())) return {Point::Constant(-1), Point::Constant(1)};
  return {lo, hi};
}

namespace {

/// Average advance of a sans-serif glyph, as a fraction of the font size.
constexpr double kGlyphWidth = 0.56;

double textWidth(const std::string& text, double size) {
  std::size_t glyphs = 0;
  for (unsigned char c : text) glyphs += (c & 0xC0) != 0x80;  // count UTF-8 code points
  return double(glyphs) * size * kGlyphWidth;
}

std::vector<std::string> wrap(const std::string& text, double size, double width) {
  std::vector<std::string> lines;
  std::string line, word;
  auto flushWord = [&] {
    if (word.empty()) return;
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && textWidth(candidate, size) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
    word.clear();
  };
  for (char c : text) {
    if (c == ' ' || c == '\n') flushWord();
    else word += c;
  }
  flushWord();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

Overlay layoutOverlay(const Figure& figure, int width, int height, double scale) {
  Overlay o;
  const double W = width, H = height, margin = 14 * scale;
  const Rgb& fg = figure.theme.foreground;
  const Rgb muted = fade(fg, figure.theme, 0.3);
  double top = margin;
  if (!figure.title.empty()) {
    const double size = 19 * scale;
    top += size;
    o.texts.push_back({margin, top, figure.title, size, fg, true});
    top += 0.45 * size;
  }
  for (const auto& note : figure.notes) {
    const double size = 12.5 * scale;
    for (const auto& line : wrap(note, size, W - 2 * margin)) {
      top += size * 1.25;
      o.texts.push_back({margin, top, line, size, muted});
    }
  }
  top += 0.5 * margin;
  double bottom = H - margin;
  if (!figure.caption.empty()) {
    const double size = 13.5 * scale;
    const auto lines = wrap(figure.caption, size, W - 2 * margin);
    double y = bottom - size * 1.3 * double(lines.size() - 1);
    for (const auto& line : lines) {
      o.texts.push_back({margin, y, line, size, fg});
      y += size * 1.3;
    }
    bottom -= size * 1.3 * double(lines.size()) + 0.3 * margin;
  }

  // Legend at the top right, a swatch and a name per entry; the colour bar below it.
  double right = W - margin;
  if (!figure.legend.empty() || figure.colourBar) {
    const double size = 13 * scale, swatch = 30 * scale, gap = 8 * scale;
    double textW = 0;
    for (const auto& e : figure.legend) textW = std::max(textW, textWidth(e.text, size));
    if (figure.colourBar) textW = std::max(textW, textWidth(figure.colourBar->title, 12 * scale) - swatch - gap);
    const double columnW = swatch + gap + textW;
    const double x0 = W - margin - columnW;
    double y = top + size;
    for (const auto& e : figure.legend) {
      o.lines.push_back({{{{x0, y - 0.35 * size}}, {{x0 + swatch, y - 0.35 * size}}}, e.colour, 3 * scale, e.dashed, e.opacity});
      o.texts.push_back({x0 + swatch + gap, y, e.text, size, fg});
      y += size * 1.45;
    }
    if (figure.colourBar) {
      const double barSize = 12 * scale;
      y += barSize;
      o.texts.push_back({x0, y, figure.colourBar->title, barSize, fg});
      const double barTop = y + 0.6 * barSize;
      const double barH = std::clamp(bottom - barTop - barSize, 40 * scale, 180 * scale);
      o.gradient = Rect{x0, barTop, 16 * scale, barH};
      for (int k = 0; k <= 4; ++k) {
        const double fraction = k / 4.0;
        const double value = figure.colourBar->minimum + (figure.colourBar->maximum - figure.colourBar->minimum) * fraction;
        const double ty = barTop + barH * (1 - fraction);
        o.lines.push_back({{{{x0 + 16 * scale, ty}}, {{x0 + 21 * scale, ty}}}, fg, 1 * scale});
        const int decimals = figure.colourBar->maximum < 1 ? 3 : figure.colourBar->maximum < 10 ? 2 : 1;
        char text[32];
        std::snprintf(text, sizeof text, "%.*f", decimals, value);
        o.texts.push_back({x0 + 25 * scale, ty + 0.35 * barSize, text, barSize, fg});
      }
    }
    right = x0 - margin;
  }
  o.plot = Rect{margin, top, std::max(right - margin, 10.0), std::max(bottom - top, 10.0)};
  return o;
}

std::vector<std::vector<Point>> dashPieces(const std::vector<Point>& points, double dash) {
  std::vector<std::vector<Point>> out;
  if (points.size() < 2 || !(dash > 0)) return out;
  bool on = true;
  double left = dash;  // length left in the current dash or gap
  std::vector<Point> current{points[0]};
  for (std::size_t i = 1; i < points.size(); ++i) {
    Point a = points[i - 1];
    const Point b = points[i];
    double segment = (b - a).norm();
    // Cuts closer than this to a point's end would leave slivers of rounding error.
    while (segment > left + dash * 1e-9) {
      const Point cut = a + (b - a) * (left / segment);
      if (on) {
        current.push_back(cut);
        out.push_back(std::move(current));
      }
      current = {cut};
      on = !on;
      segment -= left;
      a = cut;
      left = dash;
    }
    left -= segment;
    if (on) current.push_back(b);
  }
  if (on && current.size() >= 2) out.push_back(std::move(current));
  return out;
}

CameraSpec frameBounds(const std::pair<Point, Point>& bounds, double azimuth, double elevation, double zoom,
                       bool parallel, double aspect) {
  const double az = azimuth * M_PI / 180, el = elevation * M_PI / 180;
  // z is up; azimuth turns about it from the +x side, elevation lifts the eye.
  const Point direction(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  CameraSpec camera = frameBoundsAlong(bounds, direction, Point::UnitZ(), zoom, aspect);
  camera.parallel = parallel;
  return camera;
}

CameraSpec frameBoundsAlong(const std::pair<Point, Point>& bounds, const Point& direction, const Point& viewUp, double zoom,
                            double aspect) {
  CameraSpec camera;
  camera.direction = direction.normalized();
  camera.viewUp = viewUp.normalized();
  camera.parallel = true;
  // Tight fit: the box's corners seen along the view direction, centred, with a 6 % margin.
  const Point right = camera.viewUp.cross(camera.direction).normalized();
  const Point up = camera.direction.cross(right).normalized();
  double loR = 1e300, hiR = -1e300, loU = 1e300, hiU = -1e300;
  for (int corner = 0; corner < 8; ++corner) {
    const Point p((corner & 1) ? bounds.second.x() : bounds.first.x(), (corner & 2) ? bounds.second.y() : bounds.first.y(),
                  (corner & 4) ? bounds.second.z() : bounds.first.z());
    loR = std::min(loR, p.dot(right)), hiR = std::max(hiR, p.dot(right));
    loU = std::min(loU, p.dot(up)), hiU = std::max(hiU, p.dot(up));
  }
  const Point centre = (bounds.first + bounds.second) / 2;
  camera.focalPoint = centre + right * ((loR + hiR) / 2 - centre.dot(right)) + up * ((loU + hiU) / 2 - centre.dot(up));
  const double halfWidth = std::max((hiR - loR) / 2, 1e-6), halfHeight = std::max((hiU - loU) / 2, 1e-6);
  camera.halfHeight = std::max(halfHeight, halfWidth / aspect) * 1.06 / zoom;
  return camera;
}

}  // namespace quatviz::viz
