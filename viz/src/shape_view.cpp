// The shape view: the aircraft's shape keys as given, at their times, and the shape blended vertex
// by vertex between them at evenly spaced times, turned by the scene's first method as it goes --
// shape and orientation keyframed together.
#include <algorithm>
#include <cmath>

#include "quatviz/shape.hpp"
#include "view_support.hpp"

namespace quatviz::viz {

namespace {

std::string interpolationName(Interpolation mode) {
  switch (mode) {
    case Interpolation::Step: return "held until the next key (step)";
    case Interpolation::Linear: return "blended linearly";
    case Interpolation::Cubic: return "blended by a Catmull-Rom cubic through the keys";
  }
  return "";
}

}  // namespace

Figure buildShapeFigure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  if (!scene.shape) throw InvalidInput("the shape view needs a \"shape\" in the scene");
  const Scene::ShapeKeys& shape = *scene.shape;
  Figure f;
  f.theme = options.theme;
  detail::addSceneText(f, scene, "shape and orientation keyframed");
  const auto [t0, t1] = timeRange(scene);
  const double now = std::clamp(options.time, t0, t1);
  const Method& method = sampled.paths().front().method;

  const double az = (scene.camera.azimuth + 35) * M_PI / 180, el = (scene.camera.elevation + 35) * M_PI / 180;
  const Point direction(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Point right = Point::UnitZ().cross(direction).normalized();
  const Point up = direction.cross(right).normalized();
  f.framing.direction = direction, f.framing.viewUp = up;
  const double spacing = 3.1;
  const Rgb accent = f.theme.ink, keyHull = fade(okabe_ito::orange, f.theme, 0.1), hull = okabe_ito::blue;

  // Row 0: the keys as given, unturned.
  const std::size_t keys = shape.shapes.size();
  std::string given = "Shape keys:";
  for (std::size_t k = 0; k < keys; ++k) {
    const Point at = right * (spacing * double(k));
    detail::addAircraftShape(f, aircraftVertices(shape.shapes[k]), Matrix3<double>::Identity(), at, keyHull, accent, 1);
    const AircraftShape& a = shape.shapes[k];
    f.labels.push_back({at - up * 1.45, "key " + std::to_string(k) + ", t = " + detail::formatFixed(shape.times[k], 2), f.theme.foreground, 20, 2, true});
    given += std::string(k ? ";" : "") + " " + std::to_string(k) + ": span ×" + detail::formatFixed(a.span, 2) + ", sweep " +
             detail::formatFixed(a.sweep, 0) + "°, fin ×" + detail::formatFixed(a.fin, 2);
  }
  // Row 1: blended and turned, at evenly spaced times; the current time first, drawn larger.
  const int columns = std::max<int>(5, int(keys));
  const Point row = -up * 4.3;
  const Matrix3<double> turnNow = detail::bodyTransform(sampled.at(0, now));
  detail::addAircraftShape(f, shape.track.value(now), turnNow, row, hull, accent, 1);
  f.labels.push_back({row - up * 1.45, "now, t = " + detail::formatFixed(now, 2), f.theme.foreground, 21, 3, true});
  for (int c = 1; c < columns; ++c) {
    const double t = t0 + (t1 - t0) * double(c - 1) / double(columns - 2);
    const Point at = row + right * (spacing * double(c));
    detail::addAircraftShape(f, shape.track.value(t), detail::bodyTransform(sampled.at(0, t)), at, fade(hull, f.theme, 0.35), fade(accent, f.theme, 0.35), 1);
    f.labels.push_back({at - up * 1.45, "t = " + detail::formatFixed(t, 2), f.theme.foreground, 19, 1, true});
  }
  f.notes.push_back(detail::formatNow(scene, now) + "; top: the shape keys as given; below: the shape " +
                    interpolationName(shape.track.timing().interpolation(0)) + ", vertex by vertex, turned by " + method.name());
  f.notes.push_back(given);
  f.legend.push_back({.text = "shape keys", .colour = keyHull, .dash = Dash::Solid});
  f.legend.push_back({.text = "blended shape, turned by " + method.name(), .colour = hull, .dash = Dash::Solid});
  f.legendBelow = true;
  return f;
}

}  // namespace quatviz::viz
