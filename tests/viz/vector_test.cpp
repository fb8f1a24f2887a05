// Vector figures: every 3D view of every lesson scene comes out as paths and text, never an
// embedded raster, with a path in every method's colour.
#include <gmock/gmock.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "../../viz/src/vector_export.hpp"
#include "quatviz/viz/plots.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::viz {
namespace {

std::vector<Rgb> strokeColours(const std::string& svg) {
  std::vector<Rgb> colours;
  const std::regex stroke(R"(stroke:rgb\(([0-9.]+)%,([0-9.]+)%,([0-9.]+)%\))");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), stroke); it != std::sregex_iterator(); ++it) {
    colours.push_back({std::stod((*it)[1]) / 100, std::stod((*it)[2]) / 100, std::stod((*it)[3]) / 100});
  }
  return colours;
}

bool hasColour(const std::vector<Rgb>& colours, const Rgb& c) {
  return std::any_of(colours.begin(), colours.end(), [&](const Rgb& s) {
    return std::abs(s.r - c.r) < 1e-4 && std::abs(s.g - c.g) < 1e-4 && std::abs(s.b - c.b) < 1e-4;
  });
}

std::vector<std::filesystem::path> lessons() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(QUATVIZ_SCENE_DIR)) {
    if (e.path().extension() == ".json") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(VectorFigure, SvgOfEveryLessonHasAPathPerMethodAndNoRaster) {
  for (const auto& file : lessons()) {
    const Scene scene = loadScene(file);
    const Figure f = buildS3Figure(SampledScene(scene), ViewOptions::of(scene, 4.0 / 3.0));
    std::ostringstream svg;
    detail::writeVectorFigure(f, FigureFormat::Svg, 1200, 900, svg);
    const std::string text = svg.str();
    EXPECT_THAT(text, ::testing::StartsWith("<?xml"));
    EXPECT_THAT(text, ::testing::HasSubstr("</svg>"));
    EXPECT_THAT(text, ::testing::Not(::testing::HasSubstr("<image")));
    const auto colours = strokeColours(text);
    for (const auto& method : scene.methods) {
      EXPECT_TRUE(hasColour(colours, methodColour(method, f.theme))) << file.filename() << ": no path for " << method.name();
    }
  }
}

TEST(VectorFigure, PdfOfEveryViewHasTextAndNoImages) {
  for (const auto& file : lessons()) {
    const Scene scene = loadScene(file);
    for (ViewKind view : scene.views) {
      std::ostringstream pdf;
      const ViewOptions options = ViewOptions::of(scene, 4.0 / 3.0);
      detail::writeVectorFigure(buildFigure(SampledScene(scene), view, options), FigureFormat::Pdf, 1200, 900, pdf);
      const std::string text = pdf.str();
      EXPECT_THAT(text, ::testing::StartsWith("%PDF-")) << file.filename() << " " << viewName(view);
      EXPECT_THAT(text, ::testing::HasSubstr("/Font")) << file.filename() << " " << viewName(view);
      EXPECT_THAT(text, ::testing::Not(::testing::HasSubstr("/Subtype /Image"))) << file.filename() << " " << viewName(view);
    }
  }
}

TEST(VectorFigure, SvgTextIsText) {
  const Scene scene = loadScene(std::filesystem::path(QUATVIZ_SCENE_DIR) / "lerp-vs-slerp.json");
  std::ostringstream svg;
  detail::writeVectorFigure(buildFigure(SampledScene(scene), ViewKind::Circle, ViewOptions::of(scene, 4.0 / 3.0)), FigureFormat::Svg, 1200, 900, svg);
  EXPECT_THAT(svg.str(), ::testing::HasSubstr(">Lerp vs slerp spacing — on the great circle</text>"));
  EXPECT_THAT(svg.str(), ::testing::HasSubstr(">q₁</text>"));
}

TEST(VectorFigure, DarkThemeHasADarkBackground) {
  const Scene scene = loadScene(std::filesystem::path(QUATVIZ_SCENE_DIR) / "default.json");
  ViewOptions options = ViewOptions::of(scene, 4.0 / 3.0);
  options.theme = Theme::dark();
  std::ostringstream svg;
  detail::writeVectorFigure(buildS3Figure(SampledScene(scene), options), FigureFormat::Svg, 800, 600, svg);
  EXPECT_THAT(svg.str(), ::testing::HasSubstr("fill:rgb(10%,11%,13%)"));
}

}  // namespace
}  // namespace quatviz::viz
