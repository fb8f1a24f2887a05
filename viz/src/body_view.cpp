// The body view: small multiples of the body. A row per method (methods that turn the body alike
// share one) and a column per pose that matters -- the keys, the lesson's events found in the
// samples (gimbal lock, the least determinant, a jump in angular speed) and now -- with what
// differs between the rows written and drawn under each body: how far it has turned, its angles,
// det M, its angular velocity, the light and zoom of the tracks.
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "quatviz/app/caption.hpp"
#include "quatviz/conversions.hpp"
#include "quatviz/rotation_set.hpp"
#include "quatviz/shape.hpp"
#include "quatviz/viz/layout.hpp"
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

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Text sizes (pixels of the 1200 x 900 canvas) and the space a line of them takes.
constexpr double kHeaderSize = 18, kReadoutSize = 18, kRowLabelSize = 22, kLine = 1.4, kReadoutLine = 1.32;
/// The room left around the drawing of a body in its cell, as a share of the drawing's height.
constexpr double kGap = 0.01;
/// The clear room (reference pixels) between a text's slot and anything drawn beside it: the
/// layout puts a label on its anchor only where it covers nothing drawn.
constexpr double kClear = 10;
/// From the bottom of a body's drawing to the top of its readout: the bar, then clear room.
constexpr double kReadoutTop = 5.5 + 7;
/// A track's strip: its band's height and the height of its numbers' line (reference pixels).
constexpr double kBand = 16;

/// One row: a method (or slerp the other way round) and how it turns the body.
struct Lane {
  /// The row's name, a line each (methods that coincide are named together).
  std::vector<std::pair<std::string, Rgb>> names;
  int method = -1;
  Method kind;
  Rgb colour;
  std::function<SceneSample(double)> sample;
  /// The angle turned since the first key (degrees) at evenly spaced times.
  std::vector<double> times, turned;
};

/// A column: a time and why it is shown.
struct Pose {
  double t = 0;
  std::vector<std::string> roles;
  bool fill = false;  ///< an evenly spaced time between the others, dropped first
};

double tableAt(const std::vector<double>& x, const std::vector<double>& y, double t) {
  const auto it = std::upper_bound(x.begin(), x.end(), t);
  if (it == x.begin()) return y.front();
  if (it == x.end()) return y.back();
  const auto i = static_cast<std::size_t>(it - x.begin());
  return y[i - 1] + (t - x[i - 1]) / (x[i] - x[i - 1]) * (y[i] - y[i - 1]);
}

/// The angle turned from t0, summed over short steps that meet at every key (where a path may
/// turn a corner a step across it would cut).
void measureTurn(Lane& lane, double t0, double t1, const std::vector<double>& keyTimes) {
  constexpr int kSteps = 480;
  std::vector<double> times;
  for (int k = 0; k <= kSteps; ++k) times.push_back(t0 + (t1 - t0) * k / kSteps);
  for (double t : keyTimes) {
    if (t > t0 && t < t1) times.push_back(t);
  }
  std::sort(times.begin(), times.end());
  Quaternion<double> previous;
  bool started = false;
  double sum = 0;
  for (double t : times) {
    const Quaternion<double> q = lane.sample(t).q;
    if (q.norm() > 1e-9) {
      const Quaternion<double> unit = q.normalized();
      if (started) sum += geodesicDistance(previous, unit) * 180 / kPi;
      previous = unit, started = true;
    }
    lane.times.push_back(t), lane.turned.push_back(sum);
  }
}

/// The angular velocity in world axes (radians per unit of t) just before (side < 0) or just
/// after t.
Point angularVelocity(const Lane& lane, double t, int side, double t0, double t1) {
  const double h = 1e-5 * (t1 - t0);
  const double a = side < 0 ? std::max(t - h, t0) : t, b = side < 0 ? t : std::min(t + h, t1);
  if (b - a < h / 2) return Point::Zero();
  const Quaternion<double> qa = lane.sample(a).q, qb = lane.sample(b).q;
  if (qa.norm() < 1e-9 || qb.norm() < 1e-9) return Point::Zero();
  Quaternion<double> d = qb.normalized() * qa.normalized().conjugate();
  if (d.w() < 0) d = -d;
  const double sinHalf = d.v().norm();
  if (sinHalf < 1e-15) return Point::Zero();
  return d.v() / sinHalf * (2 * std::atan2(sinHalf, d.w()) / (b - a));
}

char axisLetter(Axis a) { return "xyz"[static_cast<int>(a)]; }

std::string degrees(double radians, int decimals = 0) { return detail::formatSigned(radians * 180 / kPi, decimals) + "°"; }

/// The minimum of f over [a, b] near a sampled minimum (f unimodal there).
double refineMinimum(const std::function<double(double)>& f, double a, double b) {
  for (int i = 0; i < 60; ++i) {
    const double m1 = a + (b - a) / 3, m2 = b - (b - a) / 3;
    (f(m1) < f(m2) ? b : a) = f(m1) < f(m2) ? m2 : m1;
  }
  return (a + b) / 2;
}

/// Where g is least over [t0, t1], from `steps` samples and a refinement between them.
double argMinimum(const std::function<double(double)>& g, double t0, double t1, int steps = 200) {
  int best = 0;
  double least = 1e300;
  for (int k = 0; k <= steps; ++k) {
    const double v = g(t0 + (t1 - t0) * k / steps);
    if (v < least) least = v, best = k;
  }
  const double a = t0 + (t1 - t0) * std::max(best - 1, 0) / steps, b = t0 + (t1 - t0) * std::min(best + 1, steps) / steps;
  return refineMinimum(g, a, b);
}

/// A world point of the grid: x to the right, y up, in the screen plane.
struct Plane {
  Point right, up;
  Point at(double x, double y) const { return right * x + up * y; }
};

/// The grid's measures in world units: a column of labels, a band of headers, cells.
struct Grid {
  int rows = 1, columns = 1;
  /// The columns wrapped into bands down the page (a tall page), each with its header and a row
  /// per lane.
  int bands = 1;
  double labelWidth = 0, headerHeight = 0, cellWidth = 1, cellHeight = 1, readoutHeight = 0;
  /// Under the cells: the tracks' strips.
  double footerHeight = 0;
  double scale = 1;  ///< reference pixels per world unit
  /// How far the drawing of a body reaches above its centre (the cell's top is that and a gap).
  double up = 1;
  double width() const { return labelWidth + columns * cellWidth; }
  double height() const { return bands * headerHeight + rows * cellHeight + footerHeight; }
  int rowsPerBand() const { return rows / bands; }
  int bandOf(int row) const { return row / rowsPerBand(); }
  /// The top of a band (its header's) and its bottom (its last row's).
  double bandTop(int band) const { return -band * (headerHeight + rowsPerBand() * cellHeight); }
  double bandBottom(int band) const { return bandTop(band + 1); }
  /// The body's centre in cell (row, column).
  std::pair<double, double> centre(int row, int column) const {
    return {labelWidth + (column + 0.5) * cellWidth, -((bandOf(row) + 1) * headerHeight + row * cellHeight + up)};
  }
};

/// How far the drawings of the bodies reach from their centres, across the page and up and down.
struct Reach {
  double side = 0, up = 0, down = 0;
  void add(const Point& offset, const Plane& plane) {
    const double x = offset.dot(plane.right), y = offset.dot(plane.up);
    side = std::max(side, std::abs(x)), up = std::max(up, y), down = std::max(down, -y);
  }
};

/// The grid that makes the bodies (drawings reaching as far as `reach`) largest in `area`
/// (reference pixels): the label column, header band and readout band are text of known size in
/// pixels.
Grid fitGrid(int rows, int columns, const Reach& reach, std::pair<double, double> area, double labelPixels, double headerPixels,
             double readoutPixels, double cellTextPixels, double footerPixels, int bands) {
  const double gap = kGap * (reach.up + reach.down);
  const double w = 0.96 * area.first, h = 0.95 * area.second, d = reach.up + reach.down + 2 * gap, across = 2 * (reach.side + gap);
  const double byHeight = (h - bands * headerPixels - footerPixels - rows * readoutPixels) / (rows * d);
  const double byWidth = (w - labelPixels) / (columns * std::max(across, 1e-9));
  Grid g;
  g.rows = rows, g.columns = columns, g.bands = bands, g.up = reach.up + gap;
  g.scale = std::max(std::min(byHeight, byWidth), 1e-6);
  g.labelWidth = labelPixels / g.scale, g.headerHeight = headerPixels / g.scale, g.readoutHeight = readoutPixels / g.scale;
  g.footerHeight = footerPixels / g.scale;
  // Cells are as wide as a body or their text, a little wider where the page has room; they are
  // as high as a body and its readout.
  const double needed = std::max(across, cellTextPixels / g.scale);
  g.cellWidth = std::max(needed, std::min((w - labelPixels) / (columns * g.scale), 1.1 * needed));
  g.cellHeight = d + g.readoutHeight;
  return g;
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines(1);
  for (char c : text) {
    if (c == '\n') lines.emplace_back();
    else lines.back() += c;
  }
  return lines;
}

double widest(const std::vector<std::string>& texts, double size) {
  double w = 0;
  for (const auto& t : texts) w = std::max(w, textWidth(t, size));
  return w;
}

}  // namespace

Figure buildBodyFigure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  Figure f;
  f.theme = options.theme;
  detail::addSceneText(f, sampled, ViewKind::Body, "the body");
  // The caption the view is shown with (its size leaves the cells their room).
  const auto [t0, t1] = timeRange(scene);
  const double span = std::max(t1 - t0, 1e-12);
  const double now = std::clamp(options.time, t0, t1);
  const bool multiKey = scene.keys.size() > 2;
  // Text as large as the layout will draw it on this page: the cells and slots are made for it.
  const detail::PagePlan page = detail::pagePlan(options);
  auto px = [&page](double size) { return page.text(size); };
  // A line's step, and the same measured from a size already on the page.
  auto lineStep = [&page](double size, double spacing) { return detail::lineStep(page, size, spacing); };

  // The rows: every method, those that turn the body alike at every time in one row.
  std::vector<Method> methods;
  for (const auto& p : sampled.paths()) methods.push_back(p.method), f.methods.push_back(p.method.name());
  const std::vector<MethodStyle> styles = methodStyles(methods, f.theme);
  std::vector<Lane> lanes;
  for (std::size_t index = 0; index < sampled.paths().size(); ++index) {
    Lane lane;
    lane.method = int(index), lane.kind = methods[index], lane.colour = styles[index].colour;
    lane.sample = [&sampled, index](double t) { return sampled.at(index, t); };
    auto same = std::find_if(lanes.begin(), lanes.end(), [&](const Lane& other) {
      if (other.method < 0) return false;
      for (int k = 0; k <= 32; ++k) {
        const double t = t0 + span * k / 32;
        if ((detail::bodyTransform(other.sample(t)) - detail::bodyTransform(lane.sample(t))).norm() > 1e-9) return false;
      }
      return true;
    });
    if (same != lanes.end()) {
      same->names.push_back({"= " + methods[index].name(), lane.colour});
      continue;
    }
    lane.names.push_back({methods[index].name(), lane.colour});
    lanes.push_back(std::move(lane));
  }
  // The long way round beside the short way: slerp of the same keys on the other arc.
  const auto slerpIndex = std::find_if(methods.begin(), methods.end(), [](const Method& m) { return m.kind == MethodKind::Slerp; });
  if (scene.showLongWay && !multiKey) {
    const Arc other = scene.arc == Arc::Longest ? Arc::Shortest : Arc::Longest;
    const OrientationTrack<double>& track = sampled.track(Method{}, other);
    Lane lane;
    lane.method = slerpIndex == methods.end() ? -1 : int(slerpIndex - methods.begin());
    lane.colour = slerpIndex == methods.end() ? methodColour(Method{}, f.theme) : styles[static_cast<std::size_t>(lane.method)].colour;
    lane.sample = [&track](double t) { return track.sample(t); };
    lane.names = {{"slerp,", lane.colour}, {other == Arc::Shortest ? "the short way" : "the long way", lane.colour}};
    for (auto& l : lanes) {
      if (l.method >= 0) l.names.push_back({scene.arc == Arc::Longest ? "(long way)" : "(short way)", f.theme.foreground});
    }
    lanes.push_back(std::move(lane));
  }
  // The bars share one scale, so the rows can be compared: a full bar is the most any row turns.
  double mostTurned = 1e-9;
  std::string mostTurnedBy;
  std::vector<double> keyTimes;
  for (const auto& key : scene.keys) keyTimes.push_back(key.time);
  // (Matrix interpolation turns no rotation: its bodies have no bar; det M says what they do.)
  for (auto& lane : lanes) {
    measureTurn(lane, t0, t1, keyTimes);
    if (lane.kind.kind != MethodKind::Matrix && lane.turned.back() > mostTurned) {
      mostTurned = lane.turned.back();
      mostTurnedBy.clear();
      for (const auto& [name, colour] : lane.names) {
        if (name.rfind("= ", 0) == 0 || name.front() == '(') break;
        mostTurnedBy += (mostTurnedBy.empty() ? "" : " ") + (name.back() == ',' ? name.substr(0, name.size() - 1) : name);
      }
    }
  }
  const std::string fullBar = "full bar = " + detail::formatFixed(mostTurned, 0) + "°" + (mostTurnedBy.empty() ? "" : " (" + mostTurnedBy + ")");

  // The columns: the keys, the lesson's events and now, then evenly spaced times between them.
  std::vector<Pose> poses;
  auto addPose = [&](double t, const std::string& role, bool fill = false) {
    for (auto& p : poses) {
      if (std::abs(p.t - t) < 0.03 * span) {
        if (!role.empty() && std::find(p.roles.begin(), p.roles.end(), role) == p.roles.end()) p.roles.push_back(role);
        p.fill = p.fill && fill;
        return;
      }
    }
    poses.push_back({t, role.empty() ? std::vector<std::string>{} : std::vector<std::string>{role}, fill});
  };
  // The keys shown: all of a lesson's few, or of many a few spread evenly by index.
  std::vector<std::size_t> shownKeys;
  constexpr std::size_t kMostKeys = 7;
  for (std::size_t i = 0; i < std::min(scene.keys.size(), kMostKeys); ++i) {
    shownKeys.push_back(scene.keys.size() <= kMostKeys ? i : (i * (scene.keys.size() - 1) + (kMostKeys - 1) / 2) / (kMostKeys - 1));
  }
  for (std::size_t k : shownKeys) addPose(scene.keys[k].time, "key " + std::to_string(k));
  // Gimbal lock: where an Euler or fixed row's middle angle comes nearest to its locked value.
  for (const auto& lane : lanes) {
    if (lane.method < 0 || (lane.kind.kind != MethodKind::Euler && lane.kind.kind != MethodKind::Fixed)) continue;
    const bool proper = lane.kind.order.isProper();
    auto distance = [&](double t) {
      const SceneSample s = lane.sample(t);
      if (!s.euler) return 1.0;
      const double m = s.euler->angles[1].radians();
      return proper ? std::abs(std::sin(m)) : std::abs(std::cos(m));
    };
    const double t = argMinimum(distance, t0, t1);
    if (distance(t) < std::sin(2 * kPi / 180)) {
      addPose(t, std::string("lock: ") + axisLetter(lane.kind.order[1]) + " = " + degrees(lane.sample(t).euler->angles[1].radians()));
    }
  }
  // Matrix interpolation: where the body is squashed most.
  for (const auto& lane : lanes) {
    if (lane.method < 0 || lane.kind.kind != MethodKind::Matrix) continue;
    auto det = [&](double t) { return detail::bodyTransform(lane.sample(t)).determinant(); };
    const double t = argMinimum(det, t0, t1);
    if (det(t) < 0.9) addPose(t, "det M least");
  }
  // Several keys: the inner keys where the angular speed jumps.
  std::vector<double> jumps;
  if (multiKey) {
    for (std::size_t k : shownKeys) {
      if (k == 0 || k + 1 == scene.keys.size()) continue;
      const double t = scene.keys[k].time;
      for (const auto& lane : lanes) {
        const double in = angularVelocity(lane, t, -1, t0, t1).norm(), out = angularVelocity(lane, t, 1, t0, t1).norm();
        if (std::abs(in - out) > 0.1 * std::max(in, out) && std::abs(in - out) > 1e-3) {
          addPose(t, "ω jumps");
          break;
        }
      }
    }
  }
  addPose(now, "now");
  const int evenColumns = multiKey ? 0 : 5;
  for (int k = 0; k < evenColumns; ++k) {
    const double t = t0 + span * k / (evenColumns - 1);
    const bool apart = std::all_of(poses.begin(), poses.end(), [&](const Pose& p) { return std::abs(p.t - t) > 0.4 * span / (evenColumns - 1); });
    if (apart) addPose(t, "", true);
  }
  std::sort(poses.begin(), poses.end(), [](const Pose& a, const Pose& b) { return a.t < b.t; });

  // What each body says under it.
  const bool angles = scene.gimbal.has_value();
  const Method gimbal = gimbalMethod(scene);
  std::vector<std::vector<Point>> offSlerp;
  bool stacked = false;  // a readout's parts on lines of their own (narrow cells) or on one
  auto readout = [&](const Lane& lane, double t) {
    const SceneSample s = lane.sample(t);
    if (scene.showProducts) {
      const AxisAngle<double> aa = axisAngleFromQuaternion(s.q.normalized());
      return "θ " + degrees(aa.angle.radians()) + "\nn (" + detail::formatSigned(aa.axis.x(), 2) + ", " + detail::formatSigned(aa.axis.y(), 2) + ", " +
             detail::formatSigned(aa.axis.z(), 2) + ")";
    }
    if (angles) {
      const bool own = s.euler && lane.kind == gimbal;
      const EulerAngles<double> e =
          own ? *s.euler
              : eulerFromMatrix(matrixFromQuaternion(s.q.normalized()), gimbal.kind == MethodKind::Fixed ? AngleConvention::Fixed : AngleConvention::Euler, gimbal.order);
      std::string text;
      for (int a = 0; a < 3; ++a) text += std::string(a ? ", " : "") + axisLetter(gimbal.order[a]) + " " + degrees(e.angles[static_cast<std::size_t>(a)].radians());
      return text;
    }
    if (s.matrix) {
      // Singular: no rotation at all, the body flattened (drawn as the line it lies on).
      const double det = s.matrix->determinant();
      return std::abs(det) < 0.005 ? std::string("det M 0\nflattened") : "det M " + detail::formatFixed(det, 2);
    }
    if (multiKey) {
      const double in = angularVelocity(lane, t, -1, t0, t1).norm() * 180 / kPi, out = angularVelocity(lane, t, 1, t0, t1).norm() * 180 / kPi;
      if (t > t0 && t < t1 && std::abs(in - out) > 0.1 * std::max(in, out)) return "ω " + detail::formatFixed(in, 0) + " → " + detail::formatFixed(out, 0);
      return "ω " + detail::formatFixed(t >= t1 ? in : out, 0);
    }
    std::string text = detail::formatFixed(tableAt(lane.times, lane.turned, t), 0) + "°";
    const double n2 = s.q.coeffs().squaredNorm();
    if (std::abs(n2 - 1) > 1e-6) text += (stacked ? "\n‖q‖² " : ", ‖q‖² ") + detail::formatFixed(n2, 2);
    return text;
  };
  bool rolesStacked = false;  // a header's roles on lines of their own (narrow cells) or on one
  auto header = [&](const Pose& p) {
    std::vector<std::string> lines = {"t = " + detail::formatFixed(p.t, 2)};
    std::string roles;
    for (std::size_t k = 0; k < p.roles.size(); ++k) {
      const bool last = k + 1 == p.roles.size();
      if (rolesStacked) lines.push_back(p.roles[k] + (last ? "" : ","));
      else roles += (roles.empty() ? "" : ", ") + p.roles[k];
    }
    if (!roles.empty()) lines.push_back(roles);
    return lines;
  };

  // Notes: what the rows, columns and marks are.
  {
    const bool dark = f.theme.kind == ThemeKind::Dark;
    const std::string axes = angles || scene.showProducts
                                 ? std::string("Axes: x nose (") + (dark ? "pink" : "wine") + "), y left wing (green), z fin (" + (dark ? "lavender" : "indigo") + "). "
                                 : std::string();
    const std::string bar = "bar: angle turned, " + fullBar;
    const std::string under = angles ? "Under each body its " + gimbal.name() + " angles; " + bar + "."
                              : scene.showProducts ? "Under each body the angle θ of q and its axis n (dashed); " + bar + "."
                              : multiKey ? "Arrows: angular velocity ω after (solid) and before (dashed) each pose, in °/unit of t; " + bar + "."
                                         : "Under each body the angle turned so far; " + fullBar + "." +
                                               (std::any_of(lanes.begin(), lanes.end(), [](const Lane& l) { return l.kind.kind == MethodKind::Matrix; })
                                                    ? " Matrix: det M, and the axes M x, M y, M z squashed with the body."
                                                    : "");
    f.notes.push_back(axes + under);
  }
  if (scene.colourTrack || scene.lightTrack || scene.zoomTrack) {
    f.notes.push_back("Each body has the colour and the light (its shading) of its time; the corner marks: the camera's frame at its zoom. "
                      "Strips: the tracks over t through the columns' times, now marked.");
  }

  // The grid in the screen plane of an oblique camera, so every body is seen from one direction.
  const double az = (scene.camera.azimuth + 30) * kPi / 180, el = (scene.camera.elevation + 20) * kPi / 180;
  const Point direction(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Plane plane{Point::UnitZ().cross(direction).normalized(), direction.cross(Point::UnitZ().cross(direction).normalized()).normalized()};
  const Eigen::Matrix<double, 3, Eigen::Dynamic> standard = aircraftVertices(scene.shape ? scene.shape->shapes.front() : AircraftShape{});
  double radius = 0;
  for (long i = 0; i < standard.cols(); ++i) radius = std::max(radius, standard.col(i).norm());
  if (scene.shape) {
    for (const auto& shape : scene.shape->shapes) {
      const auto v = aircraftVertices(shape);
      for (long i = 0; i < v.cols(); ++i) radius = std::max(radius, v.col(i).norm());
    }
  }

  const bool products = scene.showProducts && scene.keys.size() >= 2;
  // Text lines with their colours: a lane's name, a pose's header.
  using Lines = std::vector<std::pair<std::string, Rgb>>;
  const Rgb muted = fade(f.theme.foreground, f.theme, 0.2);
  std::vector<Lines> laneNames, poseHeaders;
  for (const auto& lane : lanes) laneNames.push_back(lane.names);
  if (products) laneNames.push_back({{"products", f.theme.foreground}});
  auto headersOf = [&](const std::vector<Pose>& list) {
    std::vector<Lines> out;
    for (const auto& p : list) {
      Lines lines;
      for (const auto& line : header(p)) lines.push_back({line, lines.empty() ? f.theme.foreground : muted});
      out.push_back(std::move(lines));
    }
    return out;
  };
  auto widestLine = [](const std::vector<Lines>& all, double size) {
    double w = 0;
    for (const auto& lines : all)
      for (const auto& l : lines) w = std::max(w, textWidth(l.first, size));
    return w;
  };
  auto tallest = [](const std::vector<Lines>& all) {
    std::size_t n = 1;
    for (const auto& lines : all) n = std::max(n, lines.size());
    return double(n);
  };
  double readoutWidth = 0, readoutLines = 1, readoutPixels = 0;
  auto measureReadouts = [&](bool stack) {
    stacked = stack, readoutWidth = 0, readoutLines = 1;
    std::vector<std::string> readouts;
    for (const auto& lane : lanes)
      for (const auto& p : poses) readouts.push_back(readout(lane, p.t));
    if (products) readouts.push_back("q₀q₁: q₁, then q₀");
    for (const auto& r : readouts) {
      const auto lines = splitLines(r);
      readoutWidth = std::max(readoutWidth, widest(lines, px(kReadoutSize))), readoutLines = std::max(readoutLines, double(lines.size()));
    }
    readoutPixels = kReadoutTop + readoutLines * lineStep(kReadoutSize, kReadoutLine) + 3;
  };
  // How far the drawing of a body reaches, over every pose it may be drawn in: the cells fit it.
  const double zoomLeast = scene.zoomTrack ? std::min(sampled.zoomAt(t0), sampled.zoomAt(t1)) : 1;
  double fastest = 1e-12;
  if (multiKey) {
    for (const auto& lane : lanes) {
      for (const auto& p : poses) {
        fastest = std::max({fastest, angularVelocity(lane, p.t, -1, t0, t1).norm(), angularVelocity(lane, p.t, 1, t0, t1).norm()});
      }
    }
  }
  const double arrowLength = 0.9 * radius, triad = 1.05 * radius;
  // The body axes where the lesson is about axes (angles about them, a turn about n); elsewhere the
  // dark nose, fin and left wing tip tell the poses apart.
  const bool drawAxes = angles || scene.showProducts;
  // Matrix interpolation squashes the axes with the body: they show what det M measures.
  auto axesFor = [&](const Lane* lane) { return drawAxes || (lane && lane->kind.kind == MethodKind::Matrix); };
  auto shapeAt = [&](double t) { return scene.shape ? Eigen::Matrix<double, 3, Eigen::Dynamic>(sampled.shapeTrack()->value(t)) : standard; };
  // Each body is centred in its cell by how far it reaches up and down; the cells fit the
  // tallest and the widest.
  auto bodyReach = [&](const Lane* lane, double t, const Matrix3<double>& m, const Eigen::Matrix<double, 3, Eigen::Dynamic>& vertices) {
    Reach r;
    for (long i = 0; i < vertices.cols(); ++i) r.add(m * vertices.col(i), plane);
    for (int a = 0; a < 3 && axesFor(lane); ++a) r.add(m.col(a) * triad, plane);
    if (lane && multiKey) {
      for (int side : {-1, 1}) r.add(angularVelocity(*lane, t, side, t0, t1) * (arrowLength / fastest), plane);
    }
    if (lane && scene.showProducts) {
      const AxisAngle<double> aa = axisAngleFromQuaternion(lane->sample(t).q.normalized());
      r.add(aa.axis * 1.2 * radius, plane), r.add(-aa.axis * 1.2 * radius, plane);
    }
    return r;
  };
  Reach reach;
  auto include = [&](const Reach& r) {
    reach.side = std::max(reach.side, r.side);
    reach.up = reach.down = std::max(reach.up, (r.up + r.down) / 2);
  };
  for (const auto& lane : lanes) {
    for (const auto& p : poses) include(bodyReach(&lane, p.t, detail::bodyTransform(lane.sample(p.t)), shapeAt(p.t)));
  }
  const Quaternion<double> q0 = scene.keys[0].rotation.quaternion(), q1 = scene.keys[1].rotation.quaternion();
  const std::vector<std::pair<Quaternion<double>, std::string>> productCells = {
      {q0 * q1, "q₀q₁: q₁, then q₀"}, {q1 * q0, "q₁q₀: q₀, then q₁"}, {-q1, "−q₁: as q₁"}};
  if (products) {
    for (const auto& [q, text] : productCells) include(bodyReach(nullptr, t0, matrixFromQuaternion(q.normalized()), standard));
  }
  const double underBody = reach.down + kGap * (reach.up + reach.down);
  const auto area = detail::pagePlotAreaOfMeshes(f, options);
  // What the bars under the bodies measure, said beside them in the label column.
  const bool anyBars = std::any_of(lanes.begin(), lanes.end(), [](const Lane& l) { return l.kind.kind != MethodKind::Matrix; });
  // Each row's own total beside its bars (a row of poses, lanes across it: the full bar's).
  auto barTextOf = [&](int gridRow, bool acrossLanes) -> std::vector<std::string> {
    if (acrossLanes || laneNames.empty()) return {"turned so far", "full bar " + detail::formatFixed(mostTurned, 0) + "°"};
    const auto lane = static_cast<std::size_t>(gridRow) % laneNames.size();
    if (lane >= lanes.size()) return {"turned so far", "of " + detail::formatFixed(mostTurned, 0) + "°"};
    return {"turned so far", "of " + detail::formatFixed(lanes[lane].turned.back(), 0) + "°"};
  };
  // Every row's two lines, for the label column's width.
  auto barTexts = [&](bool acrossLanes) {
    std::vector<std::string> all;
    for (std::size_t k = 0; k < (acrossLanes ? 1 : lanes.size()); ++k) {
      for (const auto& line : barTextOf(int(k), acrossLanes)) all.push_back(line);
    }
    return all;
  };

  // The tracks' strips under the cells, a row each: its name, its band, its numbers (not for
  // the colour, which its band shows).
  struct Strip {
    std::string name;
    std::function<double(double)> value;  ///< light or zoom at t (unused for the colour)
    bool numbers = true;
  };
  std::vector<Strip> strips;
  if (scene.colourTrack) strips.push_back({"colour", {}, false});
  if (scene.lightTrack) strips.push_back({"light", [&sampled](double t) { return sampled.lightTrack()->value(t); }});
  if (scene.zoomTrack) strips.push_back({"zoom", [&sampled](double t) { return sampled.zoomAt(t); }});
  auto stripNumber = [&](const Strip& strip, double t) {
    return strip.name == "zoom" ? "×" + detail::formatFixed(strip.value(t), 2) : detail::formatFixed(strip.value(t), 2);
  };
  auto stripPixels = [&](const Strip& strip) {
    // (At least its name's line: the names down the label column stay apart.)
    return std::max(kClear + kBand, lineStep(kHeaderSize, kLine)) + (strip.numbers ? kClear + 4 + lineStep(kReadoutSize, kReadoutLine) : 0) + 0.5 * kClear;
  };
  double footerPixels = 0;
  for (const auto& strip : strips) footerPixels += stripPixels(strip);
  // On a narrow page: what the bars measure said once under the grid, and the readouts' parts on
  // lines of their own.
  bool barsSaidBelow = false, stackAll = false;
  int bands = 1;
  // A row per lane and a column per pose, or (many lanes, few poses) the other way round.
  auto layoutFor = [&](bool transposed) {
    rolesStacked = stackAll;
    poseHeaders = headersOf(poses);
    measureReadouts(transposed || stackAll);
    const std::vector<Lines>& side = transposed ? poseHeaders : laneNames;
    const std::vector<Lines>& top = transposed ? laneNames : poseHeaders;
    const double sideSize = px(transposed ? kHeaderSize : kRowLabelSize), topSize = px(kHeaderSize);
    double labelText = widestLine(side, sideSize);
    if (anyBars && !barsSaidBelow) labelText = std::max(labelText, widest(barTexts(transposed), px(kReadoutSize)));
    for (const auto& strip : strips) labelText = std::max(labelText, textWidth(strip.name, px(kHeaderSize)));
    const double labelPixels = labelText + 28, headerPixels = tallest(top) * lineStep(kHeaderSize, kLine) + kClear + 8;
    const double cellText = std::max(readoutWidth, widestLine(top, topSize)) + 14;
    const int b = transposed ? 1 : bands, perBand = (int(poses.size()) + b - 1) / b;
    return fitGrid(int(transposed ? poses.size() : laneNames.size() * std::size_t(b)), int(transposed ? laneNames.size() : std::size_t(perBand)),
                   reach, area, labelPixels, headerPixels, readoutPixels, cellText,
                   footerPixels + (barsSaidBelow ? kClear + lineStep(kReadoutSize, kReadoutLine) : 0.0), b);
  };
  // Fewer evenly spaced columns while their text does not fit across the page.
  auto fits = [&](const Grid& g) { return g.width() * g.scale <= 0.965 * area.first; };
  auto dropFill = [&] {
    std::size_t drop = poses.size();
    double nearest = 1e300;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      if (!poses[k].fill) continue;
      double d = 1e300;
      for (std::size_t j = 0; j < poses.size(); ++j) {
        if (j != k) d = std::min(d, std::abs(poses[j].t - poses[k].t));
      }
      if (d < nearest) nearest = d, drop = k;
    }
    if (drop == poses.size()) return false;
    poses.erase(poses.begin() + static_cast<long>(drop));
    return true;
  };
  const std::vector<Pose> allPoses = poses;
  Grid grid = layoutFor(false);
  while (!fits(grid) && dropFill()) grid = layoutFor(false);
  if (!fits(grid) && anyBars) barsSaidBelow = true, grid = layoutFor(false);
  if (!fits(grid)) stackAll = true, grid = layoutFor(false);
  const std::vector<Pose> rowPoses = poses;
  poses = allPoses;
  Grid turned = layoutFor(true);
  for (std::vector<Pose> kept = poses; dropFill();) {
    const Grid fewer = layoutFor(true);
    if (fewer.scale <= turned.scale * 1.001 && fits(turned)) {
      poses = kept;
      break;
    }
    turned = fewer, kept = poses;
  }
  const std::vector<Pose> columnPoses = poses;
  // Lanes read across time, left to right; they go across the page instead where that makes the
  // bodies much larger (many lanes, a tall page) or only that fits. The tracks' strips run
  // across time, left to right.
  bool transposed = !products && laneNames.size() > 4 && turned.scale > 1.15 * grid.scale && fits(turned);
  poses = transposed ? columnPoses : rowPoses;
  if (!transposed && !products && strips.empty()) {
    // The same columns turned down the page, where that makes the bodies much larger (a tall
    // page) or only that fits.
    const Grid same = layoutFor(true);
    // (A grid that does not fit across would be shrunk by the layout: its scale is not what it
    // shows.)
    transposed = fits(same) && (same.scale > 1.15 * grid.scale || !fits(grid));
  }
  grid = layoutFor(transposed);
  if (!transposed && !products && strips.empty()) {
    // On a tall page the columns wrapped into bands, each under its own header, where that makes
    // the bodies much larger: every column the page can take.
    const std::vector<Pose> kept = poses;
    poses = allPoses;
    int best = 1;
    Grid widest = grid;
    for (bands = 2; bands <= std::min<int>(4, int(poses.size())); ++bands) {
      const Grid wrapped = layoutFor(false);
      if (fits(wrapped) && (wrapped.scale > 1.1 * widest.scale || !fits(widest))) best = bands, widest = wrapped;
    }
    bands = best;
    if (best == 1) poses = kept;
    grid = layoutFor(false);
  }
  const int laneRows = int(laneNames.size());
  // What the bars measure, beside a row's bars under its name where the row has room for it.
  auto barLabel = [&](int gridRow) -> std::optional<double> {
    if (!anyBars) return std::nullopt;
    const int laneIndex = gridRow % laneRows;
    if (!transposed && (std::size_t(laneIndex) >= lanes.size() || lanes[static_cast<std::size_t>(laneIndex)].kind.kind == MethodKind::Matrix)) return std::nullopt;
    if (transposed && gridRow != 0) return std::nullopt;
    auto nameOf = [&](int row) -> const Lines& {
      return transposed ? poseHeaders[static_cast<std::size_t>(row)] : laneNames[static_cast<std::size_t>(row % laneRows)];
    };
    const double nameSize = px(transposed ? kHeaderSize : kRowLabelSize), size = px(kReadoutSize);
    auto nameHalf = [&](int row) { return (0.5 * double(nameOf(row).size() - 1) * lineStep(transposed ? kHeaderSize : kRowLabelSize, kLine) + 0.6 * nameSize) / grid.scale; };
    const double centre = grid.centre(gridRow, 0).second;
    const double barY = centre - underBody - 3 / grid.scale;
    // Its two lines either side of the bars, below the row's name.
    const double first = std::min(barY + 0.5 * lineStep(kReadoutSize, kReadoutLine) / grid.scale, centre - nameHalf(gridRow) - (4 + 0.6 * size) / grid.scale);
    const double bottom = first - (lineStep(kReadoutSize, kReadoutLine) + 0.6 * size) / grid.scale;
    const bool lastOfBand = gridRow + 1 >= grid.rows || grid.bandOf(gridRow + 1) != grid.bandOf(gridRow);
    const double limit = !lastOfBand ? grid.centre(gridRow + 1, 0).second + nameHalf(gridRow + 1) + 4 / grid.scale : grid.bandBottom(grid.bandOf(gridRow));
    if (bottom < limit) return std::nullopt;
    return first;
  };
  // Where no row has that room, it is said once under the grid.
  if (anyBars && !barsSaidBelow) {
    bool beside = false;
    for (int r = 0; r < grid.rows; ++r) beside = beside || barLabel(r).has_value();
    if (!beside) {
      barsSaidBelow = true;
      grid = layoutFor(transposed);
    }
  }
  auto cellOf = [&](int lane, int pose) {
    return transposed ? std::pair{pose, lane} : std::pair{(pose / grid.columns) * laneRows + lane, pose % grid.columns};
  };

  // The labels: the lanes' names (rows down the left, or over the columns) and the poses' headers.
  auto sideLabel = [&](int gridRow, const Lines& lines, double size) {
    const double centre = grid.centre(gridRow, 0).second, step = lineStep(size, kLine) / grid.scale;
    for (std::size_t n = 0; n < lines.size(); ++n) {
      const double y = centre + (0.5 * double(lines.size() - 1) - double(n)) * step;
      f.labels.push_back({plane.at(grid.labelWidth / 2, y), lines[n].first, lines[n].second, size, 5, true});
    }
  };
  auto topLabel = [&](int gridColumn, const Lines& lines, double size, int band) {
    const double x = grid.labelWidth + (double(gridColumn) + 0.5) * grid.cellWidth, step = lineStep(size, kLine) / grid.scale;
    // The last line just over the cell (clear of the tallest body), the others above it.
    for (std::size_t n = 0; n < lines.size(); ++n) {
      const double y = grid.bandTop(band) - grid.headerHeight + (kClear + 0.6 * px(size)) / grid.scale + double(lines.size() - 1 - n) * step;
      f.labels.push_back({plane.at(x, y), lines[n].first, lines[n].second, size, 4, true});
    }
  };
  for (std::size_t k = 0; k < laneNames.size(); ++k) {
    if (transposed) topLabel(int(k), laneNames[k], kHeaderSize, 0);
    else
      for (int band = 0; band < grid.bands; ++band) sideLabel(band * laneRows + int(k), laneNames[k], kRowLabelSize);
  }
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (transposed) sideLabel(int(k), poseHeaders[k], kHeaderSize);
    else topLabel(int(k) % grid.columns, poseHeaders[k], kHeaderSize, int(k) / grid.columns);
  }
  // Beside each row of bars, what they measure: under the row's name, level with its bars.
  for (int gridRow = 0; gridRow < grid.rows && !barsSaidBelow; ++gridRow) {
    const auto first = barLabel(gridRow);
    const double step = lineStep(kReadoutSize, kReadoutLine) / grid.scale;
    const auto lines = barTextOf(gridRow, transposed);
    for (std::size_t n = 0; first && n < lines.size(); ++n) {
      f.labels.push_back({plane.at(grid.labelWidth / 2, *first - double(n) * step), lines[n], muted, kReadoutSize, 5, true});
    }
  }
  if (barsSaidBelow) {
    const double y = -grid.height() + (0.5 * lineStep(kReadoutSize, kReadoutLine) + 2) / grid.scale;
    f.labels.push_back({plane.at(grid.labelWidth + 0.5 * grid.columns * grid.cellWidth, y), "bars: angle turned, full bar = " + detail::formatFixed(mostTurned, 0) + "°", muted, kReadoutSize, 5, true});
  }

  // The bodies.
  const Point toViewer = direction * (0.02 * radius);
  // The arrows moved toward the viewer, where the parallel projection leaves them in place but
  // in front of the body they start in.
  const Point inFront = direction * (2.5 * radius);
  auto arrow = [&](const Point& from, const Point& vector, const Rgb& colour, Dash dash, double width) {
    const Point tip = from + vector;
    std::vector<std::vector<Point>> strokes = {{from, tip}};
    const Point side = direction.cross(vector);
    if (side.norm() > 1e-9 * vector.norm() && vector.norm() > 1e-9) {
      const Point back = -vector.normalized() * (0.22 * radius), across = side.normalized() * (0.11 * radius);
      strokes.push_back({tip + back + across, tip, tip + back - across});
    }
    // On a halo of the background, so it shows on a hull of any colour.
    for (const auto& points : strokes) f.lines.push_back({points, f.theme.background, width + 3, 1});
    for (std::size_t k = 0; k < strokes.size(); ++k) f.lines.push_back({strokes[k], colour, width, 1, k == 0 ? dash : Dash::Solid});
  };
  // The accent (nose, fin, wing tip) apart from the hull: grey on a hull as dark as the ink.
  auto accentFor = [&](const Rgb& hull) { return deltaE(hull, f.theme.ink) < 40 ? fade(f.theme.ink, f.theme, 0.55) : f.theme.ink; };
  auto addReadout = [&](double x, double y, const std::string& text) {
    const auto lines = splitLines(text);
    for (std::size_t n = 0; n < lines.size(); ++n) {
      const double below = kReadoutTop + (double(n) + 0.5) * lineStep(kReadoutSize, kReadoutLine);
      f.labels.push_back({plane.at(x, y - underBody - below / grid.scale), lines[n], f.theme.foreground, kReadoutSize, 2, true});
    }
  };
  for (std::size_t r = 0; r < lanes.size(); ++r) {
    const Lane& lane = lanes[r];
    for (std::size_t c = 0; c < poses.size(); ++c) {
      const double t = poses[c].t;
      const auto [gridRow, gridColumn] = cellOf(int(r), int(c));
      const auto [x, y] = grid.centre(gridRow, gridColumn);
      const SceneSample s = lane.sample(t);
      const Matrix3<double> m = detail::bodyTransform(s);
      const Reach own = bodyReach(&lane, t, m, shapeAt(t));
      const Point at = plane.at(x, y + (own.down - own.up) / 2);
      // A black method (fixed angles, the space-time optimum) would be drawn as a silhouette:
      // its body in a dark grey, on which the shading and the black marks show the pose.
      Rgb hull = contrastRatio(lane.colour, Rgb{0, 0, 0}) < 1.5 ? fade(lane.colour, f.theme, 0.35) : lane.colour;
      if (scene.colourTrack) {
        const auto v = sampled.colourTrack()->value(t);
        hull = {v.x(), v.y(), v.z()};
      }
      Rgb marks = accentFor(hull);
      if (scene.lightTrack) {
        // The light of that time, on the body itself.
        const double light = std::clamp(sampled.lightTrack()->value(t), 0.0, 1.0);
        hull = {hull.r * light, hull.g * light, hull.b * light};
        marks = fade(marks, f.theme, 1 - light);
      }
      const std::size_t firstMesh = f.meshes.size();
      detail::addAircraftShape(f, shapeAt(t), m, at, hull, marks, 1);
      for (std::size_t i = firstMesh; i < f.meshes.size(); ++i) f.meshes[i].method = lane.method;
      if (axesFor(&lane)) detail::addTriad(f, m, at, triad, 2, 1);
      if (std::abs(m.determinant()) < 0.02) {
        // Flattened onto a line, the body has no faces to see: the line it lies on, drawn.
        const auto& flat = f.meshes[firstMesh].vertices;
        std::pair<std::size_t, std::size_t> ends{0, 0};
        double longest = 0;
        for (std::size_t i = 0; i < flat.size(); ++i)
          for (std::size_t j = i + 1; j < flat.size(); ++j)
            if ((flat[i] - flat[j]).norm() > longest) longest = (flat[i] - flat[j]).norm(), ends = {i, j};
        if (!flat.empty()) f.lines.push_back({{flat[ends.first] + toViewer, flat[ends.second] + toViewer}, hull, 6, 1, Dash::Solid, lane.method});
      }
      f.samples.push_back({at, lane.method < 0 ? 0 : lane.method, t});
      // How far it has turned, on one scale for every row.
      const double barY = y - underBody - 3 / grid.scale, half = 0.42 * std::min(grid.cellWidth, 2 * (reach.side + reach.up));
      const double done = tableAt(lane.times, lane.turned, t) / mostTurned;
      // (Not for matrix interpolation: what it turns is no rotation; det M says what it does.)
      if (!s.matrix) f.lines.push_back({{plane.at(x - half, barY), plane.at(x + half, barY)}, f.theme.faint, 5, 1});
      if (!s.matrix && done > 1e-3) {
        f.lines.push_back({{plane.at(x - half, barY) + toViewer, plane.at(x - half + 2 * half * done, barY) + toViewer}, lane.colour, 5, 1, Dash::Solid, lane.method});
      }
      addReadout(x, y, readout(lane, t));
      if (multiKey) {
        const double length = arrowLength / fastest;
        const Point in = angularVelocity(lane, t, -1, t0, t1), out = angularVelocity(lane, t, 1, t0, t1);
        if (t > t0 && (in - out).norm() > 0.02 * fastest) arrow(at + inFront, in * length, fade(f.theme.foreground, f.theme, 0.45), Dash::Dashed, 3);
        if (t < t1) arrow(at + inFront, out * length, f.theme.foreground, Dash::Solid, 3);
      }
      if (scene.showProducts) {
        const AxisAngle<double> aa = axisAngleFromQuaternion(s.q.normalized());
        f.lines.push_back({{at - aa.axis * 1.2 * radius, at + aa.axis * 1.2 * radius}, fade(f.theme.foreground, f.theme, 0.35), 2, 1, Dash::Dashed});
      }
      if (scene.zoomTrack) {
        // The camera's frame at that zoom: the body's room in the cell at the least zoom, smaller
        // as it zooms in.
        // Round the body's own centre (a little inside the room's height, which the body may
        // sit off-centre in).
        const double k = zoomLeast / sampled.zoomAt(t), a = reach.side * k, h = 0.85 * reach.up * k, b = 0.3 * std::min(a, h);
        const Rgb frame = fade(f.theme.foreground, f.theme, 0.25);
        for (const auto& [sx, sy] : {std::pair{1.0, 1.0}, {1.0, -1.0}, {-1.0, 1.0}, {-1.0, -1.0}}) {
          f.lines.push_back({{at + plane.at(sx * a, sy * (h - b)), at + plane.at(sx * a, sy * h), at + plane.at(sx * (a - b), sy * h)}, frame, 2.5, 1});
        }
      }
    }
  }
  // Products of the keys: composing rotations does not commute, and -q turns the body as q does.
  if (products) {
    const int r = int(lanes.size());
    const Rgb grey = fade(f.theme.foreground, f.theme, 0.45);
    const auto& cells = productCells;
    for (std::size_t c = 0; c < cells.size() && c < poses.size(); ++c) {
      const auto [x, y] = grid.centre(r, int(c));
      const Matrix3<double> m = matrixFromQuaternion(cells[c].first.normalized());
      const Reach own = bodyReach(nullptr, t0, m, standard);
      const Point at = plane.at(x, y + (own.down - own.up) / 2);
      detail::addAircraftShape(f, standard, m, at, grey, accentFor(grey), 1);
      if (drawAxes) detail::addTriad(f, m, at, triad, 2, 1);
      f.samples.push_back({at, -1, t0});
      addReadout(x, y, cells[c].second);
    }
  }

  // The tracks' strips: each over the whole time range, running through the columns' times (the
  // numbers under a column are the track's value at its time), now marked.
  if (!strips.empty() && !transposed) {
    std::vector<double> columnTimes, columnX;
    for (std::size_t c = 0; c < poses.size(); ++c) {
      columnTimes.push_back(poses[c].t), columnX.push_back(grid.labelWidth + (double(c) + 0.5) * grid.cellWidth);
    }
    auto xAt = [&](double t) { return tableAt(columnTimes, columnX, t); };
    const double tFirst = columnTimes.front(), tLast = columnTimes.back(), nowX = xAt(now);
    constexpr int kPieces = 120;
    double top = -(grid.headerHeight + grid.rows * grid.cellHeight);
    for (const auto& strip : strips) {
      const double bandTop = top - kClear / grid.scale, bandBottom = bandTop - kBand / grid.scale, middle = (bandTop + bandBottom) / 2;
      f.labels.push_back({plane.at(grid.labelWidth / 2, middle), strip.name, f.theme.foreground, kHeaderSize, 5, true});
      double least = 1e300, most = -1e300;
      for (int k = 0; k <= kPieces && strip.name == "zoom"; ++k) {
        const double z = std::log(std::max(strip.value(tFirst + (tLast - tFirst) * k / kPieces), 1e-9));
        least = std::min(least, z), most = std::max(most, z);
      }
      std::vector<Point> curve;
      for (int k = 0; k < kPieces; ++k) {
        const double ta = tFirst + (tLast - tFirst) * k / kPieces, tb = tFirst + (tLast - tFirst) * (k + 1) / kPieces, tm = (ta + tb) / 2;
        Rgb colour = f.theme.faint;
        if (strip.name == "colour") {
          const auto v = sampled.colourTrack()->value(tm);
          colour = {std::clamp(v.x(), 0.0, 1.0), std::clamp(v.y(), 0.0, 1.0), std::clamp(v.z(), 0.0, 1.0)};
        } else if (strip.name == "light") {
          const double light = std::clamp(strip.value(tm), 0.0, 1.0);
          colour = {light, light, light};
        }
        // Each piece a little over the next, so that no seam shows between them.
        const double tEnd = std::min(tLast, tb + 0.3 * (tb - ta));
        f.lines.push_back({{plane.at(xAt(ta), middle), plane.at(xAt(tEnd), middle)}, colour, kBand, 1});
        if (strip.name == "zoom") {
          // The zoom drawn over its band on a log scale, least at the bottom.
          const double z = std::log(std::max(strip.value(ta), 1e-9)), share = most - least > 1e-12 ? (z - least) / (most - least) : 0.5;
          curve.push_back(plane.at(xAt(ta), bandBottom + (2 + share * (kBand - 4)) / grid.scale) + toViewer);
        }
      }
      if (!curve.empty()) {
        const double z = std::log(std::max(strip.value(tLast), 1e-9)), share = most - least > 1e-12 ? (z - least) / (most - least) : 0.5;
        curve.push_back(plane.at(xAt(tLast), bandBottom + (2 + share * (kBand - 4)) / grid.scale) + toViewer);
        f.lines.push_back({curve, f.theme.foreground, 2.5, 1});
      }
      if (strip.name == "light") {
        // Edges, so that full light shows on a white page.
        for (double edge : {bandTop, bandBottom}) {
          f.lines.push_back({{plane.at(xAt(tFirst), edge), plane.at(xAt(tLast), edge)}, fade(f.theme.foreground, f.theme, 0.6), 1.5, 1});
        }
      }
      // Now, across the band on a halo of the background.
      const std::vector<Point> halo = {plane.at(nowX, bandTop + 5 / grid.scale) + 2.0 * toViewer, plane.at(nowX, bandBottom - 5 / grid.scale) + 2.0 * toViewer};
      const std::vector<Point> mark = {plane.at(nowX, bandTop + 4 / grid.scale) + 4.0 * toViewer, plane.at(nowX, bandBottom - 4 / grid.scale) + 4.0 * toViewer};
      f.lines.push_back({halo, f.theme.background, 7, 1});
      f.lines.push_back({mark, f.theme.foreground, 3, 1});
      if (strip.numbers) {
        const double y = bandBottom - (kClear + 4 + 0.5 * lineStep(kReadoutSize, kReadoutLine)) / grid.scale;
        for (std::size_t c = 0; c < poses.size(); ++c) {
          f.labels.push_back({plane.at(columnX[c], y), stripNumber(strip, poses[c].t), f.theme.foreground, kReadoutSize, 2, true});
        }
      }
      top -= stripPixels(strip) / grid.scale;
    }
  }

  const Point corner0 = plane.at(0, 0), corner1 = plane.at(grid.width(), -grid.height());
  f.framing.direction = direction, f.framing.viewUp = plane.up;
  f.framing.fit = {corner0, corner1, plane.at(0, -grid.height()), plane.at(grid.width(), 0)};
  f.framing.margin = 0.005;
  return f;
}

}  // namespace quatviz::viz
