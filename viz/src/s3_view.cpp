// The S^3 view: every method's path through the keys, projected to 3D, with ticks at equal steps
// of t, the keys, the landmarks 1, +-i, +-j, +-k and the great circle the keys lie on.
#include <algorithm>
#include <optional>
#include <tuple>
#include <cmath>
#include <cstdio>
#include <functional>

#include "quatviz/rotation_set.hpp"
#include "view_support.hpp"

namespace quatviz::viz {

namespace {

/// The most keys named on S³; more would cover the paths with labels.
constexpr std::size_t kMaxNamedKeys = 48;
/// The most keys marked on S³: past this the marks are one smear and cost the vector export dearly.
constexpr std::size_t kMaxMarkedKeys = 2048;

using detail::circle;

/// Radius of the reference surface: the image of the w = 0 great sphere (stereographic), the
/// ball of rotation vectors (log ball), the unit ball (hemisphere) or S^2 (Hopf).
double referenceRadius(const Projection& projection) {
  return projection.kind == ProjectionKind::LogBall ? M_PI : 1.0;
}

std::string projectionNote(const Projection& projection) {
  switch (projection.kind) {
    case ProjectionKind::Stereographic:
      return "Stereographic projection of S³: great circles appear as circles or straight lines; the grey sphere is w = 0.";
    case ProjectionKind::LogBall: return "Log ball: each rotation as its rotation vector (angle × axis); the sphere of radius π is the half turns.";
    case ProjectionKind::Hemisphere: return "Hemisphere ball: the (x, y, z) of q with w ≥ 0; the unit sphere is w = 0.";
    case ProjectionKind::Hopf: return "Hopf map: where each rotation takes the reference axis, on the unit sphere.";
  }
  return "";
}

/// Pieces of a projected path: split where the projection jumps, and where the motion itself
/// jumps (a step of more than 30 degrees: matrix interpolation through its collapse), clamped
/// points dropped. A path of more samples than a figure draws (every key is a sample, so 10^5 keys
/// make 10^5 samples) keeps every k-th one, at most 2 kFigureSteps points; a jump or a clamped
/// point among those left out still breaks the line there.
std::vector<std::vector<Point>> pieces(const ProjectedPath<double>& path, const std::vector<double>& stepAngles = {}) {
  const std::size_t n = path.points.size();
  const std::size_t most = 2 * kFigureSteps;
  const std::size_t stride = std::max<std::size_t>(1, (n + most - 1) / most);
  std::vector<std::vector<Point>> out(1);
  bool broken = false;  // since the last point kept
  for (std::size_t i = 0; i < n; ++i) {
    const bool clamped = path.flags[i] & kClamped;
    const bool jump = i > 0 && i - 1 < stepAngles.size() && stepAngles[i - 1] > M_PI / 6;
    broken = broken || (path.flags[i] & kBreakBefore) || clamped || jump;
    if (i % stride != 0 && i + 1 != n) continue;
    if (broken && !out.back().empty()) out.emplace_back();
    broken = false;
    if (clamped) {
      broken = true;
      continue;
    }
    out.back().push_back(path.points[i]);
  }
  std::erase_if(out, [](const auto& p) { return p.size() < 2; });
  return out;
}

/// The globe of the reference surface, `scale` times its size, about `centre`.
/// A path's step angles (none when it has no metrics).
std::vector<double> stepsOf(const MethodPath& path) { return path.metrics ? path.metrics->stepAngles : std::vector<double>{}; }

/// Where a method reaches the antipode of a key as it is used (Euler angles, axis-angle and the
/// matrix give a quaternion of either sign): "−qᵢ" marked there.
void addAntipodalKeys(Figure& f, const SampledScene& sampled, const Projection& projection, const std::function<Point(const Point&)>& place,
                      double reach) {
  const Scene& scene = sampled.scene();
  std::vector<Point> marked;
  for (std::size_t i = 0; i < scene.keys.size(); ++i) {
    for (std::size_t m = 0; m < sampled.paths().size(); ++m) {
      const Quaternion<double> q = sampled.at(m, scene.keys[i].time).q.normalized();
      if (q.dot(sampled.chainedKeys()[i]) > -0.5) continue;
      const ProjectedPath<double> p = project(std::vector<Quaternion<double>>{q}, projection);
      if ((p.flags[0] & kClamped) || p.points[0].norm() > reach) continue;
      const Point at = place(p.points[0]);
      if (std::any_of(marked.begin(), marked.end(), [&](const Point& x) { return (x - at).norm() < 1e-9; })) continue;
      // As many as can be named on a page.
      if (marked.size() >= kMaxNamedKeys) return;
      marked.push_back(at);
      f.glyphs.push_back({at, MarkerShape::Circle, f.theme.background, f.theme.foreground, 15});
      f.labels.push_back({at, "−q" + detail::subscript(int(i)), f.theme.foreground, 22, 3});
    }
  }
}

void addReferenceSurface(Figure& f, const Projection& projection, const Point& centre = Point::Zero(), double scale = 1) {
  const double r = referenceRadius(projection) * scale;
  const Rgb faint = fade(f.theme.faint, f.theme, 0.35);
  // Meridians every 30 degrees and parallels at 0, +-30, +-60 degrees: a globe that stays a set of
  // lines in a vector figure.
  for (int k = 0; k < 6; ++k) {
    const double phi = k * M_PI / 6;
    f.lines.push_back({circle(centre, Point(std::cos(phi), std::sin(phi), 0), Point::UnitZ(), r), faint, 1});
  }
  for (int lat : {-60, -30, 0, 30, 60}) {
    const double a = lat * M_PI / 180;
    f.lines.push_back({circle(centre + Point(0, 0, r * std::sin(a)), Point::UnitX(), Point::UnitY(), r * std::cos(a)), faint, lat == 0 ? 1.5 : 1});
  }
}

/// The quaternions 1, -1, i, -i, j, -j, k, -k where the projection puts them, named; points that
/// coincide share a name ("i, -i"), and a point at infinity is named in the notes instead.
void addLandmarks(Figure& f, const Projection& projection, double reach) {
  struct Landmark {
    Quaternion<double> q;
    const char* name;
  };
  const Landmark all[] = {{{1, 0, 0, 0}, "1"}, {{-1, 0, 0, 0}, "−1"}, {{0, 1, 0, 0}, "i"}, {{0, -1, 0, 0}, "−i"},
                          {{0, 0, 1, 0}, "j"}, {{0, 0, -1, 0}, "−j"}, {{0, 0, 0, 1}, "k"}, {{0, 0, 0, -1}, "−k"}};
  std::vector<std::pair<Point, std::string>> placed;
  std::vector<std::string> atInfinity;
  for (const auto& l : all) {
    const ProjectedPath<double> p = project(std::vector<Quaternion<double>>{l.q}, projection);
    if ((p.flags[0] & kClamped) || p.points[0].norm() > reach) {
      atInfinity.push_back(l.name);
      continue;
    }
    auto same = std::find_if(placed.begin(), placed.end(), [&](const auto& e) { return (e.first - p.points[0]).norm() < 1e-9; });
    if (same != placed.end()) same->second += std::string(", ") + l.name;
    else placed.push_back({p.points[0], l.name});
  }
  const Rgb ink = fade(f.theme.foreground, f.theme, 0.35);
  // The axes through opposite landmarks (1 to -1 is a line only when neither is at infinity).
  for (std::size_t a = 0; a < placed.size(); ++a) {
    for (std::size_t b = a + 1; b < placed.size(); ++b) {
      const std::string& na = placed[a].second;
      const std::string& nb = placed[b].second;
      if (nb == "−" + na && na != "1") f.lines.push_back({{placed[a].first, placed[b].first}, fade(f.theme.faint, f.theme, 0.1), 1.2});
    }
  }
  for (const auto& [point, name] : placed) {
    f.glyphs.push_back({point, MarkerShape::Circle, f.theme.background, ink, 8});
    f.labels.push_back({point, name, ink, 19, 1});
  }
  if (!atInfinity.empty() && projection.kind == ProjectionKind::Stereographic) {
    std::string list = atInfinity[0];
    for (std::size_t i = 1; i < atInfinity.size(); ++i) list += ", " + atInfinity[i];
    f.notes.push_back(list + (atInfinity.size() == 1 ? " is" : " are") + " at infinity (the pole of the projection).");
  }
}

/// The whole great circle through the first two keys, on which two-key paths run.
std::vector<Quaternion<double>> greatCircle(const Quaternion<double>& a, const Quaternion<double>& b) {
  Quaternion<double> e = b - a * a.dot(b);
  std::vector<Quaternion<double>> out;
  if (!(e.coeffs().norm() > 1e-9)) return out;
  e = e * (1 / e.coeffs().norm());
  for (int i = 0; i <= 240; ++i) {
    const double phi = 2 * M_PI * i / 240;
    out.push_back(a * std::cos(phi) + e * std::sin(phi));
  }
  return out;
}

}  // namespace

Figure buildS3Figure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  Figure f;
  f.theme = options.theme;
  detail::addSceneText(f, scene, "paths on S³");
  const Projection& projection = scene.projection;
  const auto [t0, t1] = timeRange(scene);
  const double now = std::clamp(options.time, t0, t1);
  const double r = referenceRadius(projection);
  f.framing = framingFrom(scene.camera.azimuth + 35, scene.camera.elevation + 22, scene.camera.zoom);
  const Point toViewer = f.framing.direction;

  f.notes.push_back(detail::formatNow(scene, now) + ";  ticks across each path: equal steps in t (" + std::to_string(scene.steps) + " steps)");
  f.notes.push_back(projectionNote(projection));
  addReferenceSurface(f, projection);

  const auto& paths = sampled.paths();
  std::vector<Method> methods;
  for (const auto& p : paths) methods.push_back(p.method), f.methods.push_back(p.method.name());
  const std::vector<MethodStyle> styles = methodStyles(methods, f.theme);
  std::vector<std::vector<std::vector<Point>>> drawn;
  for (std::size_t m = 0; m < paths.size(); ++m) drawn.push_back(pieces(sampled.projected(m, projection), stepsOf(paths[m])));

  // Framing: the paths and the keys as they are seen -- never the far-flung antipodal copies --
  // with room around them for labels.
  const ProjectedPath<double>& keys = sampled.projectedKeys(projection);
  Point lo = Point::Constant(1e300), hi = Point::Constant(-1e300);
  double reach = 0;
  auto include = [&](const Point& p) {
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p), reach = std::max(reach, p.norm());
    f.framing.fit.push_back(p);
  };
  for (const auto& path : drawn)
    for (const auto& piece : path)
      for (const auto& p : piece) include(p);
  for (std::size_t i = 0; i < keys.points.size(); ++i) {
    if (!(keys.flags[i] & kClamped)) include(keys.points[i]);
  }
  if (f.framing.fit.empty()) f.framing.fit = corners({Point::Constant(-r), Point::Constant(r)}), lo = -Point::Constant(r), hi = Point::Constant(r);
  f.framing.margin = 0.25;
  const std::pair<Point, Point> frame{lo, hi};
  // Equal keys, or keys a rounding apart: the neighbourhood of the point on S³, landmarks in sight,
  // rather than the rounding magnified.
  if ((frame.second - frame.first).maxCoeff() < 0.05 * r) f.framing.minimumHalfHeight = 0.5 * r;
  const double extent = std::max((frame.second - frame.first).maxCoeff(), 0.05 * r);
  addLandmarks(f, projection, std::max(3 * r, 2 * reach));

  // The great circle of the first two keys, faint: the short and the long way are its two arcs.
  if (scene.keys.size() >= 2 && projection.kind != ProjectionKind::Hopf) {
    const auto circleQ = greatCircle(sampled.chainedKeys()[0], sampled.chainedKeys()[1]);
    if (!circleQ.empty()) {
      ProjectedPath<double> projected = project(circleQ, projection);
      // Near the pole the circle runs off to infinity: only the part near the paths is drawn.
      for (std::size_t i = 0; i < projected.points.size(); ++i) {
        if (projected.points[i].norm() > 2 * std::max(reach, r)) projected.flags[i] |= kClamped;
      }
      for (auto& piece : pieces(projected)) f.lines.push_back({std::move(piece), fade(f.theme.foreground, f.theme, 0.6), 1.5, 1, Dash::Dotted});
    }
  }

  // Paths that lie on one another are drawn widest first, each later one narrower on top, and
  // their ticks in lanes on alternate sides: every method stays in sight.
  const auto groups = detail::coincidentGroups(drawn, extent * 2e-3);
  std::vector<std::string> coincidenceNotes;
  for (const auto& group : groups) {
    if (group.size() < 2) continue;
    // Within a group, methods whose samples project to the same points (lerp and nlerp: the same
    // directions) are named as such.
    auto samePoints = [&](std::size_t a, std::size_t b) {
      const auto& pa = sampled.projected(a, projection).points;
      const auto& pb = sampled.projected(b, projection).points;
      if (pa.size() != pb.size()) return false;
      for (std::size_t i = 0; i < pa.size(); ++i) {
        if ((pa[i] - pb[i]).norm() > extent * 1e-9) return false;
      }
      return true;
    };
    std::vector<std::string> groupNames;
    for (std::size_t m : group) groupNames.push_back(methods[m].name());
    const std::string list = detail::joinedNames(groupNames);
    // Methods on the same points, as classes: "a, b and c fall on the same points".
    std::string same;
    std::vector<bool> placed(group.size(), false);
    for (std::size_t a = 0; a < group.size(); ++a) {
      if (placed[a]) continue;
      std::vector<std::string> names{methods[group[a]].name()};
      for (std::size_t b = a + 1; b < group.size(); ++b) {
        if (!placed[b] && samePoints(group[a], group[b])) placed[b] = true, names.push_back(methods[group[b]].name());
      }
      if (names.size() < 2) continue;
      // The whole group on the same points: that alone is the note.
      if (names.size() == group.size()) {
        same = detail::joinedNames(names) + " fall on the same points";
        break;
      }
      same += "; " + detail::joinedNames(names) + " fall on the same points";
    }
    coincidenceNotes.push_back(same.starts_with("; ") || same.empty() ? list + " share one path; the ticks show each one's pace" + same
                                                                      : same);
  }
  const double tickLength = 0.014 * extent;
  for (const auto& group : groups) {
    for (std::size_t j = 0; j < group.size(); ++j) {
      const std::size_t m = group[j];
      const MethodStyle& style = styles[m];
      const double width = 3.5 + 2.8 * double(group.size() - 1 - j);
      for (const auto& piece : drawn[m]) f.lines.push_back({piece, style.colour, width, 1, style.dash, int(m)});
      // Ticks across the path at every sample (at most about 40 of them).
      const ProjectedPath<double>& projected = sampled.projected(m, projection);
      const std::size_t n = projected.points.size();
      const std::size_t stride = std::max<std::size_t>(1, n / 40);
      // Lanes outside the widest line of the group, alternately on either side.
      const double side = group.size() == 1 ? 0 : (j % 2 == 0 ? 1 : -1);
      const double halfBand = 0.5 * (3.5 + 2.8 * double(group.size() - 1)) * extent / 620;
      const double start = halfBand + double(j / 2) * tickLength * 1.3;
      for (std::size_t i = 0; i < n; i += stride) {
        if (projected.flags[i] & kClamped) continue;
        const Point& p = projected.points[i];
        const Point tangent = projected.points[std::min(i + 1, n - 1)] - projected.points[i > 0 ? i - 1 : 0];
        Point across = tangent.cross(toViewer);
        if (!(across.norm() > 1e-12)) continue;
        across.normalize();
        const Point a = side == 0 ? Point(p - across * tickLength) : Point(p + across * (side * start));
        const Point b = side == 0 ? Point(p + across * tickLength) : Point(p + across * (side * (start + tickLength)));
        f.lines.push_back({{a, b}, style.colour, 1.8, 1, Dash::Solid, int(m)});
      }
    }
  }
  for (std::size_t m = 0; m < paths.size(); ++m) {
    f.legend.push_back({methods[m].name(), styles[m].colour, styles[m].dash, styles[m].shape, 1, int(m)});
    const ProjectedPath<double>& projected = sampled.projected(m, projection);
    for (std::size_t i = 0; i < projected.points.size(); ++i) {
      if (!(projected.flags[i] & kClamped)) f.samples.push_back({projected.points[i], int(m), paths[m].times[i]});
    }
  }
  if (scene.showStepColours) {
    // Optional: every sample as a dot coloured by the step angle that follows it.
    double maxStep = 0;
    for (const auto& p : paths) {
      if (p.metrics) maxStep = std::max(maxStep, p.metrics->maxStep * 180 / M_PI);
    }
    if (!(maxStep > 0)) maxStep = 1;
    for (std::size_t m = 0; m < paths.size(); ++m) {
      if (!paths[m].metrics) continue;
      const auto& steps = paths[m].metrics->stepAngles;
      const ProjectedPath<double>& projected = sampled.projected(m, projection);
      Markers dots{{}, {}, 7};
      for (std::size_t i = 0; i < projected.points.size(); ++i) {
        if (projected.flags[i] & kClamped || steps.empty()) continue;
        dots.centres.push_back(projected.points[i]);
        dots.colours.push_back(sequentialColour(steps[std::min(i, steps.size() - 1)] * 180 / M_PI / maxStep));
      }
      f.markers.push_back(std::move(dots));
    }
    f.colourBar = ColourBar{"step angle (° per step)", 0, maxStep};
  }
  // Keys that are all one rotation (q and −q included) leave nothing to interpolate: said once,
  // instead of every method's coincidence with every other.
  bool standstill = !drawn.empty();
  std::optional<Point> first;
  for (const auto& path : drawn)
    for (const auto& piece : path)
      for (const auto& p : piece) {
        if (!first) first = p;
        standstill = standstill && (p - *first).norm() <= 1e-9 * r;
      }
  if (standstill) {
    // How far apart the keys are, as turns (q and -q are one turn): 0, or too little to draw.
    double most = 0;
    for (const auto& key : scene.keys) {
      most = std::max(most, geodesicDistance(key.rotation.quaternion(), scene.keys.front().rotation.quaternion()) * 180 / M_PI);
    }
    char apart[96];
    std::snprintf(apart, sizeof apart, "The keys are at most %.2g° apart", most);
    f.notes.push_back((most == 0 ? std::string("The keys are one rotation") : std::string(apart)) +
                      ": every path is a single point, the methods stand still.");
  } else {
    // One paragraph, however many groups.
    std::string joined;
    for (const auto& note : coincidenceNotes) joined += (joined.empty() ? "" : "; ") + note;
    if (!joined.empty()) f.notes.push_back(joined + ".");
  }
  // Jumps (a step of more than 30 degrees) are no motion: a faint dotted line across, named.
  for (std::size_t m = 0; m < paths.size(); ++m) {
    const auto steps = stepsOf(paths[m]);
    const ProjectedPath<double>& projected = sampled.projected(m, projection);
    std::vector<double> at;
    for (std::size_t i = 0; i < steps.size() && i + 1 < projected.points.size(); ++i) {
      if (steps[i] <= M_PI / 6 || (projected.flags[i] & kClamped) || (projected.flags[i + 1] & kClamped)) continue;
      at.push_back((paths[m].times[i] + paths[m].times[i + 1]) / 2);
      // A path sampled more coarsely than its keys jumps at every step: a few dozen crossings
      // show it; thousands would only bury the figure (and the vector file).
      if (at.size() > kMaxNamedKeys) continue;
      f.lines.push_back({{projected.points[i], projected.points[i + 1]}, fade(styles[m].colour, f.theme, 0.3), 2, 1, Dash::Dotted, int(m)});
    }
    if (!at.empty()) {
      std::string times;
      for (std::size_t k = 0; k < std::min<std::size_t>(at.size(), 3); ++k) times += (k == 0 ? "" : ", ") + detail::formatFixed(at[k], 3);
      f.notes.push_back(methods[m].name() + " jumps (dotted) at t ≈ " + times + (at.size() > 3 ? ", …" : "") +
                        ": its samples pile up on either side.");
    }
  }

  if (scene.showLongWay) {
    const Arc other = scene.arc == Arc::Longest ? Arc::Shortest : Arc::Longest;
    const Rgb colour = fade(methodColour(Method{MethodKind::Slerp}, f.theme), f.theme, 0.4);
    for (auto& piece : pieces(sampled.projectedOtherArc(projection))) f.lines.push_back({std::move(piece), colour, 3, 1, Dash::Dashed});
    f.legend.push_back({.text = other == Arc::Longest ? "slerp the long way" : "slerp the short way", .colour = colour, .dash = Dash::Dashed});
  }
  if (scene.showAntipodes) {
    for (std::size_t m = 0; m < paths.size(); ++m) {
      const Rgb colour = fade(styles[m].colour, f.theme, 0.5);
      for (auto& piece : pieces(sampled.projected(m, projection, true))) f.lines.push_back({std::move(piece), colour, 2, 1, Dash::Dashed});
    }
    f.legend.push_back({.text = "−q: the same rotations (antipodal copy)", .colour = fade(f.theme.foreground, f.theme, 0.5), .dash = Dash::Dashed});
  }

  // Keys: q_i where the paths use them, named -q_i where that is the antipode of the key given,
  // with the key as given marked too.
  // Past a few dozen keys only evenly spread ones (and the last) are named; past a few thousand,
  // only evenly spread ones are marked, and the notes say so.
  const std::size_t markStride = std::max<std::size_t>(1, (keys.points.size() + kMaxMarkedKeys - 1) / kMaxMarkedKeys);
  // A multiple of the marking stride: every key named is marked.
  const std::size_t namedEvery = std::max<std::size_t>(1, (keys.points.size() + kMaxNamedKeys - 1) / kMaxNamedKeys);
  const std::size_t labelStride = (namedEvery + markStride - 1) / markStride * markStride;
  if (markStride > 1) f.notes.push_back(std::to_string(keys.points.size()) + " keys: every " + std::to_string(markStride) + "th marked.");
  for (std::size_t i = 0; i < keys.points.size(); ++i) {
    const bool last = i + 1 == keys.points.size();
    if (i % markStride != 0 && !last) continue;
    const Quaternion<double> given = scene.keys[i].rotation.quaternion();
    const bool flipped = sampled.chainedKeys()[i].dot(given) < 0;
    const bool named = i % labelStride == 0 || last;
    if (!(keys.flags[i] & kClamped)) {
      f.glyphs.push_back({keys.points[i], MarkerShape::Circle, f.theme.background, f.theme.foreground, 17, -1, int(i)});
      if (named) f.labels.push_back({keys.points[i], (flipped ? "−q" : "q") + detail::subscript(int(i)), f.theme.foreground, 23, 3});
    }
    if (flipped && named) {
      const ProjectedPath<double> p = project(std::vector<Quaternion<double>>{given}, projection);
      if (!(p.flags[0] & kClamped) && p.points[0].norm() < 3 * r) {
        f.glyphs.push_back({p.points[0], MarkerShape::Circle, f.theme.background, f.theme.foreground, 17, -1, int(i)});
        f.labels.push_back({p.points[0], "q" + detail::subscript(int(i)), f.theme.foreground, 23, 3});
      }
    }
  }

  addAntipodalKeys(f, sampled, projection, [](const Point& p) { return p; }, 3 * std::max(r, reach));

  if (scene.showProducts) {
    // The two products of the first two keys: two different rotations.
    const Quaternion<double> q0 = scene.keys[0].rotation.quaternion(), q1 = scene.keys[1].rotation.quaternion();
    const std::string n0 = "q" + detail::subscript(0), n1 = "q" + detail::subscript(1);
    for (const auto& [q, name, colour] : {std::tuple{Quaternion<double>(q0 * q1), n0 + n1, okabe_ito::bluishGreen},
                                          std::tuple{Quaternion<double>(q1 * q0), n1 + n0, okabe_ito::vermillion}}) {
      const ProjectedPath<double> p = project(std::vector<Quaternion<double>>{q}, projection);
      if ((p.flags[0] & kClamped) || p.points[0].norm() > 3 * std::max(r, reach)) continue;
      f.glyphs.push_back({p.points[0], MarkerShape::Diamond, colour, f.theme.foreground, 17});
      f.labels.push_back({p.points[0], name, colour, 23, 3});
      f.framing.fit.push_back(p.points[0]);
    }
  }

  // Where every method is now, in its own shape.
  for (std::size_t m = 0; m < paths.size(); ++m) {
    const ProjectedPath<double> x = project(std::vector<Quaternion<double>>{sampled.at(m, now).q}, projection);
    if (x.flags[0] & kClamped) continue;
    f.glyphs.push_back({x.points[0], styles[m].shape, styles[m].colour, f.theme.foreground, 15, int(m)});
  }
  if (scene.lightTrack) f.lightIntensity = scene.lightTrack->value(now);
  return f;
}

Figure buildProjectionsFigure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  Figure f;
  f.theme = options.theme;
  detail::addSceneText(f, scene, "one motion, four projections");
  const auto [t0, t1] = timeRange(scene);
  const double now = std::clamp(options.time, t0, t1);
  f.framing = framingFrom(scene.camera.azimuth + 35, scene.camera.elevation + 22, scene.camera.zoom);
  const Point right = Point::UnitZ().cross(f.framing.direction).normalized();
  const Point up = f.framing.direction.cross(right).normalized();

  const auto& paths = sampled.paths();
  std::vector<Method> methods;
  for (const auto& p : paths) methods.push_back(p.method), f.methods.push_back(p.method.name());
  const std::vector<MethodStyle> styles = methodStyles(methods, f.theme);
  struct Panel {
    ProjectionKind kind;
    const char* name;
  };
  const Panel panels[] = {{ProjectionKind::Stereographic, "stereographic"}, {ProjectionKind::LogBall, "log ball (rotation vector)"},
                          {ProjectionKind::Hemisphere, "hemisphere (w ≥ 0)"}, {ProjectionKind::Hopf, "Hopf map (where z goes)"}};
  // Each panel at its own place, scaled to the unit ball; two panels a row.
  for (std::size_t k = 0; k < 4; ++k) {
    Projection projection = scene.projection;
    projection.kind = panels[k].kind;
    const double scale = 1 / referenceRadius(projection);
    const Point centre = right * (2.9 * double(k % 2)) - up * (3.0 * double(k / 2));
    addReferenceSurface(f, projection, centre, scale);
    auto place = [&](const Point& p) { return Point(centre + p * scale); };
    for (std::size_t m = 0; m < paths.size(); ++m) {
      for (auto& piece : pieces(sampled.projected(m, projection), stepsOf(paths[m]))) {
        std::vector<Point> points;
        // The stereographic image runs off to infinity near the pole: the part near the ball only.
        for (const auto& p : piece) {
          if (p.norm() * scale > 1.35) {
            if (points.size() >= 2) f.lines.push_back({points, styles[m].colour, 3, 1, styles[m].dash, int(m)});
            points.clear();
          } else {
            points.push_back(place(p));
          }
        }
        if (points.size() >= 2) f.lines.push_back({points, styles[m].colour, 3, 1, styles[m].dash, int(m)});
      }
      const ProjectedPath<double>& all = sampled.projected(m, projection);
      for (std::size_t i = 0; i < all.points.size(); ++i) {
        if (!(all.flags[i] & kClamped) && all.points[i].norm() * scale <= 1.35) f.samples.push_back({place(all.points[i]), int(m), paths[m].times[i]});
      }
      const ProjectedPath<double> x = project(std::vector<Quaternion<double>>{sampled.at(m, now).q}, projection);
      if (!(x.flags[0] & kClamped) && x.points[0].norm() * scale <= 1.35) {
        f.glyphs.push_back({place(x.points[0]), styles[m].shape, styles[m].colour, f.theme.foreground, 14, int(m)});
      }
    }
    const ProjectedPath<double>& keys = sampled.projectedKeys(projection);
    for (std::size_t i = 0; i < keys.points.size(); ++i) {
      if (keys.flags[i] & kClamped || keys.points[i].norm() * scale > 1.35) continue;
      f.glyphs.push_back({place(keys.points[i]), MarkerShape::Circle, f.theme.background, f.theme.foreground, 13});
    }
    addAntipodalKeys(f, sampled, projection, place, 1.35 / scale);
    f.labels.push_back({centre - up * 1.3, panels[k].name, f.theme.foreground, 22, 3, true});
    f.framing.fit.push_back(centre + (right + up) * 1.25);
    f.framing.fit.push_back(centre - (right + up) * 1.25);
    f.framing.fit.push_back(centre - up * 1.45);
  }
  for (std::size_t m = 0; m < paths.size(); ++m) f.legend.push_back({methods[m].name(), styles[m].colour, styles[m].dash, styles[m].shape, 1, int(m)});
  f.notes.push_back(detail::formatNow(scene, now) + ";  the same samples in each picture; open circles are the keys");
  f.notes.push_back("Stereographic keeps great circles as circles; in the log ball slerp from 1 runs straight; the hemisphere "
                    "folds −q onto q; the Hopf map shows only where z goes.");
  f.legendBelow = true;
  return f;
}

}  // namespace quatviz::viz
