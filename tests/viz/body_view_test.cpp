// The body view: bodies that fill their cells, labelled rows and the poses each lesson needs.
#include <gmock/gmock.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "lessons.hpp"
#include "quatviz/conversions.hpp"
#include "quatviz/shape.hpp"
#include "quatviz/viz/layout.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::viz {
namespace {

Scene lesson(const std::string& name) { return loadScene(std::filesystem::path(QUATVIZ_SCENE_DIR) / (name + ".json")); }

bool listsBody(const Scene& scene) { return std::find(scene.views.begin(), scene.views.end(), ViewKind::Body) != scene.views.end(); }

/// A body of the figure: its meshes (hull and marks, drawn one after the other) and where its
/// pickable sample says it is.
struct Body {
  std::vector<const Mesh*> meshes;
  Point centre;
  int method = -1;
  double t = 0;
};

/// The bodies of a body figure: one pickable sample per body, at its centre; a body's meshes are
/// the pair whose vertices lie nearest that centre.
std::vector<Body> bodies(const Figure& f) {
  std::vector<Body> out;
  for (const auto& s : f.samples) out.push_back({{}, s.position, s.method, s.t});
  for (std::size_t i = 0; i + 1 < f.meshes.size(); i += 2) {
    Point mean = Point::Zero();
    for (const auto& v : f.meshes[i].vertices) mean += v;
    mean /= double(std::max<std::size_t>(f.meshes[i].vertices.size(), 1));
    auto nearest = std::min_element(out.begin(), out.end(), [&](const Body& a, const Body& b) {
      return (a.centre - mean).norm() < (b.centre - mean).norm();
    });
    if (nearest == out.end()) break;
    nearest->meshes.push_back(&f.meshes[i]);
    nearest->meshes.push_back(&f.meshes[i + 1]);
  }
  return out;
}

/// The projected box of a body on the page: {width, height}.
std::pair<double, double> projectedSize(const Body& body, const ScreenProjection& project) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const Mesh* m : body.meshes) {
    for (const auto& v : m->vertices) {
      const auto p = project(v);
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
  }
  return {x1 - x0, y1 - y0};
}

/// The grid's pitch on the page: the least distance between neighbouring bodies' centres across
/// and down (a cell is one pitch wide and one pitch high).
std::pair<double, double> cellSize(const std::vector<Body>& all, const ScreenProjection& project) {
  std::vector<double> xs, ys;
  for (const auto& b : all) {
    const auto p = project(b.centre);
    xs.push_back(p.x), ys.push_back(p.y);
  }
  // Bodies sit a little off their cells' centres (each centred by its own height): steps under a
  // fifth of the largest are within a cell.
  auto pitch = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    double largest = 0, least = 1e300;
    for (std::size_t i = 1; i < v.size(); ++i) largest = std::max(largest, v[i] - v[i - 1]);
    for (std::size_t i = 1; i < v.size(); ++i) {
      if (v[i] - v[i - 1] > std::max(1.0, 0.2 * largest)) least = std::min(least, v[i] - v[i - 1]);
    }
    return least;
  };
  return {pitch(xs), pitch(ys)};
}

/// Raw lerp scales the body by |q|^2 and matrix interpolation squashes it: those bodies are small
/// on purpose.
bool drawnAtFullSize(const Figure& f, const Body& b) {
  if (b.method < 0) return true;
  const std::string& name = f.methods[static_cast<std::size_t>(b.method)];
  return name != "lerp" && name != "matrix";
}

TEST(BodyView, EveryBodyFillsItsCellAtSlideSize) {
  int checked = 0;
  for (const auto& file : test::lessons()) {
    const Scene scene = loadScene(file);
    if (!listsBody(scene)) continue;
    const SampledScene sampled(scene);
    const Figure f = buildBodyFigure(sampled, ViewOptions::of(scene, 1024.0 / 768.0));
    const FigureLayout layout = layoutFigure(f, 1024, 768);
    const ScreenProjection project(layout.camera, layout.plot);
    const auto all = bodies(f);
    ASSERT_GE(all.size(), 2u) << file.stem();
    const auto [cw, ch] = cellSize(all, project);
    const double side = std::min(cw, ch);
    ASSERT_LT(side, 1e299) << file.stem();
    for (const auto& b : all) {
      ASSERT_EQ(b.meshes.size(), 2u) << file.stem() << ": a body at t = " << b.t;
      if (!drawnAtFullSize(f, b)) continue;
      const auto [w, h] = projectedSize(b, project);
      EXPECT_GE(std::max(w, h), 0.6 * side) << file.stem() << ": the body at t = " << b.t << " is " << std::max(w, h)
                                            << " px in a cell of " << cw << " x " << ch;
      // Within its cell: it does not reach into the neighbour's.
      EXPECT_LE(w, 1.05 * cw) << file.stem();
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(BodyView, RowsAreLabelledAndNoTextOverlaps) {
  for (const auto& file : test::lessons()) {
    const Scene scene = loadScene(file);
    if (!listsBody(scene)) continue;
    const SampledScene sampled(scene);
    for (const auto& [w, h] : {std::pair{1024, 768}, {640, 480}, {1600, 1200}, {3840, 2160}}) {
      const Figure f = buildBodyFigure(sampled, ViewOptions::of(scene, double(w) / h));
      const FigureLayout layout = layoutFigure(f, w, h);
      EXPECT_THAT(layoutProblems(f, layout), testing::IsEmpty()) << file.stem() << " at " << w << "x" << h;
      EXPECT_THAT(layout.dropped, testing::IsEmpty()) << file.stem() << " at " << w << "x" << h;
      // Every method drawn names its row: its name is on the page, left of its bodies.
      const ScreenProjection project(layout.camera, layout.plot);
      const auto all = bodies(f);
      const auto pitch = cellSize(all, project);
      for (const auto& b : all) {
        if (b.method < 0) continue;
        const std::string& name = f.methods[static_cast<std::size_t>(b.method)];
        const auto p = project(b.centre);
        // Left of its row, or (many methods side by side) over its column.
        const bool named = std::any_of(layout.texts.begin(), layout.texts.end(), [&](const PageText& t) {
          if (t.text.find(name) == std::string::npos) return false;
          const bool leftOfRow = t.box.right() < p.x && t.box.y < p.y + pitch.second / 2 && t.box.bottom() > p.y - pitch.second / 2;
          const bool overColumn = t.box.bottom() < p.y && std::abs(t.box.x + t.box.width / 2 - p.x) < 2;
          return leftOfRow || overColumn;
        });
        EXPECT_TRUE(named) << file.stem() << ": no row label for " << name << " at " << w << "x" << h;
      }
    }
  }
}

/// The headers of the poses: each over its column (or, where many methods stand side by side,
/// left of its row), centred on it.
TEST(BodyView, HeadersSitOverTheirColumns) {
  for (const auto& file : test::lessons()) {
    const Scene scene = loadScene(file);
    if (!listsBody(scene)) continue;
    const SampledScene sampled(scene);
    const Figure f = buildBodyFigure(sampled, ViewOptions::of(scene, 4.0 / 3.0));
    const FigureLayout layout = layoutFigure(f, 1200, 900);
    const ScreenProjection project(layout.camera, layout.plot);
    const auto all = bodies(f);
    const auto pitch = cellSize(all, project);
    double top = 1e300, left = 1e300;
    std::vector<double> columns, rows;
    for (const auto& b : all) {
      const auto p = project(b.centre);
      top = std::min(top, p.y), left = std::min(left, p.x);
      columns.push_back(p.x), rows.push_back(p.y);
    }
    auto offset = [](const std::vector<double>& v, double x) {
      return std::abs(*std::min_element(v.begin(), v.end(), [&](double a, double b) { return std::abs(a - x) < std::abs(b - x); }) - x);
    };
    int headers = 0;
    for (const auto& t : layout.texts) {
      if (t.text.rfind("t = ", 0) != 0 || t.box.y < layout.plot.y) continue;
      if (t.box.right() < left) {
        EXPECT_LT(offset(rows, t.box.y + t.box.height / 2), 0.3 * pitch.second) << file.stem() << ": '" << t.text << "'";
      } else {
        ASSERT_LT(t.box.bottom(), top) << file.stem() << ": '" << t.text << "' is neither over the bodies nor left of them";
        EXPECT_LT(offset(columns, t.box.x + t.box.width / 2), 2.0) << file.stem() << ": '" << t.text << "'";
      }
      ++headers;
    }
    EXPECT_GE(headers, 2) << file.stem();
  }
}

/// The lesson's events as columns, found from the samples.
TEST(BodyView, GimbalLockColumnIsWhereTheMiddleAngleReaches90) {
  const Scene scene = lesson("gimbal-lock");
  const SampledScene sampled(scene);
  const Figure f = buildBodyFigure(sampled, ViewOptions::of(scene, 4.0 / 3.0));
  std::vector<double> times;
  for (const auto& b : bodies(f)) times.push_back(b.t);
  // fixed:XYZ from y = 60 to 120: y = 90 at t = 0.5, found from the samples, not the scene.
  const bool found = std::any_of(times.begin(), times.end(), [](double t) { return std::abs(t - 0.5) < 0.02; });
  EXPECT_TRUE(found);
  const bool named = std::any_of(f.labels.begin(), f.labels.end(), [](const Label& l) { return l.text.find("lock") != std::string::npos; });
  EXPECT_TRUE(named);
}

TEST(BodyView, MatrixCollapseColumnIsWhereTheDeterminantIsLeast) {
  Scene scene = lesson("matrix-collapse");
  scene.time = 0;  // not the event's time: the column comes from the determinant
  const SampledScene sampled(scene);
  const Figure f = buildBodyFigure(sampled, ViewOptions::of(scene, 4.0 / 3.0));
  bool found = false;
  for (const auto& b : bodies(f)) {
    if (std::abs(b.t - 0.5) < 0.02 && f.methods[static_cast<std::size_t>(b.method)] == "matrix") {
      found = true;
      // Flattened onto the z axis: every vertex of the body on one line.
      for (const Mesh* m : b.meshes)
        for (const auto& v : m->vertices) EXPECT_NEAR((v - b.centre).head<2>().norm(), 0, 0.05);
    }
  }
  EXPECT_TRUE(found);
}

TEST(BodyView, LongWayHasTheShortWayBeside) {
  const Scene scene = lesson("long-way");
  const SampledScene sampled(scene);
  const Figure f = buildBodyFigure(sampled, ViewOptions::of(scene, 4.0 / 3.0));
  const bool shortRow = std::any_of(f.labels.begin(), f.labels.end(), [](const Label& l) { return l.text.find("short way") != std::string::npos; });
  EXPECT_TRUE(shortRow);
  // At t = 0.5 slerp is drawn twice: once turned by the long arc, once by the short one.
  const Point first = aircraftVertices({}).col(0);
  auto turnedBy = [&](const Body& b, const Quaternion<double>& q) {
    const Point drawn = (b.meshes[0]->vertices[0] - b.centre).normalized();
    return (drawn - (matrixFromQuaternion(q) * first).normalized()).norm() < 1e-9;
  };
  int shortBodies = 0, longBodies = 0;
  for (const auto& b : bodies(f)) {
    if (b.method != 0 || std::abs(b.t - 0.5) > 1e-9) continue;
    shortBodies += turnedBy(b, sceneTrack(scene, Method::parse("slerp"), Arc::Shortest).value(0.5));
    longBodies += turnedBy(b, sceneTrack(scene, Method::parse("slerp"), Arc::Longest).value(0.5));
  }
  EXPECT_EQ(shortBodies, 1);
  EXPECT_EQ(longBodies, 1);
}

TEST(BodyView, CoincidentMethodsShareOneRow) {
  const Scene scene = lesson("gimbal-lock");  // fixed:XYZ is euler:ZYX
  const Figure f = buildBodyFigure(SampledScene(scene), ViewOptions::of(scene, 4.0 / 3.0));
  const bool together = std::any_of(f.labels.begin(), f.labels.end(), [](const Label& l) { return l.text.find("euler:ZYX") != std::string::npos; });
  EXPECT_TRUE(together);
  for (const auto& b : bodies(f)) EXPECT_NE(f.methods[static_cast<std::size_t>(b.method)], "euler:ZYX");
}

TEST(BodyView, BodyAxesUseTheAxisColoursAndNoMethodColour) {
  const Scene scene = lesson("gimbal-lock");
  for (const Theme& theme : {Theme::light(), Theme::dark()}) {
    ViewOptions options = ViewOptions::of(scene, 4.0 / 3.0);
    options.theme = theme;
    const Figure f = buildBodyFigure(SampledScene(scene), options);
    int axes = 0;
    for (const auto& line : f.lines) {
      for (int a = 0; a < 3; ++a) axes += line.colour == axisColour(a, theme);
      if (line.method < 0) {
        for (const auto& style : methodStyles(scene.methods, theme)) EXPECT_FALSE(line.colour == style.colour);
      }
    }
    EXPECT_GT(axes, 0);
  }
}

/// The pages a figure is drawn on: slides from 640 x 480 to 3840 x 2160, and the window's docks
/// (wide, tall, square) with its least text size of 11 pixels.
struct Page {
  int width, height;
  double minText;
  /// The window's font in pixels (its text that size whatever the dock's), or 0.
  double textPixels = 0;
};
constexpr Page kPages[] = {{640, 480, 0},        {1024, 768, 0},       {1600, 1200, 0},      {3840, 2160, 0},
                           {540, 500, 11},       {420, 700, 11},       {900, 380, 11},       {700, 560, 11},
                           {1100, 620, 11},      {540, 500, 11, 12},   {420, 700, 11, 12},   {900, 380, 11, 12},
                           {700, 790, 11, 12},   {1100, 620, 11, 12},  {760, 900, 11, 13.3},
                           // The window's centre and docks at 1600 x 1000, at its font of 13 pixels.
                           {708, 789, 11, 13},   {480, 741, 11, 13},   {480, 716, 11, 13},   {480, 666, 11, 13}};
/// Where the window shows the gimbal view besides: the centre and the docks at 1024 x 640, a dock
/// at 1600 x 1000 and the centre at 3840 x 2160 (where the window's text is small beside the
/// gimbals and the layout's room between texts is large).
constexpr Page kGimbalWindowPages[] = {{449, 429, 11, 13}, {307, 381, 11, 13}, {307, 356, 11, 13}, {480, 641, 11, 13}, {2230, 1940, 11, 13}};

ViewOptions optionsFor(const Scene& scene, const Page& page) {
  ViewOptions o = ViewOptions::of(scene, double(page.width) / page.height);
  o.pageHeight = page.height, o.minTextPixels = page.minText;
  if (page.textPixels > 0) o.textPixels = page.textPixels;
  return o;
}

FigureLayout layoutFor(const Figure& f, const Page& page) {
  LayoutOptions options;
  options.minTextPixels = page.minText;
  if (page.textPixels > 0) options.textPixels = page.textPixels;
  return layoutFigure(f, page.width, page.height, options);
}

/// What makes the laid-out figure unfit, but for text smaller than a share of the page: the window
/// draws its text at its font's size whatever the size of the dock.
std::vector<std::string> problems(const Figure& f, const FigureLayout& layout, const Page& page) {
  std::vector<std::string> out;
  for (auto& p : layoutProblems(f, layout)) {
    if (page.textPixels == 0 || p.find("under 1.8 %") == std::string::npos) out.push_back(std::move(p));
  }
  return out;
}

/// The labels the layout could not put where the figure put them (centred on their anchors): a
/// label moved beside its anchor lands on a neighbour's cell or another row's body.
std::vector<std::string> movedLabels(const Figure& f, const FigureLayout& layout) {
  const ScreenProjection project(layout.camera, layout.plot);
  std::vector<std::string> out;
  std::vector<bool> used(layout.texts.size(), false);
  for (const auto& label : f.labels) {
    if (!label.centred) continue;
    const auto anchor = project(label.position);
    bool found = false;
    for (std::size_t i = 0; i < layout.texts.size() && !found; ++i) {
      const PageText& t = layout.texts[i];
      if (used[i] || t.text != label.text) continue;
      if (std::abs(t.box.x + t.box.width / 2 - anchor.x) < 1.5 && std::abs(t.box.y + t.box.height / 2 - anchor.y) < 0.3 * t.box.height) {
        used[i] = true, found = true;
      }
    }
    if (!found) out.push_back(label.text);
  }
  return out;
}

std::string pageName(const Page& p) {
  return std::to_string(p.width) + "x" + std::to_string(p.height) + (p.textPixels > 0 ? " (window, its font)" : p.minText > 0 ? " (window)" : "");
}

TEST(BodyView, FillsThePageAndNoTextOverlapsOnEveryPageAndDock) {
  int checked = 0;
  for (const auto& file : test::lessons()) {
    const Scene scene = loadScene(file);
    if (!listsBody(scene)) continue;
    const SampledScene sampled(scene);
    for (const Page& page : kPages) {
      const Figure f = buildBodyFigure(sampled, optionsFor(scene, page));
      const FigureLayout layout = layoutFor(f, page);
      // Every text in its own place on the page, none left out, none overlapping another.
      EXPECT_THAT(problems(f, layout, page), testing::IsEmpty()) << file.stem() << " at " << pageName(page);
      EXPECT_THAT(layout.dropped, testing::IsEmpty()) << file.stem() << " at " << pageName(page);
      // And each where the figure put it: none moved over a neighbour's cell.
      EXPECT_THAT(movedLabels(f, layout), testing::IsEmpty()) << file.stem() << " at " << pageName(page);
      // Each body as large as its cell allows: 60 % of its smaller side on a slide; in the window's
      // docks, where text of 11 pixels takes more of each cell, 45 % (a third with seven methods).
      const double share = page.minText == 0 ? 0.6 : scene.methods.size() > 4 ? 0.35 : 0.45;
      const ScreenProjection project(layout.camera, layout.plot);
      const auto all = bodies(f);
      const auto [cw, ch] = cellSize(all, project);
      const double side = std::min(cw, ch);
      for (const auto& b : all) {
        if (!drawnAtFullSize(f, b)) continue;
        const auto [w, h] = projectedSize(b, project);
        EXPECT_GE(std::max(w, h), share * side) << file.stem() << " at " << pageName(page) << ": the body at t = " << b.t << " is "
                                              << std::max(w, h) << " px in a cell of " << cw << " x " << ch;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 400);
}

/// The page texts whose centres lie within `dy` of height y.
std::vector<const PageText*> textsLevelWith(const FigureLayout& layout, double y, double dy) {
  std::vector<const PageText*> out;
  for (const auto& t : layout.texts) {
    if (std::abs(t.box.y + t.box.height / 2 - y) < dy) out.push_back(&t);
  }
  return out;
}

const PageText* textCalled(const FigureLayout& layout, const std::string& text) {
  for (const auto& t : layout.texts)
    if (t.text == text) return &t;
  return nullptr;
}

TEST(BodyView, TracksHaveNamedStripsAndTheirNumbersAreTheTracksValuesAtEachColumn) {
  const Scene scene = lesson("keyframed-tracks");
  const SampledScene sampled(scene);
  for (const Page& page : {kPages[1], kPages[4], kPages[6]}) {
    const Figure f = buildBodyFigure(sampled, optionsFor(scene, page));
    const FigureLayout layout = layoutFor(f, page);
    const ScreenProjection project(layout.camera, layout.plot);
    // The columns: where the bodies are across the page, and their times.
    std::vector<std::pair<double, double>> columns;  // {x, t}
    double lowest = 0;
    for (const auto& b : bodies(f)) {
      const auto p = project(b.centre);
      lowest = std::max(lowest, p.y);
      if (std::none_of(columns.begin(), columns.end(), [&](const auto& c) { return std::abs(c.first - p.x) < 2; })) columns.push_back({p.x, b.t});
    }
    ASSERT_EQ(columns.size(), 4u) << pageName(page);
    const PageText* colour = textCalled(layout, "colour");
    const PageText* light = textCalled(layout, "light");
    const PageText* zoom = textCalled(layout, "zoom");
    ASSERT_TRUE(colour && light && zoom) << pageName(page);
    // The strips under the bodies, in that order.
    EXPECT_GT(colour->box.y, lowest);
    EXPECT_LT(colour->box.bottom(), light->box.y);
    EXPECT_LT(light->box.bottom(), zoom->box.y);
    // The numbers of a strip: under its name's band, one under each column, each the track's
    // value at the column's time to the digits written.
    auto numbersOf = [&](const PageText* name, double below) {
      std::vector<const PageText*> out;
      for (const auto& t : layout.texts) {
        if (t.box.y > name->box.y && t.box.bottom() < below && t.box.x > name->box.right()) out.push_back(&t);
      }
      return out;
    };
    auto check = [&](const std::vector<const PageText*>& numbers, const std::function<double(double)>& value, const std::string& prefix) {
      ASSERT_EQ(numbers.size(), columns.size()) << pageName(page);
      for (const auto& [x, t] : columns) {
        const auto n = std::find_if(numbers.begin(), numbers.end(), [&](const PageText* p) { return std::abs(p->box.x + p->box.width / 2 - x) < 2; });
        ASSERT_NE(n, numbers.end()) << "no number under the column at t = " << t;
        ASSERT_EQ((*n)->text.rfind(prefix, 0), 0u) << (*n)->text;
        const std::string digits = (*n)->text.substr(prefix.size());
        const auto dot = digits.find('.');
        const double written = std::stod(digits), half = 0.5 * std::pow(10.0, -(dot == std::string::npos ? 0.0 : double(digits.size() - dot - 1)));
        EXPECT_LE(std::abs(written - value(t)), half + 1e-9) << "'" << (*n)->text << "' at t = " << t << " for " << value(t);
      }
    };
    check(numbersOf(light, zoom->box.y), [&](double t) { return sampled.lightTrack()->value(t); }, "");
    check(numbersOf(zoom, layout.plot.bottom() + 1), [&](double t) { return sampled.zoomAt(t); }, "×");
    // The zoom halfway is 1.41 (log space), written under the key at t = 1.
    EXPECT_TRUE(std::any_of(layout.texts.begin(), layout.texts.end(), [](const PageText& t) { return t.text == "×1.41"; }));
    // The colour strip painted in the track's colours, from the first to the last.
    auto painted = [&](double t) {
      const auto v = sampled.colourTrack()->value(t);
      return std::any_of(f.lines.begin(), f.lines.end(), [&](const Polyline& l) {
        return l.width >= 10 && std::abs(l.colour.r - v.x()) < 0.03 && std::abs(l.colour.g - v.y()) < 0.03 && std::abs(l.colour.b - v.z()) < 0.03;
      });
    };
    EXPECT_TRUE(painted(0.005));
    EXPECT_TRUE(painted(1.0));
    EXPECT_TRUE(painted(1.995));
    // Now marked on each strip: a line across the bands at now's place between the columns.
    std::vector<std::pair<double, double>> byTime = columns;
    std::sort(byTime.begin(), byTime.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    const double nowX = byTime[2].first;  // t = 1.4 is a column
    int marks = 0;
    for (const auto& l : f.lines) {
      if (l.points.size() != 2 || !(l.colour == f.theme.foreground)) continue;
      const auto a = project(l.points[0]), b = project(l.points[1]);
      if (std::abs(a.x - nowX) < 1 && std::abs(b.x - nowX) < 1 && a.y > lowest && b.y > lowest) ++marks;
    }
    EXPECT_EQ(marks, 3) << pageName(page);
  }
}

TEST(BodyView, BarsSayWhatTheyMeasure) {
  for (const auto& file : test::lessons()) {
    const Scene scene = loadScene(file);
    if (!listsBody(scene)) continue;
    const SampledScene sampled(scene);
    const Figure f = buildBodyFigure(sampled, ViewOptions::of(scene, 4.0 / 3.0));
    const FigureLayout layout = layoutFigure(f, 1200, 900);
    const PageText* said = textCalled(layout, "turned so far");
    ASSERT_NE(said, nullptr) << file.stem();
    // Beside the bars, left of the bodies, with the full scale under it.
    const auto level = textsLevelWith(layout, said->box.y + said->box.height * 1.8, said->box.height);
    // (With the methods across the page, beside the first row of poses: the full bar's scale.)
    EXPECT_TRUE(std::any_of(level.begin(), level.end(), [](const PageText* t) {
      return (t->text.rfind("of ", 0) == 0 || t->text.rfind("full bar ", 0) == 0) && t->text.ends_with("°");
    }))
        << file.stem();
  }
}

/// The angle (degrees) a track turns the body through from t0 to t: its path length, from core's
/// rotation distance between fine samples.
double angleTurned(const std::function<Quaternion<double>(double)>& q, double t0, double t) {
  constexpr int kSteps = 4000;
  double sum = 0;
  std::optional<Quaternion<double>> previous;
  for (int k = 0; k <= kSteps; ++k) {
    const Quaternion<double> s = q(t0 + (t - t0) * k / kSteps);
    if (s.norm() < 1e-9) continue;
    if (previous) sum += rotationDistance(*previous, s.normalized()).degrees();
    previous = s.normalized();
  }
  return sum;
}

/// Whether `text` is a number of degrees `expected` to the digits it shows (after `prefix`).
bool statesDegrees(const std::string& text, const std::string& prefix, double expected) {
  if (text.rfind(prefix, 0) != 0) return false;
  const std::string digits = text.substr(prefix.size(), text.find("°") - prefix.size());
  const auto dot = digits.find('.');
  const double half = 0.5 * std::pow(10.0, -(dot == std::string::npos ? 0.0 : double(digits.find_first_not_of("0123456789", dot + 1) - dot - 1)));
  return std::abs(std::stod(digits) - expected) <= half + 0.05;
}

TEST(BodyView, EveryTurnItStatesIsTheMethodsPathLength) {
  int checked = 0;
  for (const auto& file : test::lessons()) {
    const Scene scene = loadScene(file);
    if (!listsBody(scene)) continue;
    const SampledScene sampled(scene);
    const double t0 = scene.keys.front().time, t1 = scene.keys.back().time;
    // Each method's path, and slerp the other way round where the lesson shows it.
    auto trackOf = [&](int method, bool otherArc) -> std::function<Quaternion<double>(double)> {
      if (otherArc) {
        const Arc other = scene.arc == Arc::Longest ? Arc::Shortest : Arc::Longest;
        return [&sampled, other](double t) { return sampled.track(Method{}, other).sample(t).q; };
      }
      return [&sampled, method](double t) { return sampled.at(static_cast<std::size_t>(method), t).q; };
    };
    double most = 0;
    for (std::size_t m = 0; m < sampled.paths().size(); ++m) {
      if (sampled.paths()[m].method.kind != MethodKind::Matrix) most = std::max(most, angleTurned(trackOf(int(m), false), t0, t1));
    }
    if (scene.showLongWay && scene.keys.size() == 2) most = std::max(most, angleTurned(trackOf(0, true), t0, t1));
    for (const Page& page : {kPages[1], kPages[4], kPages[9], kPages[15], kPages[16], kPages[17]}) {
      const Figure f = buildBodyFigure(sampled, optionsFor(scene, page));
      const FigureLayout layout = layoutFor(f, page);
      const ScreenProjection project(layout.camera, layout.plot);
      const auto all = bodies(f);
      // Slerp the other way round: its row (or its column, the methods across the page) named so.
      auto isOtherArc = [&](double x, double y, double pitch) {
        return std::any_of(layout.texts.begin(), layout.texts.end(), [&](const PageText& t) {
          if (t.text != "the long way" && t.text != "the short way") return false;
          const bool row = t.box.right() < x && std::abs(t.box.y + t.box.height / 2 - y) < pitch / 2;
          const bool column = t.box.bottom() < y && std::abs(t.box.x + t.box.width / 2 - x) < 2;
          return row || column;
        });
      };
      const double pitch = cellSize(all, project).second;
      std::vector<std::string> stated = f.notes;
      for (const auto& t : layout.texts) stated.push_back(t.text);
      for (const auto& t : layout.texts) {
        const double y = t.box.y + t.box.height / 2;
        if (t.text.rfind("of ", 0) == 0 && t.text.ends_with("°")) {
          // A row's total, beside its bars (under the row's centre): the nearest row above it.
          const Body* row = nullptr;
          for (const auto& b : all) {
            const auto p = project(b.centre);
            if (p.x > t.box.right() && p.y < y && (!row || p.y > project(row->centre).y)) row = &b;
          }
          ASSERT_NE(row, nullptr) << file.stem();
          const double rowY = project(row->centre).y;
          const double total = angleTurned(trackOf(row->method, scene.showLongWay && isOtherArc(project(row->centre).x, rowY, pitch)), t0, t1);
          EXPECT_TRUE(statesDegrees(t.text, "of ", total)) << file.stem() << " at " << pageName(page) << ": '" << t.text << "' for "
                                                           << f.methods[static_cast<std::size_t>(row->method)] << ", which turns " << total << "°";
          ++checked;
        }
      }
      // The bars' scale: the most any row turns, said in the notes or under the grid.
      for (const auto& text : stated) {
        for (const std::string key : {"full bar = ", "full bar "}) {
          const auto at = text.find(key);
          if (at == std::string::npos) continue;
          EXPECT_TRUE(statesDegrees(text.substr(at), key, most)) << file.stem() << " at " << pageName(page) << ": '" << text << "', the most turned " << most;
          ++checked;
          break;
        }
      }
      // Under each body, where it says so, how far it has turned by its time.
      if (scene.gimbal || scene.showProducts || scene.keys.size() > 2) continue;
      for (const auto& b : all) {
        if (b.method < 0 || sampled.paths()[static_cast<std::size_t>(b.method)].method.kind == MethodKind::Matrix) continue;
        const auto p = project(b.centre);
        const PageText* under = nullptr;
        for (const auto& t : layout.texts) {
          if (std::abs(t.box.x + t.box.width / 2 - p.x) < 2 && t.box.y > p.y && (!under || t.box.y < under->box.y)) under = &t;
        }
        if (!under || under->text.find("°") == std::string::npos) continue;
        const std::string first = under->text.substr(0, under->text.find("°"));
        const double turned = angleTurned(trackOf(b.method, scene.showLongWay && isOtherArc(p.x, p.y, pitch)), t0, b.t);
        EXPECT_TRUE(statesDegrees(first, "", turned)) << file.stem() << " at " << pageName(page) << ": '" << under->text << "' at t = " << b.t
                                                      << " for " << f.methods[static_cast<std::size_t>(b.method)] << ", which has turned " << turned << "°";
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(BodyView, SingularMatrixIsSaidToFlattenTheBodyAndHasNoTurnBar) {
  const Scene scene = lesson("matrix-collapse");  // at t = 0.5 M = diag(0, 0, 1)
  const SampledScene sampled(scene);
  const Figure f = buildBodyFigure(sampled, ViewOptions::of(scene, 4.0 / 3.0));
  const FigureLayout layout = layoutFigure(f, 1200, 900);
  const ScreenProjection project(layout.camera, layout.plot);
  const auto matrix = std::find(f.methods.begin(), f.methods.end(), "matrix") - f.methods.begin();
  bool seen = false;
  for (const auto& b : bodies(f)) {
    if (b.method != matrix || std::abs(b.t - 0.5) > 1e-9) continue;
    seen = true;
    // Under it, in its column: det M 0 and what that does to the body; no angle turned.
    const auto p = project(b.centre);
    std::vector<std::string> under;
    for (const auto& t : layout.texts) {
      if (std::abs(t.box.x + t.box.width / 2 - p.x) < 2 && t.box.y > p.y && t.box.y < p.y + 200) under.push_back(t.text);
    }
    EXPECT_THAT(under, testing::Contains("det M 0"));
    EXPECT_THAT(under, testing::Contains("flattened"));
  }
  EXPECT_TRUE(seen);
  for (const auto& l : f.labels) {
    EXPECT_EQ(l.text.find("identity"), std::string::npos) << l.text;
    EXPECT_EQ(l.text.find("rotation"), std::string::npos) << l.text;
  }
}

/// The centre lines of a gimbal figure's rings (tori of 72 x 8 vertices), projected on the page.
std::vector<std::vector<std::pair<double, double>>> projectedRings(const Figure& f, const ScreenProjection& project) {
  std::vector<std::vector<std::pair<double, double>>> rings;
  for (const auto& m : f.meshes) {
    if (m.vertices.size() != 72 * 8) continue;
    std::vector<std::pair<double, double>> ring;
    for (std::size_t i = 0; i < 72; ++i) {
      Point centre = Point::Zero();
      for (std::size_t j = 0; j < 8; ++j) centre += m.vertices[i * 8 + j] / 8.0;
      const auto p = project(centre);
      ring.push_back({p.x, p.y});
    }
    ring.push_back(ring.front());
    rings.push_back(std::move(ring));
  }
  return rings;
}

/// Whether the segment from a to b passes through the rectangle r.
bool crosses(const Rect& r, std::pair<double, double> a, std::pair<double, double> b) {
  for (int k = 0; k <= 32; ++k) {
    const double s = k / 32.0, x = a.first + (b.first - a.first) * s, y = a.second + (b.second - a.second) * s;
    if (x >= r.x && x <= r.right() && y >= r.y && y <= r.bottom()) return true;
  }
  return false;
}

TEST(GimbalView, NoLabelLiesOnARing) {
  int rings = 0;
  for (const std::string name : {"gimbal-lock", "euler-vs-fixed", "default"}) {
    const Scene scene = lesson(name);
    const SampledScene sampled(scene);
    std::vector<Page> pages(std::begin(kPages), std::end(kPages));
    pages.insert(pages.end(), std::begin(kGimbalWindowPages), std::end(kGimbalWindowPages));
    for (const Page& page : pages) {
      const Figure f = buildGimbalFigure(sampled, optionsFor(scene, page));
      const FigureLayout layout = layoutFor(f, page);
      EXPECT_THAT(problems(f, layout, page), testing::IsEmpty()) << name << " at " << pageName(page);
      EXPECT_THAT(layout.dropped, testing::IsEmpty()) << name << " at " << pageName(page);
      EXPECT_THAT(movedLabels(f, layout), testing::IsEmpty()) << name << " at " << pageName(page);
      const ScreenProjection project(layout.camera, layout.plot);
      const auto all = projectedRings(f, project);
      // The gimbals as large as the page allows: the outer rings a good part of their share.
      double tallest = 0;
      for (const auto& ring : all) {
        double y0 = 1e300, y1 = -1e300, x0 = 1e300, x1 = -1e300;
        for (const auto& [x, y] : ring) y0 = std::min(y0, y), y1 = std::max(y1, y), x0 = std::min(x0, x), x1 = std::max(x1, x);
        tallest = std::max(tallest, std::max(y1 - y0, x1 - x0));
      }
      const double gimbals = double(all.size()) / 3;
      EXPECT_GT(tallest, 0.3 * std::min(layout.plot.width / gimbals, layout.plot.height)) << name << " at " << pageName(page);
      for (const auto& ring : all) {
        ++rings;
        for (const auto& t : layout.texts) {
          if (!t.box.inside(layout.plot)) continue;  // the title, notes, legend and caption
          for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
            if (crosses(t.box, ring[i], ring[i + 1])) {
              ADD_FAILURE() << name << " at " << pageName(page) << ": '" << t.text << "' lies on a ring";
              break;
            }
          }
        }
      }
    }
  }
  EXPECT_GT(rings, 100);
}

TEST(GimbalView, ALockOnTheLastKeyHasNoAfterTheSameAsAtTheLock) {
  Scene scene = parseScene(R"({"keys": [{"rotation": "fixed:XYZ:0,30,0"}, {"rotation": "fixed:XYZ:40,90,0"}],
                              "methods": ["fixed:XYZ"], "gimbal": "fixed:XYZ", "views": ["gimbal"], "time": 0.5})",
                           "lock on the last key");
  const SampledScene sampled(scene);
  const Figure f = buildGimbalFigure(sampled, ViewOptions::of(scene, 4.0 / 3.0));
  std::vector<std::string> captions;
  for (const auto& l : f.labels) {
    if (l.text.find("t = ") != std::string::npos) captions.push_back(l.text);
  }
  EXPECT_THAT(captions, testing::ElementsAre(testing::StartsWith("before, t = 0.75"), testing::StartsWith("at the lock, t = 1")));
  EXPECT_THAT(f.notes, testing::Contains(testing::HasSubstr("the last key")));
}

}  // namespace
}  // namespace quatviz::viz

