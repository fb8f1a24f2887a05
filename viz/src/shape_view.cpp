// The shape view: the aircraft's shape keys as given, the shape blended vertex by vertex at the
// keys, between them and now -- unturned, seen alike, so the shapes compare -- and the same blend
// turned by the scene's first method: shape and orientation keyframed together. The columns are
// times, so a key stands over the blend at its time.
#include <algorithm>
#include <cmath>

#include "quatviz/app/caption.hpp"
#include "quatviz/shape.hpp"
#include "quatviz/viz/layout.hpp"
#include "view_support.hpp"

namespace quatviz::viz {

namespace {

constexpr double kHeaderSize = 18, kReadoutSize = 18, kRowLabelSize = 22, kLine = 1.4;

std::string interpolationName(Interpolation mode) {
  switch (mode) {
    case Interpolation::Step: return "held until the next key (step)";
    case Interpolation::Linear: return "blended linearly";
    case Interpolation::Cubic: return "blended by a Catmull-Rom cubic through the keys";
  }
  return "";
}

using Vertices = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// The span, sweep and fin a set of aircraft vertices has, measured as aircraftVertices builds
/// them: the wing box's tips (vertices 8-15) at y = ±0.95 span, moved back by tan(sweep) |y|; the
/// fin box (32-39) rising 0.52 fin above z = 0.02.
std::string measuredShape(const Vertices& v) {
  double tipY = 0, tipX = 0, finTop = 0;
  int tips = 0;
  for (long i = 8; i < 16; ++i) {
    if (v(1, i) > 0) tipY += v(1, i), tipX += v(0, i), ++tips;
  }
  for (long i = 32; i < 40; ++i) finTop = std::max(finTop, v(2, i));
  tipY /= std::max(tips, 1), tipX /= std::max(tips, 1);
  const double span = tipY / 0.95, sweep = std::atan2(0.1 - tipX, tipY) * 180 / M_PI, fin = (finTop - 0.02) / 0.52;
  return "span ×" + detail::formatFixed(span, 2) + "\nsweep " + detail::formatSigned(sweep, 0) + "°\nfin ×" + detail::formatFixed(fin, 2);
}

}  // namespace

Figure buildShapeFigure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  if (!scene.shape) throw InvalidInput("the shape view needs a \"shape\" in the scene");
  const Scene::ShapeKeys& shape = *scene.shape;
  Figure f;
  f.theme = options.theme;
  detail::addSceneText(f, sampled, ViewKind::Shape, "shape and orientation keyframed");
  const auto [t0, t1] = timeRange(scene);
  const double span = std::max(t1 - t0, 1e-12);
  const double now = std::clamp(options.time, t0, t1);
  const Method& method = sampled.paths().front().method;
  f.notes.push_back("Top: the shape keys as given; middle: the shape " + interpolationName(shape.interpolation) +
                    ", vertex by vertex, all seen alike; bottom: the same shape turned by " + method.name() + ".");

  // The columns: the keys, halfway between them and now.
  std::vector<double> times;
  auto add = [&](double t) {
    if (std::none_of(times.begin(), times.end(), [&](double o) { return std::abs(o - t) < 0.03 * span; })) times.push_back(t);
  };
  for (double t : shape.times) add(t);
  add(now);
  for (std::size_t k = 0; k + 1 < shape.times.size(); ++k) add((shape.times[k] + shape.times[k + 1]) / 2);
  std::sort(times.begin(), times.end());

  const double az = (scene.camera.azimuth + 35) * M_PI / 180, el = (scene.camera.elevation + 35) * M_PI / 180;
  const Point direction(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Point right = Point::UnitZ().cross(direction).normalized();
  const Point up = direction.cross(right).normalized();
  f.framing.direction = direction, f.framing.viewUp = up;

  // How far the drawings reach from their centres, across and up and down.
  double side = 0, above = 0, below = 0;
  auto reach = [&](const Vertices& v, const Matrix3<double>& m) {
    Point centre = Point::Zero();
    for (long i = 0; i < v.cols(); ++i) {
      const Point p = m * v.col(i);
      side = std::max(side, std::abs(p.dot(right))), above = std::max(above, p.dot(up)), below = std::max(below, -p.dot(up));
    }
    return centre;
  };
  for (double t : times) {
    reach(sampled.shapeTrack()->value(t), Matrix3<double>::Identity());
    reach(sampled.shapeTrack()->value(t), detail::bodyTransform(sampled.at(0, t)));
  }
  for (const auto& s : shape.shapes) reach(aircraftVertices(s), Matrix3<double>::Identity());
  const double gap = 0.03 * (above + below);

  // The grid: a label column, a header band, three rows of cells sized to the page.
  const std::vector<std::string> rowNames = {"shape keys", "blended", "blended,", "turned by", method.name()};
  const auto area = detail::pagePlotArea(f, options.aspect);
  double labelPixels = 0;
  for (const auto& n : rowNames) labelPixels = std::max(labelPixels, textWidth(n, kRowLabelSize));
  labelPixels += 28;
  const double headerPixels = 2 * kHeaderSize * kLine + 14, readoutPixels = 10 + 3 * kReadoutSize * kLine + 2;
  const double textPixels = std::max(textWidth("sweep −00°", kReadoutSize), textWidth("now, key 0", kHeaderSize)) + 18;
  const int rows = 3, columns = int(times.size());
  const double bodyHeight = above + below + 2 * gap, bodyWidth = 2 * (side + gap);
  // The bottom row says nothing under its bodies (its name says what turns them).
  const double scale = std::max(std::min((0.95 * area.second - headerPixels - (rows - 1) * readoutPixels) / (rows * bodyHeight),
                                         (0.96 * area.first - labelPixels) / (columns * bodyWidth)),
                                1e-6);
  const double cellWidth = std::max({bodyWidth, (0.96 * area.first - labelPixels) / (columns * scale), textPixels / scale});
  const double cellHeight = bodyHeight + readoutPixels / scale, labelWidth = labelPixels / scale, headerHeight = headerPixels / scale;
  auto centre = [&](int row, int column) {
    return right * (labelWidth + (column + 0.5) * cellWidth) - up * (headerHeight + row * cellHeight + above + gap);
  };
  auto readout = [&](int row, int column, const std::string& text) {
    std::size_t start = 0;
    for (int n = 0;; ++n) {
      const std::size_t end = text.find('\n', start);
      const double offset = below + gap + (10 + (n + 0.5) * kReadoutSize * kLine) / scale;
      f.labels.push_back({centre(row, column) - up * offset, text.substr(start, end - start), f.theme.foreground, kReadoutSize, 2, true});
      if (end == std::string::npos) break;
      start = end + 1;
    }
  };
  for (int r = 0; r < rows; ++r) {
    const auto& names = r < 2 ? std::vector<std::string>{rowNames[static_cast<std::size_t>(r)]} : std::vector<std::string>{rowNames[2], rowNames[3], rowNames[4]};
    const Point middle = centre(r, 0).dot(up) * up + right * (labelWidth / 2);
    for (std::size_t n = 0; n < names.size(); ++n) {
      const double offset = (0.5 * double(names.size() - 1) - double(n)) * kRowLabelSize * kLine / scale;
      f.labels.push_back({middle + up * offset, names[n], f.theme.foreground, kRowLabelSize, 5, true});
    }
  }
  for (std::size_t c = 0; c < times.size(); ++c) {
    std::string role;
    if (std::abs(times[c] - now) < 0.03 * span) role = "now";
    for (std::size_t k = 0; k < shape.times.size(); ++k) {
      if (std::abs(times[c] - shape.times[k]) < 0.03 * span) role += (role.empty() ? "" : ", ") + std::string("key ") + std::to_string(k);
    }
    const Point top = right * (labelWidth + (double(c) + 0.5) * cellWidth);
    const std::vector<std::string> lines = role.empty() ? std::vector<std::string>{"t = " + detail::formatFixed(times[c], 2)}
                                                        : std::vector<std::string>{"t = " + detail::formatFixed(times[c], 2), role};
    for (std::size_t n = 0; n < lines.size(); ++n) {
      const double y = -headerHeight + (double(lines.size() - 1 - n) + 0.5) * kHeaderSize * kLine / scale + 2 / scale;
      f.labels.push_back({top + up * y, lines[n], n == 0 ? f.theme.foreground : fade(f.theme.foreground, f.theme, 0.2), kHeaderSize, 4, true});
    }
  }

  // Keys and blends in greys (colours belong to methods), the turned blend in the method's colour.
  const Rgb accent = f.theme.ink, keyHull = fade(f.theme.foreground, f.theme, 0.55), blendHull = fade(f.theme.foreground, f.theme, 0.4);
  const Rgb hull = methodColour(method, f.theme);
  auto column = [&](double t) {
    return int(std::min_element(times.begin(), times.end(), [&](double a, double b) { return std::abs(a - t) < std::abs(b - t); }) - times.begin());
  };
  // Row 0: the keys as given, unturned, each over its time.
  for (std::size_t k = 0; k < shape.shapes.size(); ++k) {
    const int c = column(shape.times[k]);
    detail::addAircraftShape(f, aircraftVertices(shape.shapes[k]), Matrix3<double>::Identity(), centre(0, c), keyHull, accent, 1);
    const AircraftShape& a = shape.shapes[k];
    readout(0, c, "span ×" + detail::formatFixed(a.span, 2) + "\nsweep " + detail::formatSigned(a.sweep, 0) + "°\nfin ×" + detail::formatFixed(a.fin, 2));
  }
  // Row 2, now first: the blend turned by the method.
  const int nowColumn = column(now);
  std::vector<int> order = {nowColumn};
  for (int c = 0; c < columns; ++c) {
    if (c != nowColumn) order.push_back(c);
  }
  for (int c : order) {
    const double t = times[static_cast<std::size_t>(c)];
    detail::addAircraftShape(f, sampled.shapeTrack()->value(t), detail::bodyTransform(sampled.at(0, t)), centre(2, c), hull, accent, 1);
    f.samples.push_back({centre(2, c), 0, t});
  }
  // Row 1: the blend, unturned.
  for (int c = 0; c < columns; ++c) {
    const Vertices v = sampled.shapeTrack()->value(times[static_cast<std::size_t>(c)]);
    detail::addAircraftShape(f, v, Matrix3<double>::Identity(), centre(1, c), blendHull, accent, 1);
    readout(1, c, measuredShape(v));
  }
  f.methods.push_back(method.name());
  const Point corner = right * (labelWidth + columns * cellWidth) - up * (headerHeight + rows * cellHeight - readoutPixels / scale);
  f.framing.fit = {Point::Zero(), corner, right * corner.dot(right), up * corner.dot(up)};
  f.framing.margin = 0.005;
  return f;
}

}  // namespace quatviz::viz
