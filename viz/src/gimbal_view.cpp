// The gimbal view: three nested rings, outer to inner turning by the first, second and third
// angle of an Euler triad, with the body inside. At gimbal lock two rings lie in one plane.
// Side by side: one gimbal per Euler/fixed method of the scene, or before / at / after the lock.
#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <cstdio>
#include <cstdlib>

#include "quatviz/conversions.hpp"
#include "quatviz/viz/layout.hpp"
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

/// How far a gimbal's drawing reaches from its centre (its pivots, past the outer ring).
constexpr double kGimbalReach = 2.6;
/// Text sizes (reference pixels) under a gimbal: its caption, then a line per ring.
constexpr double kCaptionSize = 22, kRingSize = 20, kTextLine = 1.45, kClear = 12;

/// A line of text under a gimbal.
struct GimbalLine {
  std::string text;
  Rgb colour;
  double size;
};

/// One gimbal to draw: its triad and what is written under it.
struct Gimbal {
  EulerAngles<double> triad;
  std::vector<GimbalLine> lines;
  /// The caption on two lines (its name, then its time), for a page too narrow for it on one.
  std::vector<GimbalLine> splitCaption;
};

/// The caption ("name, time" or either alone) and the rings' names and angles, outer to inner,
/// each in its ring's colour: under the gimbal, where no ring runs.
Gimbal describeGimbal(const EulerAngles<double>& triad, const std::string& name, const std::string& time, const Theme& theme) {
  const EulerAngles<double> euler = asEulerConvention(triad);
  const char* names[3] = {"outer", "middle", "inner"};
  const std::string lockedNote = locked(triad) ? ": locked" : "";
  const std::string caption = name.empty() ? time : time.empty() ? name : name + ", " + time;
  Gimbal g{triad, {{caption + lockedNote, theme.foreground, kCaptionSize}}, {}};
  if (!name.empty() && !time.empty()) {
    // ("at the lock" says it is locked.)
    g.splitCaption = {{name + ",", theme.foreground, kCaptionSize}, {time + (name == "at the lock" ? "" : lockedNote), theme.foreground, kCaptionSize}};
  }
  for (int k = 0; k < 3; ++k) {
    const int axis = static_cast<int>(euler.order[k]);
    g.lines.push_back({std::string(names[k]) + " " + kAxisNames[axis] + " " + detail::formatSigned(euler.angles[k].degrees(), 1) + "°",
                       axisColour(axis, theme), kRingSize});
  }
  return g;
}

/// One gimbal's rings, pivots and body at `centre`.
void addGimbal(Figure& f, const EulerAngles<double>& triad, const Point& centre) {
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
  }
  // The body in a neutral grey: the rings' colours are the axes', and the body is no method's.
  detail::addAircraft(f, frames[2], centre, fade(f.theme.foreground, f.theme, 0.45), f.theme.ink, 1, 0.75);
}

/// The gimbals side by side, each with its text under it in lines of their own, spaced and framed
/// for the page the figure is drawn on (its text as large as the layout will make it).
/// How the gimbals are placed on the page and how large they are drawn.
enum class Arrangement { Row, Column, Beside };
struct Placement {
  Arrangement arrangement = Arrangement::Row;
  double scale = 1e-6;  ///< reference pixels per scene unit
  double textHeight = 0, widest = 0;
};

Placement planGimbals(const std::vector<Gimbal>& gimbals, const detail::PagePlan& page, double areaWidth, double areaHeight, double margin) {
  double textHeight = kClear, widest = 0;
  for (const auto& line : gimbals.front().lines) textHeight += detail::lineStep(page, line.size, kTextLine);
  for (const auto& g : gimbals)
    for (const auto& line : g.lines) widest = std::max(widest, textWidth(line.text, page.text(line.size)));
  const double n = double(gimbals.size());
  // Pixels per scene unit: the row of gimbals as wide as the page allows and, under them, their
  // text; the gimbals at least as far apart as their widest text.
  // The page width the row takes at `s` pixels per unit grows with s: the largest s that fits is
  // found by halving.
  auto rowWidth = [&](double s) { return (n - 1) * std::max(7.2 * s, widest + 24) + 2 * std::max(kGimbalReach * s, 0.5 * (widest + 8)); };
  const double byHeight = std::max((areaHeight / (1 + margin) - textHeight) / (2 * kGimbalReach), 1e-6);
  double lo = 1e-6, hi = byHeight;
  if (rowWidth(hi) * (1 + margin) <= areaWidth) lo = hi;
  for (int i = 0; i < 60 && lo < hi; ++i) {
    const double mid = (lo + hi) / 2;
    (rowWidth(mid) * (1 + margin) <= areaWidth ? lo : hi) = mid;
  }
  const double byRow = rowWidth(1e-6) * (1 + margin) <= areaWidth ? lo : 0;
  // On a tall page (or one too narrow for their text side by side) the gimbals go down the page,
  // their text under them or, where that leaves them larger, beside them.
  const double lines = textHeight - kClear, reachPixels = 2 * kGimbalReach;
  const double byColumn = std::min((areaHeight / (1 + margin) - n * textHeight - (n - 1) * kClear) / (n * reachPixels),
                                   areaWidth / (1 + margin) / reachPixels);
  double byBeside = std::min((areaWidth / (1 + margin) - widest - 2 * kClear) / reachPixels,
                             (areaHeight / (1 + margin) - (n - 1) * kClear) / (n * reachPixels));
  if (byBeside * reachPixels < lines) byBeside = 0;  // the text taller than its gimbal: under it
  Arrangement arrangement = Arrangement::Row;
  double scale = byRow;
  if (n > 1 && byColumn > scale) arrangement = Arrangement::Column, scale = byColumn;
  if (n > 1 && byBeside > scale) arrangement = Arrangement::Beside, scale = byBeside;
  return {arrangement, std::max(scale, 1e-6), textHeight, widest};
}

void placeGimbals(Figure& f, std::vector<Gimbal> gimbals, const ViewOptions& options, std::optional<std::size_t> lockNote) {
  const Point toViewer = f.framing.direction.normalized();
  const Point right = Point::UnitZ().cross(toViewer).normalized(), up = toViewer.cross(right).normalized();
  const detail::PagePlan page = detail::pagePlan(options);
  const double margin = f.framing.margin;
  auto [areaWidth, areaHeight] = detail::pagePlotAreaOfMeshes(f, options);
  // The gimbals' text as given, or each caption on two lines where that leaves them larger (a
  // narrow page).
  auto plan = [&](std::vector<Gimbal>& all) {
    Placement best = planGimbals(all, page, areaWidth, areaHeight, margin);
    if (all.front().splitCaption.empty()) return best;
    std::vector<Gimbal> split = all;
    for (auto& g : split) {
      g.lines.erase(g.lines.begin());
      g.lines.insert(g.lines.begin(), g.splitCaption.begin(), g.splitCaption.end());
    }
    const Placement narrower = planGimbals(split, page, areaWidth, areaHeight, margin);
    if (narrower.scale > 1.1 * best.scale) best = narrower, all = std::move(split);
    return best;
  };
  std::vector<Gimbal> given = gimbals;
  Placement placed = plan(gimbals);
  // A gimbal is worth drawing at 70 pixels across. On a smaller page the lock's note (the caption
  // says it too) and the rings' colour keys (their labels are in those colours and name the
  // axes) give way; then the rings' labels, the rings showing their angles.
  auto tooSmall = [&](const Placement& p) { return 2 * kGimbalReach * p.scale * page.unit < 70; };
  if (tooSmall(placed)) {
    if (lockNote && *lockNote < f.notes.size()) f.notes.erase(f.notes.begin() + static_cast<long>(*lockNote));
    f.legend.erase(std::remove_if(f.legend.begin(), f.legend.end(), [](const LegendEntry& e) { return e.text.rfind("ring about ", 0) == 0; }),
                   f.legend.end());
    for (auto& entry : f.legend) {
      if (const auto at = entry.text.find(" ring's pivot"); at != std::string::npos) entry.text = entry.text.substr(0, at) + " pivot";
    }
    std::tie(areaWidth, areaHeight) = detail::pagePlotAreaOfMeshes(f, options);
    gimbals = given;
    placed = plan(gimbals);
  }
  if (tooSmall(placed)) {
    gimbals = given;
    for (auto& g : gimbals) g.lines.resize(1), g.splitCaption.clear();
    std::vector<Gimbal> split = given;
    for (auto& g : split) {
      if (!g.splitCaption.empty()) g.lines = g.splitCaption;
      else g.lines.resize(1);
      g.splitCaption.clear();
    }
    const Placement one = planGimbals(gimbals, page, areaWidth, areaHeight, margin), two = planGimbals(split, page, areaWidth, areaHeight, margin);
    placed = two.scale > 1.1 * one.scale ? two : one;
    if (two.scale > 1.1 * one.scale) gimbals = std::move(split);
  }
  const Arrangement arrangement = placed.arrangement;
  const double scale = placed.scale, textHeight = placed.textHeight, widest = placed.widest, lines = textHeight - kClear;
  const double half = std::max(kGimbalReach, 0.5 * (widest + 8) / scale);
  const double spacing = arrangement == Arrangement::Row      ? std::max(7.2, (widest + 24) / scale)
                         : arrangement == Arrangement::Column ? 2 * kGimbalReach + (textHeight + kClear) / scale
                                                              : 2 * kGimbalReach + kClear / scale;
  f.framing.fit.clear();
  for (std::size_t i = 0; i < gimbals.size(); ++i) {
    const Point centre = (arrangement == Arrangement::Row ? right : -up) * (spacing * double(i));
    addGimbal(f, gimbals[i].triad, centre);
    if (arrangement == Arrangement::Beside) {
      // A column of text right of the gimbal, centred on it.
      const Point column = centre + right * (kGimbalReach + (kClear + 0.5 * (widest + 8)) / scale);
      double from = 0.5 * lines / scale;
      for (const auto& line : gimbals[i].lines) {
        const double size = detail::lineStep(page, line.size, kTextLine) / scale;
        f.labels.push_back({column + up * (from - 0.5 * size), line.text, line.colour, line.size, 3, true});
        from -= size;
      }
      f.framing.fit.push_back(centre - right * kGimbalReach + up * kGimbalReach);
      f.framing.fit.push_back(centre + right * (kGimbalReach + (kClear + widest + 8) / scale) - up * kGimbalReach);
      continue;
    }
    double below = kGimbalReach + kClear / scale;
    for (const auto& line : gimbals[i].lines) {
      const double size = detail::lineStep(page, line.size, kTextLine) / scale;
      f.labels.push_back({centre - up * (below + 0.5 * size), line.text, line.colour, line.size, 3, true});
      below += size;
    }
    f.framing.fit.push_back(centre - right * half + up * kGimbalReach);
    f.framing.fit.push_back(centre + right * half - up * below);
  }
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
  f.framing.margin = 0.02;
  std::vector<Gimbal> gimbals;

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
    // Before, at and after the lock; a lock on the first or the last key has no before or after.
    detail::addSceneText(f, sampled, ViewKind::Gimbal, "gimbal lock, " + main.name());
    const double step = 0.25 * (t1 - t0), apart = 1e-6 * (t1 - t0);
    const bool before = *lockTime - t0 > apart, after = t1 - *lockTime > apart;
    const std::vector<std::pair<double, std::string>> shown = [&] {
      std::vector<std::pair<double, std::string>> v;
      if (before) v.push_back({std::max(t0, *lockTime - step), "before"});
      v.push_back({*lockTime, "at the lock"});
      if (after) v.push_back({std::min(t1, *lockTime + step), "after"});
      return v;
    }();
    for (const auto& [t, name] : shown) {
      gimbals.push_back(describeGimbal(triadAt(sampled, main, t, &interpolated), name, detail::formatTime(t), f.theme));
    }
    anyLocked = true;
    const std::string which = before && after ? "Before, at and after" : before ? "Before and at" : after ? "At and after" : "At";
    const std::string onKey = !after ? " (the last key)" : !before ? " (the first key)" : "";
    f.notes.push_back(which + " the lock at " + detail::formatTime(*lockTime) + onKey + "; " + main.name() +
                      (interpolated ? " angles interpolated" : " angles of the slerp orientation"));
  } else if (triads.size() >= 2) {
    // One gimbal per triad of the scene, at the same time: the same orientation, other rings.
    detail::addSceneText(f, sampled, ViewKind::Gimbal, "gimbals");
    for (std::size_t i = 0; i < triads.size(); ++i) {
      const EulerAngles<double> triad = triadAt(sampled, triads[i], now, &interpolated);
      anyLocked = anyLocked || locked(triad);
      gimbals.push_back(describeGimbal(triad, triads[i].name(), "", f.theme));
    }
    f.notes.push_back(detail::formatNow(scene, now) + ";  each gimbal turned by its own interpolated angles");
  } else {
    detail::addSceneText(f, sampled, ViewKind::Gimbal, "gimbal, " + main.name());
    const EulerAngles<double> triad = triadAt(sampled, main, now, &interpolated);
    anyLocked = locked(triad);
    gimbals.push_back(describeGimbal(triad, "", detail::formatTime(now), f.theme));
    f.notes.push_back(detail::formatNow(scene, now) + "; " + main.name() + (interpolated ? " angles interpolated" : " angles of the slerp orientation"));
  }
  f.legendBelow = gimbals.size() > 1;
  for (int k = 0; k < 3; ++k) {
    f.legend.push_back({.text = std::string("ring about ") + kAxisNames[k], .colour = axisColour(k, f.theme)});
  }
  for (int k = 0; k < 3; ++k) {
    f.legend.push_back({.text = std::string(k == 0 ? "outer" : k == 1 ? "middle" : "inner") + " ring's pivot", .colour = f.theme.foreground,
                        .dash = kRingDashes[k]});
  }
  std::optional<std::size_t> lockNote;
  if (anyLocked) {
    lockNote = f.notes.size();
    f.notes.push_back("Gimbal lock: the outer and inner pivots (heavy) line up, so either ring turns the body about that one axis.");
  }
  if (scene.lightTrack) f.lightIntensity = sampled.lightTrack()->value(now);
  // Last: the gimbals are sized to the page the title, notes, legend and caption leave.
  placeGimbals(f, gimbals, options, lockNote);
  return f;
}

}  // namespace quatviz::viz
