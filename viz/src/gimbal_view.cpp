// The gimbal view: three nested rings, outer to inner turning by the first, second and third
// angle of an Euler triad, with the body inside. At gimbal lock two rings lie in one plane.
#include <algorithm>
#include <cmath>

#include "quatviz/conversions.hpp"
#include "view_support.hpp"

namespace quatviz::viz {

Figure buildGimbalFigure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  Figure f;
  f.theme = options.theme;
  const Method method = gimbalMethod(scene);
  detail::addSceneText(f, scene, "gimbal, " + method.name());
  const auto [t0, t1] = timeRange(scene);
  const double now = std::clamp(options.time, t0, t1);
  const AngleConvention convention = method.kind == MethodKind::Fixed ? AngleConvention::Fixed : AngleConvention::Euler;

  // The triad at the current time: interpolated by the scene's own Euler/fixed method when it has
  // this one, otherwise read off the slerp orientation.
  EulerAngles<double> triad;
  const bool interpolated = std::find(scene.methods.begin(), scene.methods.end(), method) != scene.methods.end();
  if (interpolated) {
    triad = *sampled.track(method).sample(now).euler;
  } else {
    triad = eulerFromQuaternion(sampled.track(Method{MethodKind::Slerp}).value(now), convention, method.order);
  }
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
  const Rgb colours[3] = {okabe_ito::vermillion, okabe_ito::bluishGreen, okabe_ito::blue};
  const char* names[3] = {"outer", "middle", "inner"};
  static constexpr const char* kAxisNames[3] = {"X", "Y", "Z"};
  const int axisIndex[3] = {static_cast<int>(order[0]), static_cast<int>(order[1]), static_cast<int>(order[2])};
  for (int k = 0; k < 3; ++k) {
    // Ring k turns about axis k and carries the pivots of ring k+1: its plane holds both axes.
    // The inner ring holds the body; its plane takes the axis that is neither its own nor the middle one.
    const int own = axisIndex[k];
    const int other = k < 2 ? axisIndex[k + 1] : 3 - own - axisIndex[1];
    const Point a = Point::Unit(own), b = Point::Unit(other);
    f.meshes.push_back(detail::ring(frames[k], a, b, radii[k], 0.07, colours[k]));
    // The pivot axis (fixed in the parent, so also in this ring).
    const Point pivot = frames[k] * a;
    f.lines.push_back({{-pivot * (radii[k] + 0.35), pivot * (radii[k] + 0.35)}, colours[k], 2.5, 1, Dash::Dashed});
    const std::string angle = detail::formatFixed(euler.angles[k].degrees(), 1);
    f.labels.push_back({pivot * (radii[k] + 0.45), std::string(names[k]) + " " + kAxisNames[axisIndex[k]] + " " + angle + "°", colours[k], 21, 2});
    f.legend.push_back({std::string(names[k]) + " ring: about " + kAxisNames[axisIndex[k]] + " by " + angle + "°", colours[k], k == 0 ? Dash::Solid : k == 1 ? Dash::Dashed : Dash::DashDot});
  }
  detail::addAircraft(f, frames[2], Point::Zero(), okabe_ito::skyBlue, f.theme.ink, 1, 0.75);
  // Lock within half a degree is what a student sees as aligned.
  const bool locked = isGimbalLock(order, euler.angles[1], std::sin(0.5 * M_PI / 180));
  f.notes.push_back(detail::formatTime(now) + "; " + method.name() + " " + (interpolated ? "angles interpolated" : "angles of the slerp orientation"));
  if (locked) {
    f.notes.push_back(std::string("GIMBAL LOCK: the outer and inner axes are aligned, so the outer and middle rings lie in one plane; ") +
                      "turning the outer or the inner ring now turns the body about the same axis - one degree of freedom is lost.");
    f.labels.push_back({Point(0, 0, -2.6), "one degree of freedom lost", f.theme.foreground, 24, 3, true});
  }
  if (scene.lightTrack) f.lightIntensity = scene.lightTrack->value(now);
  f.framing = framingFrom(scene.camera.azimuth + 35, scene.camera.elevation + 20, detail::zoomAt(scene, now));

  return f;
}

}  // namespace quatviz::viz
