// The body view: bodies that fill their cells, labelled rows and the poses each lesson needs.
#include <gmock/gmock.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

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

}  // namespace
}  // namespace quatviz::viz
