// The painters' output: PNG text inside the layout's boxes, vector size bounded by what is visible.
#include <gmock/gmock.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>

#include "../../viz/src/vector_export.hpp"
#include "lessons.hpp"
#include "quatviz/viz/layout.hpp"
#include "quatviz/viz/render.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::viz {
namespace {

/// Pixels a glyph may reach past its text's box (antialiasing, the ink of a glyph that leans
/// out of its advance).
constexpr double kTolerance = 2;

std::string stemOf(const std::filesystem::path& p) { return p.stem().string(); }

/// Where a PNG's texts put pixels that the layout did not give them: every pixel the texts change
/// (the image with texts against the same image without) must lie in the box of some text.
struct StrayPixels {
  int count = 0;
  std::string first;  ///< the first few, with the text nearest each
};

StrayPixels strayTextPixels(const SampledScene& scene, ViewKind view, int width, int height) {
  RenderRequest request;
  request.view = view;
  request.width = width;
  request.height = height;
  const Image with = renderImage(scene, request);
  request.text = false;
  const Image without = renderImage(scene, request);
  EXPECT_EQ(with.width, width);
  EXPECT_EQ(with.height, height);
  // The layout the PNG was drawn from: the same figure on the same page.
  const FigureLayout layout = layoutFigure(buildFigure(scene, view, ViewOptions::of(scene.scene(), double(width) / height)), width, height);
  std::vector<Rect> boxes;
  for (const auto& t : layout.texts) {
    boxes.push_back({t.box.x - kTolerance, t.box.y - kTolerance, t.box.width + 2 * kTolerance, t.box.height + 2 * kTolerance});
  }
  StrayPixels stray;
  for (int y = 0; y < with.height; ++y) {
    for (int x = 0; x < with.width; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * with.width + x) * 3;
      if (std::equal(with.rgb.begin() + i, with.rgb.begin() + i + 3, without.rgb.begin() + i)) continue;
      // The pixel's square [x, x+1) x [y, y+1) touches a box.
      const bool inside = std::any_of(boxes.begin(), boxes.end(), [&](const Rect& b) {
        return x + 1 > b.x && x < b.right() && y + 1 > b.y && y < b.bottom();
      });
      if (inside) continue;
      if (++stray.count <= 3) {
        const PageText* nearest = nullptr;
        double best = 1e300;
        for (const auto& t : layout.texts) {
          const double dx = std::max({t.box.x - x, 0.0, x - t.box.right()}), dy = std::max({t.box.y - y, 0.0, y - t.box.bottom()});
          if (dx * dx + dy * dy < best) best = dx * dx + dy * dy, nearest = &t;
        }
        std::ostringstream s;
        s << " (" << x << ", " << y << ")";
        if (nearest) s << " near '" << nearest->text << "' [" << nearest->box.x << ", " << nearest->box.y << " .. " << nearest->box.right() << ", " << nearest->box.bottom() << "]";
        stray.first += s.str();
      }
    }
  }
  return stray;
}

class PngText : public ::testing::TestWithParam<std::filesystem::path> {};

// Every lesson in each of its views, at the sizes of the README's figures and of slides: the
// texts' pixels fall inside the boxes the layout measured (and so, at every size, lines break
// where the PDF of the same figure breaks them and no text runs off the page).
TEST_P(PngText, PixelsInsideTheLayoutsBoxes) {
  if (const char* display = std::getenv("DISPLAY"); !display || !*display) GTEST_SKIP() << "PNG needs an X display (ctest runs it under Xvfb)";
  const SampledScene scene(forFigures(loadScene(GetParam())));
  for (ViewKind view : scene.scene().views) {
    for (const auto& [w, h] : {std::pair{600, 450}, {640, 480}, {1024, 768}}) {
      const StrayPixels stray = strayTextPixels(scene, view, w, h);
      EXPECT_EQ(stray.count, 0) << stemOf(GetParam()) << " " << viewName(view) << " at " << w << "x" << h << ":" << stray.first;
    }
  }
}

// Wider than 2048 pixels (a 3D texture's limit in llvmpipe) the page still draws its text: of
// the title's box only the glyphs' pixels change, as at a small size, not the whole box.
TEST(PngText, A4kPageDrawsItsTextNotBlocks) {
  if (const char* display = std::getenv("DISPLAY"); !display || !*display) GTEST_SKIP() << "PNG needs an X display (ctest runs it under Xvfb)";
  const SampledScene scene(forFigures(loadScene(test::lessons().front())));
  const ViewKind view = scene.scene().views.front();
  for (const auto& [w, h] : {std::pair{1024, 768}, {3840, 2160}}) {
    RenderRequest request;
    request.view = view;
    request.width = w;
    request.height = h;
    const Image with = renderImage(scene, request);
    request.text = false;
    const Image without = renderImage(scene, request);
    const FigureLayout layout = layoutFigure(buildFigure(scene, view, ViewOptions::of(scene.scene(), double(w) / h)), w, h);
    ASSERT_FALSE(layout.texts.empty());
    const auto& title = layout.texts.front();
    long changed = 0, all = 0;
    for (int y = int(title.box.y); y < int(title.box.bottom()); ++y) {
      for (int x = int(title.box.x); x < int(title.box.right()); ++x) {
        const std::size_t i = (static_cast<std::size_t>(y) * w + x) * 3;
        changed += !std::equal(with.rgb.begin() + i, with.rgb.begin() + i + 3, without.rgb.begin() + i);
        ++all;
      }
    }
    EXPECT_GT(changed, 0) << w << "x" << h;
    EXPECT_LT(double(changed) / all, 0.6) << "'" << title.text << "' at " << w << "x" << h << ": " << changed << " of " << all << " pixels";
  }
}

INSTANTIATE_TEST_SUITE_P(Lessons, PngText, ::testing::ValuesIn(test::lessons()), [](const ::testing::TestParamInfo<std::filesystem::path>& param) {
  std::string name = stemOf(param.param);
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name;
});


/// A square of side `side` in the plane z, facing the viewer (who looks down the z axis).
Mesh square(double side, double z, const Rgb& colour) {
  Mesh m;
  const double h = side / 2;
  m.vertices = {Point(-h, -h, z), Point(h, -h, z), Point(h, h, z), Point(-h, h, z)};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.colour = colour;
  m.ambient = 1;
  return m;
}

std::string svgOf(const Figure& figure, int width = 800, int height = 600) {
  std::ostringstream out;
  detail::writeVectorFigure(figure, FigureFormat::Svg, width, height, out);
  return out.str();
}

Figure plainFigure() {
  Figure f;
  f.title = "a figure";
  f.framing.direction = Point::UnitZ();
  f.framing.viewUp = Point::UnitY();
  f.framing.fit = {Point(-1, -1, 0), Point(1, 1, 0)};
  return f;
}

// What nearer opaque paint hides is not written: a square behind a larger one leaves no path,
// the one in front is one path (its two triangles joined).
TEST(VectorSize, HiddenFacesAreNotWritten) {
  Figure f = plainFigure();
  f.meshes.push_back(square(1, -0.5, Rgb{0, 0, 1}));  // behind
  f.meshes.push_back(square(2, 0, Rgb{1, 0, 0}));     // in front, larger
  const std::string svg = svgOf(f);
  EXPECT_THAT(svg, ::testing::Not(::testing::HasSubstr("#0000ff")));
  const std::regex front("<path fill=\"#ff0000\"");
  EXPECT_EQ(std::distance(std::sregex_iterator(svg.begin(), svg.end(), front), std::sregex_iterator()), 1);
  // In front of it, the small square is drawn.
  f.meshes[0] = square(1, 0.5, Rgb{0, 0, 1});
  EXPECT_THAT(svgOf(f), ::testing::HasSubstr("#0000ff"));
}

// A line of very many points keeps only those a quarter pixel apart, written with two decimals.
TEST(VectorSize, LinePointsCloserThanAQuarterPixelAreDropped) {
  Figure f = plainFigure();
  Polyline line;
  for (int i = 0; i <= 20000; ++i) line.points.push_back(Point(-1 + 2.0 * i / 20000, 0.3 * std::sin(3.0 * i / 20000), 0));
  line.colour = Rgb{0, 0.5, 0};
  f.lines.push_back(line);
  const std::string svg = svgOf(f);
  // About 500 pixels long: some 2000 points at most, not 20000.
  const std::regex numbers("-?[0-9]*\\.[0-9]+|-?[0-9]+");
  const auto at = svg.find("stroke:rgb(0%,50%,0%)");
  ASSERT_NE(at, std::string::npos) << svg.substr(0, 2000);
  const auto d = svg.find("d=\"", at), end = svg.find('"', d + 3);
  const std::string data = svg.substr(d + 3, end - d - 3);
  const auto count = std::distance(std::sregex_iterator(data.begin(), data.end(), numbers), std::sregex_iterator());
  EXPECT_LT(count, 2 * 2500);
  EXPECT_GT(count, 2 * 100);
  // No number with more than two decimals anywhere in the drawing.
  EXPECT_FALSE(std::regex_search(data, std::regex("\\.[0-9]{3}")));
}

// Every lesson's largest figure (the RBF panels, the gimbals) stays under 1 MB as SVG, on a
// slide and on a 4K screen.
TEST(VectorSize, EveryLessonFigureUnderAMegabyte) {
  for (const auto& file : test::lessons()) {
    const SampledScene scene(forFigures(loadScene(file)));
    for (ViewKind view : scene.scene().views) {
      for (const auto& [w, h] : {std::pair{1024, 768}, {3840, 2160}}) {
        const Figure f = buildFigure(scene, view, ViewOptions::of(scene.scene(), double(w) / h));
        EXPECT_LT(svgOf(f, w, h).size(), 1000000u) << stemOf(file) << " " << viewName(view) << " at " << w << "x" << h;
      }
    }
  }
}

}  // namespace
}  // namespace quatviz::viz
