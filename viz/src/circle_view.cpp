// The circle view: the great circle through two keys, drawn exactly in the plane the two keys
// span in R^4 -- no projection. lerp runs along the chord, nlerp pushes lerp's points out onto the
// arc, slerp steps along the arc by equal angles; q2 and -q2 and the short and the long arc.
#include <algorithm>
#include <cmath>

#include "view_support.hpp"

namespace quatviz::viz {

namespace {

/// Coordinates in the plane of the orthonormal pair (e1, e2).
struct Plane {
  Quaternion<double> e1, e2;
  Point at(const Quaternion<double>& q) const { return {q.dot(e1), q.dot(e2), 0}; }
  /// How far q is from the plane (0 for points in it).
  double offPlane(const Quaternion<double>& q) const {
    const Point p = at(q);
    return (q.coeffs() - e1.coeffs() * p.x() - e2.coeffs() * p.y()).norm();
  }
};

std::vector<Point> arc(double from, double to, double radius = 1, int segments = 160) {
  std::vector<Point> points;
  for (int i = 0; i <= segments; ++i) {
    const double phi = from + (to - from) * i / segments;
    points.push_back({radius * std::cos(phi), radius * std::sin(phi), 0});
  }
  return points;
}

}  // namespace

Figure buildCircleFigure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  Figure f;
  f.theme = options.theme;
  detail::addSceneText(f, sampled, ViewKind::Circle, "on the great circle");
  const auto [t0, t1] = timeRange(scene);
  const double now = std::clamp(options.time, t0, t1);
  // The segment the current time is in.
  std::size_t segment = 0;
  while (segment + 2 < scene.keys.size() && now > scene.keys[segment + 1].time) ++segment;
  const double ta = scene.keys[segment].time, tb = scene.keys[segment + 1].time;
  const Quaternion<double> a = sampled.chainedKeys()[segment], b = sampled.chainedKeys()[segment + 1];
  const double cosine = std::clamp(a.dot(b), -1.0, 1.0);
  const Quaternion<double> e2 = b - a * cosine;
  if (!(e2.coeffs().norm() > 1e-12)) throw InvalidInput("the circle view needs two keys that are not the same rotation");
  const Plane plane{a, e2 * (1 / e2.coeffs().norm())};
  const double theta = std::acos(cosine);  // the angle from q_a to q_b on S^3
  // The keys as the paths use them: −q_i where that is the antipode of the key given.
  auto keyName = [&](std::size_t i, bool negated) {
    const bool flipped = sampled.chainedKeys()[i].dot(scene.keys[i].rotation.quaternion()) < 0;
    return std::string(flipped != negated ? "−" : "") + "q" + detail::subscript(int(i));
  };
  const std::string qa = keyName(segment, false), qb = keyName(segment + 1, false), minusQb = keyName(segment + 1, true);
  const Rgb& fg = f.theme.foreground;
  const Rgb faint = fade(f.theme.faint, f.theme, 0.2);

  // The whole circle, the short arc (the one slerp takes) and the long arc to -q_b.
  f.lines.push_back({arc(0, 2 * M_PI, 1, 240), faint, 2});
  const Rgb arcInk = fade(fg, f.theme, 0.55);
  f.lines.push_back({arc(theta - M_PI, 0), arcInk, 2.5, 1, Dash::Dashed});
  f.lines.push_back({{Point(0, 0, 0), plane.at(a)}, faint, 1.2});
  f.lines.push_back({{Point(0, 0, 0), plane.at(b)}, faint, 1.2});
  f.glyphs.push_back({Point::Zero(), MarkerShape::Circle, fg, fg, 6});
  f.labels.push_back({Point::Zero(), "0", arcInk, 20, 1});
  // The angle's name inside the circle, between the centre and lerp's chord, clear of the ticks
  // that stand on the chord and the arc.
  f.labels.push_back({Point(std::cos(theta / 2), std::sin(theta / 2), 0) * (0.55 * std::cos(theta / 2)),
                      "θ = " + detail::formatFixed(theta * 180 / M_PI, 1) + "° on S³: a " + detail::formatFixed(2 * theta * 180 / M_PI, 1) + "° turn",
                      fg, 21, 2, true});
  f.labels.push_back({Point(std::cos((theta - M_PI) / 2), std::sin((theta - M_PI) / 2), 0) * 1.0,
                      "the other way round: " + detail::formatFixed((M_PI - theta) * 180 / M_PI, 1) + "° to " + minusQb, arcInk, 21, 2});

  // Every method whose samples over this segment lie in the plane, drawn exactly; the others
  // are named in a note.
  const auto& paths = sampled.paths();
  std::vector<Method> methods;
  for (const auto& p : paths) methods.push_back(p.method), f.methods.push_back(p.method.name());
  const std::vector<MethodStyle> styles = methodStyles(methods, f.theme);
  std::vector<std::string> offPlane;
  int lane = 0;
  for (std::size_t m = 0; m < paths.size(); ++m) {
    std::vector<Quaternion<double>> q;
    std::vector<double> times;
    for (const SceneSample& s : paths[m].samples) {
      if (s.t >= ta - 1e-12 && s.t <= tb + 1e-12) q.push_back(s.q), times.push_back(s.t);
    }
    const bool inPlane = !q.empty() && std::all_of(q.begin(), q.end(), [&](const auto& x) {
      return plane.offPlane(x) <= 1e-9 * std::max(1.0, x.coeffs().norm());
    });
    if (!inPlane) {
      offPlane.push_back(methods[m].name());
      continue;
    }
    const MethodStyle& style = styles[m];
    std::vector<Point> points;
    for (const auto& x : q) points.push_back(plane.at(x));
    for (std::size_t i = 0; i < points.size(); ++i) f.samples.push_back({points[i], int(m), times[i]});
    const bool onCircle = std::all_of(points.begin(), points.end(), [](const Point& p) { return std::abs(p.norm() - 1) < 1e-9; });
    if (onCircle) {
      // On the arc: radial ticks in a lane of their own, outside the circle then inside, so
      // methods that share the arc stay apart.
      const double inner = 1 + (lane % 2 == 0 ? 0.02 + 0.075 * (lane / 2) : -0.02 - 0.075 * (lane / 2)) ;
      const double outer = inner + (lane % 2 == 0 ? 0.07 : -0.07);
      ++lane;
      double from = std::atan2(points.front().y(), points.front().x()), to = std::atan2(points.back().y(), points.back().x());
      if (to < from - 1e-12 && theta > 0) to += 2 * M_PI;
      f.lines.push_back({arc(from, to, 1, 120), style.colour, 3.5, 1, style.dash, int(m)});
      for (const Point& p : points) f.lines.push_back({{p * inner, p * outer}, style.colour, 3, 1, Dash::Solid, int(m)});
    } else {
      // Off the circle (raw lerp on the chord): the point, and the ray that nlerp pushes it along.
      f.lines.push_back({{points.front(), points.back()}, style.colour, 3.5, 1, style.dash, int(m)});
      for (const Point& p : points) {
        if (p.norm() > 1e-9) f.lines.push_back({{p, p / p.norm()}, fade(style.colour, f.theme, 0.55), 1.2});
        const Point across = Point(-(points.back() - points.front()).y(), (points.back() - points.front()).x(), 0).normalized() * 0.035;
        f.lines.push_back({{p - across, p + across}, style.colour, 3, 1, Dash::Solid, int(m)});
      }
    }
    const SceneSample current = sampled.at(m, std::clamp(now, ta, tb));
    f.glyphs.push_back({plane.at(current.q), style.shape, style.colour, fg, 15, int(m)});
    f.legend.push_back({methods[m].name() + (onCircle ? "" : " (chord)"), style.colour, style.dash, style.shape, 1, int(m)});
  }
  if (scene.showLongWay) {
    const Arc other = scene.arc == Arc::Longest ? Arc::Shortest : Arc::Longest;
    const auto& track = sampled.track(Method{MethodKind::Slerp}, other);
    const Rgb colour = fade(methodColour(Method{MethodKind::Slerp}, f.theme), f.theme, 0.35);
    const int steps = std::max(2, scene.steps);
    for (int i = 0; i <= steps; ++i) {
      const Point p = plane.at(track.value(ta + (tb - ta) * i / steps));
      f.lines.push_back({{p * 0.93, p * 0.99}, colour, 3});
    }
    f.legend.push_back({.text = other == Arc::Longest ? "slerp the long way (ticks inside)" : "slerp the short way (ticks inside)", .colour = colour});
  }

  // The keys, and -q_b opposite q_b.
  f.glyphs.push_back({plane.at(a), MarkerShape::Circle, f.theme.background, fg, 18});
  f.labels.push_back({plane.at(a) * 1.0, qa, fg, 24, 3});
  f.glyphs.push_back({plane.at(b), MarkerShape::Circle, f.theme.background, fg, 18});
  f.labels.push_back({plane.at(b), qb, fg, 24, 3});
  f.glyphs.push_back({-plane.at(b), MarkerShape::Circle, f.theme.background, arcInk, 18});
  f.labels.push_back({-plane.at(b), minusQb + " (the same rotation)", arcInk, 21, 3});

  f.notes.push_back(detail::formatNow(scene, now) + ";  the plane of " + qa + " and " + qb + " in R⁴, drawn exactly: ticks at equal steps in t");
  if (!offPlane.empty()) {
    std::string list = offPlane[0];
    for (std::size_t i = 1; i < offPlane.size(); ++i) list += ", " + offPlane[i];
    f.notes.push_back("Not in this plane, so not drawn: " + list + ".");
  }
  f.framing.direction = Point::UnitZ(), f.framing.viewUp = Point::UnitY(), f.framing.zoom = scene.camera.zoom;
  f.framing.fit = corners({Point(-1.12, -1.12, 0), Point(1.12, 1.12, 0)});
  return f;
}

}  // namespace quatviz::viz
