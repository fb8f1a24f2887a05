// The gimbal view: three nested rings, outer to inner turning by the first, second and third
// angle of an Euler triad, with the body inside. At gimbal lock two rings lie in one plane.
// Side by side: one gimbal per Euler/fixed method of the scene, or before / at / after the lock.
#include <algorithm>
#include <cmath>

#include "quatviz/conversions.hpp"
#include "view_support.hpp"

namespace quatviz::viz {

namespace {

/// The triad a gimbal turns by at time t: interpolated by the scene's own Euler/fixed method when
/// it has this one, otherwise read off the slerp orientation.
EulerAngles<double> triadAt(const SampledScene& sampled, const Method& method, double t, bool* interpolated) {
  const Scene& scene = sampled.scene();
  const AngleConvention convention = method.kind == MethodKind::Fixed ? AngleConvention::Fixed : AngleConvention::Euler;
  *interpolated = std::find(scene.methods.begin(), scene.methods.end(), method) != scene.methods.end();
  if (*interpolated) return *sampled.track(method).sample(t).euler;
  return eulerFromQuaternion(sampled.track(Method{MethodKind::Slerp}).value(t), convention, method.order);
}

/// Lock within half a degree is what a student sees as aligned.
bool locked(const EulerAngles<double>& triad) {
  const EulerAngles<double> euler = asEulerConvention(triad);
  return isGimbalLock(euler.order, euler.angles[1], std::sin(0.5 * M_PI / 180));
}

constexpr const char* kAxisNames[3] = {"X", "Y", "Z"};
constexpr Dash kRingDashes[3] = {Dash::Solid, Dash::Dashed, Dash::DashDot};

/// One gimbal at `centre`, its rings named with their angles when `named`.
void addGimbal(Figure& f, const EulerAngles<double>& triad, const Point& centre, const std::string& caption, bool named) {
  // A fixed triad ABC (a, b, c) is the Euler triad CBA (c, b, a): the outer ring turns last-named.
  const EulerAngles<double> euler = asEulerConvention(triad);
  const AxisOrder& order = euler.order;
  Matrix3<double> frames[3];
  Matrix3<double> g = Matrix3<double>::Identity();
  for (int k = 0; k < 3; ++k) {
    g = g * axisRotation(order[k], euler.angles[k]);
    frames[k] = g;
  }
  const double radii[3] = {2.2, 1.8, 1.4};
  const char* names[3] = {"outer", "middle", "inner"};
  const int axisIndex[3] = {static_cast<int>(order[0]), static_cast<int>(order[1]), static_cast<int>(order[2])};
  const bool isLocked = locked(triad);
  for (int k = 0; k < 3; ++k) {
    // Ring k turns about axis k and carries the pivots of ring k+1: its plane holds both axes.
    // The inner ring holds the body; its plane takes the axis that is neither its own nor the middle one.
    const int own = axisIndex[k];
    const int other = k < 2 ? axisIndex[k + 1] : 3 - own - axisIndex[1];
    const Point a = Point::Unit(own), b = Point::Unit(other);
    // A ring in the colour of the axis it turns about (x, y, z as the body axes and i, j, k on
    // S³): no method's colour; its place (outer, middle, inner) is told by its pivot's pattern.
    const Rgb colour = axisColour(own, f.theme);
    Mesh ring = detail::ring(frames[k], a, b, radii[k], 0.07, colour);
    for (auto& v : ring.vertices) v += centre;
    f.meshes.push_back(std::move(ring));
    // The pivot axis (fixed in the parent, so also in this ring); at the lock the outer and the
    // inner one are drawn heavy: they lie on one line.
    const Point pivot = frames[k] * a;
    const bool aligned = isLocked && k != 1;
    f.lines.push_back({{centre - pivot * (radii[k] + 0.35), centre + pivot * (radii[k] + 0.35)}, colour, aligned ? 4.5 : 2.5, 1,
                       kRingDashes[k]});
    if (named) {
      const std::string angle = detail::formatSigned(euler.angles[k].degrees(), 1);
      // Beyond the outer ring, where no ring runs under the text; coloured like its ring.
      f.labels.push_back({centre + pivot * (radii[0] + 0.75), std::string(names[k]) + " " + kAxisNames[axisIndex[k]] + " " + angle + "°",
                          colour, 20, 2});
    }
  }
  // The body in a neutral grey: the rings' colours are the axes', and the body is no method's.
  detail::addAircraft(f, frames[2], centre, fade(f.theme.foreground, f.theme, 0.45), f.theme.ink, 1, 0.75);
  f.labels.push_back({centre + Point(0, 0, -2.75), caption + (isLocked ? ": locked" : ""), f.theme.foreground, 22, 3, true});
}

}  // namespace

Figure buildGimbalFigure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  Figure f;
  f.theme = options.theme;
  const auto [t0, t1] = timeRange(scene);
  const double now = std::clamp(options.time, t0, t1);

  std::vector<Method> triads;
  for (const auto& m : scene.methods) {
    if ((m.kind == MethodKind::Euler || m.kind == MethodKind::Fixed) && triads.size() < 3) triads.push_back(m);
  }
  const Method main = gimbalMethod(scene);
  if (triads.empty() || std::find(triads.begin(), triads.end(), main) == triads.end()) triads.insert(triads.begin(), main);
  if (triads.size() > 3) triads.resize(3);

  // The gimbals' places: side by side, seen by the one camera. The column runs along the screen's
  // right.
  f.framing = framingFrom(scene.camera.azimuth + 35, scene.camera.elevation + 20, scene.camera.zoom);
  const Point right = Point::UnitZ().cross(f.framing.direction).normalized();
  auto place = [&](std::size_t i) { return right * (7.2 * double(i)); };

  bool interpolated = false;
  bool anyLocked = false;
  // The time of the main triad's lock, if it passes through one.
  std::optional<double> lockTime;
  {
    constexpr int probes = 400;
    double best = 1e300;
    for (int i = 0; i <= probes; ++i) {
      const double t = t0 + (t1 - t0) * i / probes;
      const EulerAngles<double> e = asEulerConvention(triadAt(sampled, main, t, &interpolated));
      const bool proper = e.order[0] == e.order[2];
      const double distance = proper ? std::abs(std::sin(e.angles[1].radians())) : std::abs(std::cos(e.angles[1].radians()));
      if (distance < best) best = distance, lockTime = t;
    }
    if (best > std::sin(0.5 * M_PI / 180)) lockTime.reset();
  }
  if (lockTime) {
    // Before, at and after the lock.
    detail::addSceneText(f, sampled, ViewKind::Gimbal, "gimbal lock, " + main.name());
    const double step = 0.25 * (t1 - t0);
    const double times[3] = {std::max(t0, *lockTime - step), *lockTime, std::min(t1, *lockTime + step)};
    const char* names[3] = {"before", "at the lock", "after"};
    for (std::size_t i = 0; i < 3; ++i) {
      const EulerAngles<double> triad = triadAt(sampled, main, times[i], &interpolated);
      addGimbal(f, triad, place(i), std::string(names[i]) + ", " + detail::formatTime(times[i]), true);
    }
    anyLocked = true;
    f.notes.push_back("Before, at and after the lock at " + detail::formatTime(*lockTime) + "; " + main.name() +
                      (interpolated ? " angles interpolated" : " angles of the slerp orientation"));
  } else if (triads.size() >= 2) {
    // One gimbal per triad of the scene, at the same time: the same orientation, other rings.
    detail::addSceneText(f, sampled, ViewKind::Gimbal, "gimbals");
    for (std::size_t i = 0; i < triads.size(); ++i) {
      const EulerAngles<double> triad = triadAt(sampled, triads[i], now, &interpolated);
      anyLocked = anyLocked || locked(triad);
      addGimbal(f, triad, place(i), triads[i].name(), true);
    }
    f.notes.push_back(detail::formatNow(scene, now) + ";  each gimbal turned by its own interpolated angles");
  } else {
    detail::addSceneText(f, sampled, ViewKind::Gimbal, "gimbal, " + main.name());
    const EulerAngles<double> triad = triadAt(sampled, main, now, &interpolated);
    anyLocked = locked(triad);
    addGimbal(f, triad, place(0), detail::formatTime(now), true);
    f.notes.push_back(detail::formatNow(scene, now) + "; " + main.name() + (interpolated ? " angles interpolated" : " angles of the slerp orientation"));
  }
  f.legendBelow = f.meshes.size() > 5;
  for (int k = 0; k < 3; ++k) {
    f.legend.push_back({.text = std::string("ring about ") + kAxisNames[k], .colour = axisColour(k, f.theme)});
  }
  for (int k = 0; k < 3; ++k) {
    f.legend.push_back({.text = std::string(k == 0 ? "outer" : k == 1 ? "middle" : "inner") + " ring's pivot", .colour = f.theme.foreground,
                        .dash = kRingDashes[k]});
  }
  if (anyLocked) {
    f.notes.push_back("Gimbal lock: the outer and inner pivots line up (drawn heavy), so turning either ring turns the body about "
                      "the same axis — one degree of freedom is lost.");
  }
  if (scene.lightTrack) f.lightIntensity = sampled.lightTrack()->value(now);
  return f;
}

}  // namespace quatviz::viz
