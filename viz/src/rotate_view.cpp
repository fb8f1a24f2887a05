// The rotate view: what one unit quaternion does to a vector. v is turned by q = [cos θ/2,
// sin θ/2 n] into q v q⁻¹, along the circle about n; with the scene's "products", v is turned by
// q₁ and then q₀ -- which is q₀q₁ -- and the other way round, to two different ends: the product
// composes rotations and does not commute. The scene's methods carry v from q₀ v q₀⁻¹ to
// q₁ v q₁⁻¹ over time. Beside the sphere the aircraft is turned by q₁ itself, about q₁'s axis:
// the key the window's explorer opens on, so a student moving q₁ sees its point on S³, q₁ v q₁⁻¹
// and the body turn together. The notes read each key as q and −q, one rotation.
#include <algorithm>
#include <cmath>

#include "quatviz/conversions.hpp"
#include "view_support.hpp"

namespace quatviz::viz {

namespace {

/// The points of v turned about the unit axis `n` by angles 0 .. `angle`.
std::vector<Point> turning(const Point& v, const Point& n, double angle, int segments = 96) {
  std::vector<Point> points;
  for (int i = 0; i <= segments; ++i) {
    const double a = angle * i / segments;
    points.push_back(rotate(quaternionFromAxisAngle<double>(n, Angle<double>::radians(a)), v));
  }
  return points;
}

std::string formatQuaternion(const Quaternion<double>& q) {
  return "(" + detail::formatSigned(q.w(), 3) + ", " + detail::formatSigned(q.x(), 3) + ", " + detail::formatSigned(q.y(), 3) + ", " +
         detail::formatSigned(q.z(), 3) + ")";
}

/// The rotation q (and −q) makes, the short way: at most 180° about its axis.
std::string formatTurn(const Quaternion<double>& q) {
  const AxisAngle<double> aa = axisAngleFromQuaternion(q.w() < 0 ? -q : q);
  if (aa.angle.degrees() < 1e-9) return "no turn";
  return detail::formatFixed(aa.angle.degrees(), 1) + "° about (" + detail::formatSigned(aa.axis.x(), 2) + ", " +
         detail::formatSigned(aa.axis.y(), 2) + ", " + detail::formatSigned(aa.axis.z(), 2) + ")";
}

/// "q₁ = (…), −q₁ = (…): both 90° about (1, 0, 0)": a key and its antipode, one rotation.
std::string formatKey(const std::string& name, const Quaternion<double>& q) {
  return name + " = " + formatQuaternion(q) + ", −" + name + " = " + formatQuaternion(-q) + ": both " + formatTurn(q);
}

/// The aircraft's size beside the sphere, and how far from the sphere's centre it sits (scene
/// units, the sphere's radius is 1).
constexpr double kBodySize = 0.6, kBodyOffset = 2.35;

}  // namespace

Figure buildRotateFigure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  Figure f;
  f.theme = options.theme;
  detail::addSceneText(f, sampled, ViewKind::Rotate, "q v q⁻¹");
  const auto [t0, t1] = timeRange(scene);
  const double now = std::clamp(options.time, t0, t1);
  const Rgb& fg = f.theme.foreground;
  const Rgb faint = fade(f.theme.faint, f.theme, 0.2);
  f.framing = framingFrom(scene.camera.azimuth + 30, scene.camera.elevation + 20, scene.camera.zoom);

  // The unit sphere v lies on, as three faint great circles.
  const Point v = scene.vector.normalized();
  for (const auto& [a, b] : {std::pair<Point, Point>{Point::UnitX(), Point::UnitY()}, {Point::UnitY(), Point::UnitZ()}, {Point::UnitZ(), Point::UnitX()}}) {
    f.lines.push_back({detail::circle(Point::Zero(), a, b, 1.0, 120), faint, 1.2});
  }
  f.glyphs.push_back({Point::Zero(), MarkerShape::Circle, fg, fg, 6});

  // Each key's quaternion as given (unit): q and -q turn v alike.
  const Quaternion<double> q0 = scene.keys[0].rotation.quaternion(), q1 = scene.keys[1].rotation.quaternion();
  auto arrow = [&](const Point& tip, const Rgb& colour, const std::string& text, int priority) {
    f.lines.push_back({{Point::Zero(), tip}, fade(colour, f.theme, 0.45), 1.5});
    f.glyphs.push_back({tip, MarkerShape::Circle, colour, fg, 13});
    f.labels.push_back({tip, text, colour, 21, priority});
  };
  auto axis = [&](const Quaternion<double>& q, const Rgb& colour, const std::string& name) {
    const AxisAngle<double> aa = axisAngleFromQuaternion(q);
    if (aa.angle.degrees() < 1e-9) return;
    f.lines.push_back({{-aa.axis * 1.25, aa.axis * 1.25}, colour, 1.5, 1, Dash::DashDot});
    f.labels.push_back({aa.axis * 1.25, "axis of " + name, colour, 19, 1});
  };
  // One turn of `from` by q, along its circle about q's axis; returns where it ends.
  auto turn = [&](const Point& from, const Quaternion<double>& q, const Rgb& colour, Dash dash) {
    const AxisAngle<double> aa = axisAngleFromQuaternion(q);
    // The turn the rotation makes, the short way (q and -q are one rotation).
    const double angle = aa.angle.radians() > M_PI ? aa.angle.radians() - 2 * M_PI : aa.angle.radians();
    // The whole circle `from` goes round on, faint; the turn along it, bold.
    f.lines.push_back({turning(from, aa.axis, 2 * M_PI, 120), fade(colour, f.theme, 0.7), 1.2, 1, Dash::Dotted});
    f.lines.push_back({turning(from, aa.axis, angle), colour, 4, 1, dash});
    return rotate(q, from);
  };

  const Rgb first = okabe_ito::vermillion, second = okabe_ito::bluishGreen;
  const std::string n0 = "q" + detail::subscript(0), n1 = "q" + detail::subscript(1);
  arrow(v, fg, "v", 5);
  axis(q0, fade(first, f.theme, 0.2), n0);
  axis(q1, fade(second, f.theme, 0.2), n1);
  const Point v0 = turn(v, q0, first, Dash::Solid), v1 = turn(v, q1, second, Dash::Solid);
  arrow(v0, first, n0 + " v " + n0 + "⁻¹", 4);
  arrow(v1, second, n1 + " v " + n1 + "⁻¹", 4);
  f.notes.push_back(formatKey(n0, q0));
  f.notes.push_back(formatKey(n1, q1) + ", the aircraft's turn");

  // The aircraft beside the sphere (to the right as first seen), turned by q₁ about q₁'s axis,
  // with its body axes. Framed the same whatever q₁ and v are: the view holds still while they move.
  const Point right = f.framing.viewUp.cross(f.framing.direction).normalized();
  const Point up = f.framing.direction.cross(right).normalized();
  const Point centre = right * kBodyOffset;
  const Matrix3<double> turned = matrixFromQuaternion(q1);
  detail::addAircraft(f, turned, centre, fade(second, f.theme, 0.35), fg, 1, kBodySize);
  // The world's axes faint and the body's bold: q₁ turns the one into the other.
  detail::addTriad(f, Matrix3<double>::Identity(), centre, 1.5 * kBodySize, 1.2, 0.35);
  detail::addTriad(f, turned, centre, 1.5 * kBodySize, 2.5, 1);
  if (const AxisAngle<double> aa = axisAngleFromQuaternion(q1); aa.angle.degrees() >= 1e-9) {
    f.lines.push_back({{centre - aa.axis * 1.6 * kBodySize, centre + aa.axis * 1.6 * kBodySize}, fade(second, f.theme, 0.2), 1.5, 1, Dash::DashDot});
  }
  f.labels.push_back({centre - up * 1.8 * kBodySize, "the aircraft turned by " + n1, second, 19, 2, true});
  // The outlines, as first seen, of the sphere with its axes and of a ball the aircraft turns in.
  std::vector<Point> fit;
  for (int i = 0; i < 16; ++i) {
    const double a = 2 * M_PI * i / 16;
    const Point around = right * std::cos(a) + up * std::sin(a);
    fit.push_back(around * 1.25);
    fit.push_back(centre + around * 1.6 * kBodySize);
  }
  f.framing.fit = fit;

  if (scene.showProducts) {
    // q₀q₁ turns by q₁ first, then by q₀; q₁q₀ the other way round.
    const Point v01 = turn(v1, q0, second, Dash::Dashed), v10 = turn(v0, q1, first, Dash::Dashed);
    arrow(v01, second, n0 + n1 + " v (" + n0 + n1 + ")⁻¹", 3);
    arrow(v10, first, n1 + n0 + " v (" + n1 + n0 + ")⁻¹", 3);
    const Quaternion<double> p01 = q0 * q1, p10 = q1 * q0;
    f.notes.push_back(n0 + n1 + " = " + formatQuaternion(p01) + ": " + formatTurn(p01));
    f.notes.push_back(n1 + n0 + " = " + formatQuaternion(p10) + ": " + formatTurn(p10));
    f.legend.push_back({.text = n0 + " first (solid), then " + n1 + " (dashed): the product " + n1 + n0, .colour = first, .dash = Dash::Solid});
    f.legend.push_back({.text = n1 + " first (solid), then " + n0 + " (dashed): the product " + n0 + n1, .colour = second, .dash = Dash::Solid});
  } else {
    f.legend.push_back({.text = "turned by " + n0, .colour = first, .dash = Dash::Solid});
    f.legend.push_back({.text = "turned by " + n1, .colour = second, .dash = Dash::Solid});
  }

  // Each method carries v over the motion: R(t) v, and where it is now.
  std::vector<Method> methods;
  for (const auto& p : sampled.paths()) methods.push_back(p.method), f.methods.push_back(p.method.name());
  const std::vector<MethodStyle> styles = methodStyles(methods, f.theme);
  for (std::size_t m = 0; m < sampled.paths().size(); ++m) {
    const MethodPath& path = sampled.paths()[m];
    Polyline trace{{}, styles[m].colour, 2.5, 1, styles[m].dash, int(m)};
    for (std::size_t i = 0; i < path.samples.size(); ++i) {
      const Point p = detail::bodyTransform(path.samples[i]) * v;
      trace.points.push_back(p);
      f.samples.push_back({p, int(m), path.times[i]});
    }
    f.lines.push_back(std::move(trace));
    f.glyphs.push_back({detail::bodyTransform(sampled.at(m, now)) * v, styles[m].shape, styles[m].colour, fg, 14, int(m)});
    f.legend.push_back({path.method.name() + " carries v from " + n0 + " v " + n0 + "⁻¹ to " + n1 + " v " + n1 + "⁻¹", styles[m].colour, styles[m].dash,
                        styles[m].shape, 1, int(m)});
  }
  f.notes.push_back(detail::formatNow(scene, now) + ";  v = (" + detail::formatSigned(v.x(), 2) + ", " + detail::formatSigned(v.y(), 2) + ", " +
                    detail::formatSigned(v.z(), 2) + ") on the unit sphere");
  return f;
}

}  // namespace quatviz::viz
