// The body view: an aircraft-like body per method, now and as a strip of ghosts, with the tips
// of its body axes traced on a unit sphere.
#include <algorithm>
#include <cmath>

#include "quatviz/conversions.hpp"
#include "quatviz/shape.hpp"
#include "view_support.hpp"

namespace quatviz::viz {

namespace detail {

void addAircraftShape(Figure& f, const Eigen::Matrix<double, 3, Eigen::Dynamic>& vertices, const Matrix3<double>& m, const Point& at,
                      const Rgb& hull, const Rgb& accent, double opacity) {
  // Fuselage, wings and tailplane in the hull colour; the nose, the fin (on top only) and the
  // left wing tip in the accent colour, so no two orientations look alike.
  Mesh body{{}, {}, hull, opacity}, marks{{}, {}, accent, opacity};
  const long hullVertices = 24;
  for (long i = 0; i < vertices.cols(); ++i) (i < hullVertices ? body : marks).vertices.push_back(at + m * vertices.col(i));
  const auto& triangles = aircraftTriangles();
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    if (k < kAircraftHullTriangles) {
      body.triangles.push_back(triangles[k]);
    } else {
      const auto& t = triangles[k];
      marks.triangles.push_back({t[0] - int(hullVertices), t[1] - int(hullVertices), t[2] - int(hullVertices)});
    }
  }
  f.meshes.push_back(std::move(body));
  f.meshes.push_back(std::move(marks));
}

void addAircraft(Figure& f, const Matrix3<double>& m, const Point& at, const Rgb& hull, const Rgb& accent, double opacity,
                 double size) {
  static const Eigen::Matrix<double, 3, Eigen::Dynamic> standard = aircraftVertices({});
  addAircraftShape(f, standard, m * size, at, hull, accent, opacity);
}

void addTriad(Figure& f, const Matrix3<double>& m, const Point& at, double length, double width, double opacity) {
  for (int a = 0; a < 3; ++a) {
    f.lines.push_back({{at, at + m.col(a) * length}, axisColour(a, f.theme), width, opacity});
  }
}

Matrix3<double> bodyTransform(const SceneSample& s) {
  if (s.matrix) return *s.matrix;
  // q v q* for a quaternion of any norm: the rotation scaled by |q|^2 (raw lerp shrinks the body).
  const double n2 = s.q.coeffs().squaredNorm();
  return matrixFromQuaternion(s.q.normalized()) * n2;
}

}  // namespace detail

Figure buildBodyFigure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  Figure f;
  f.theme = options.theme;
  detail::addSceneText(f, scene, "the body");
  const auto [t0, t1] = timeRange(scene);
  const double now = std::clamp(options.time, t0, t1);
  const int ghosts = std::max(2, options.ghosts);

  // Rows and columns are laid out in the screen plane of an oblique camera, so every body is
  // seen from the same direction.
  const double az = (scene.camera.azimuth + 30) * M_PI / 180, el = (scene.camera.elevation + 20) * M_PI / 180;
  const Point direction(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Point right = Point::UnitZ().cross(direction).normalized();
  const Point up = direction.cross(right).normalized();
  const double spacing = 2.7, rowSpacing = 2.5;
  auto cell = [&](int row, int column) { return right * (column * spacing) - up * (row * rowSpacing); };

  const std::vector<double> ghostTimes = sampled.keyTimes().uniformTimes(ghosts - 1);
  constexpr int kTraceSteps = 160;

  const Rgb accent = f.theme.ink;
  std::vector<Method> methods;
  for (const auto& p : sampled.paths()) methods.push_back(p.method), f.methods.push_back(p.method.name());
  const std::vector<MethodStyle> styles = methodStyles(methods, f.theme);
  int row = 0;
  for (std::size_t index = 0; index < sampled.paths().size(); ++index) {
    const Method& method = sampled.paths()[index].method;
    const Rgb colour = styles[index].colour;
    const std::size_t firstMesh = f.meshes.size();
    auto hullAt = [&](double t) { return scene.colourTrack ? [&] { const auto c = scene.colourTrack->value(t); return Rgb{c.x(), c.y(), c.z()}; }() : colour; };
    // Now, in full.
    const SceneSample current = sampled.at(index, now);
    const Matrix3<double> m = detail::bodyTransform(current);
    detail::addAircraft(f, m, cell(row, 0), hullAt(now), accent, 1, 1);
    detail::addTriad(f, m, cell(row, 0), 1.25, 2, 1);
    f.samples.push_back({cell(row, 0), int(index), now});
    f.labels.push_back({cell(row, 0) - right * 3.3 + up * 0.25, method.name(), colour, 23, 3, true});
    if (current.matrix) {
      f.labels.push_back({cell(row, 0) - right * 3.3 - up * 0.45, "det M = " + detail::formatFixed(current.matrix->determinant(), 3),
                          f.theme.foreground, 19, 2, true});
    } else if (std::abs(current.q.coeffs().squaredNorm() - 1) > 1e-9) {
      f.labels.push_back({cell(row, 0) - right * 3.3 - up * 0.45, "‖q‖² = " + detail::formatFixed(current.q.coeffs().squaredNorm(), 3),
                          f.theme.foreground, 19, 2, true});
    }
    // The strip of ghosts at evenly spaced times.
    const auto& strip = sampled.uniformSamples(index, ghosts - 1);
    for (int k = 0; k < ghosts; ++k) {
      const Matrix3<double> g = detail::bodyTransform(strip[static_cast<std::size_t>(k)]);
      const Point at = cell(row, k + 1) + right * 0.4;
      detail::addAircraft(f, g, at, fade(hullAt(ghostTimes[static_cast<std::size_t>(k)]), f.theme, 0.3), fade(accent, f.theme, 0.3), 1, 0.8);
      f.samples.push_back({at, int(index), ghostTimes[static_cast<std::size_t>(k)]});
      if (row == 0) f.labels.push_back({at + up * 1.3, "t = " + detail::formatFixed(ghostTimes[static_cast<std::size_t>(k)], 2), f.theme.foreground, 19, 1, true});
    }
    // The tips of the body axes over the whole motion, on a unit sphere.
    const Point centre = cell(row, ghosts + 1) + right * 0.8;
    for (const auto& [a, b] : {std::pair<Point, Point>{Point::UnitX(), Point::UnitY()}, {Point::UnitY(), Point::UnitZ()}, {Point::UnitZ(), Point::UnitX()}}) {
      f.lines.push_back({detail::circle(centre, a, b, 1.0, 72), f.theme.faint, 1, 1});
    }
    const auto& trace = sampled.uniformSamples(index, kTraceSteps);
    for (int a = 0; a < 3; ++a) {
      Polyline tips{{}, axisColour(a, f.theme), 2.5, 1};
      for (const auto& s : trace) tips.points.push_back(centre + detail::bodyTransform(s).col(a));
      f.lines.push_back(std::move(tips));
    }
    Markers tipsNow{{}, {}, 11};
    for (int a = 0; a < 3; ++a) tipsNow.centres.push_back(centre + m.col(a)), tipsNow.colours.push_back(axisColour(a, f.theme));
    f.markers.push_back(std::move(tipsNow));
    // The row's bodies are the method's: a highlight of another method fades them.
    for (std::size_t i = firstMesh; i < f.meshes.size(); ++i) f.meshes[i].method = int(index);
    if (row == 0) {
      f.labels.push_back({cell(row, 0) + up * 1.3, "now", f.theme.foreground, 19, 1, true});
      f.labels.push_back({centre + up * 1.3, "axis tips", f.theme.foreground, 19, 1, true});
    }
    ++row;
  }
  f.notes.push_back("Body axes: x to the nose (wine), y to the left wing (green), z up the fin (indigo).");
  if (scene.lightTrack) f.lightIntensity = scene.lightTrack->value(now);
  f.notes.push_back(detail::formatNow(scene, now) + "; the strip shows " + std::to_string(ghosts) + " evenly spaced times" +
                    (scene.lightTrack ? "; light intensity " + detail::formatFixed(f.lightIntensity, 2) : std::string()));
  const double zoom = detail::zoomAt(scene, now);
  // Room on the left for the row labels, which are centred on their anchors.
  auto bounds = figureBounds(f);
  for (int r : {0, row - 1}) {
    const Point edge = cell(r, 0) - right * 3.9;
    bounds.first = bounds.first.cwiseMin(edge), bounds.second = bounds.second.cwiseMax(edge);
  }
  f.framing.direction = direction, f.framing.viewUp = up, f.framing.fit = corners(bounds), f.framing.zoom = zoom;
  return f;
}

}  // namespace quatviz::viz
