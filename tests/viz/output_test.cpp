// The painters' output: PNG text inside the layout's boxes, vector size bounded by what is visible.
#include <gmock/gmock.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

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

INSTANTIATE_TEST_SUITE_P(Lessons, PngText, ::testing::ValuesIn(test::lessons()), [](const ::testing::TestParamInfo<std::filesystem::path>& param) {
  std::string name = stemOf(param.param);
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name;
});

}  // namespace
}  // namespace quatviz::viz
