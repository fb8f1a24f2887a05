// Vector figures: every 3D view of every lesson scene comes out as paths and text, never an
// embedded raster, with a path in every method's colour.
#include <gmock/gmock.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "../../viz/src/vector_export.hpp"
#include "lessons.hpp"
#include "quatviz/viz/layout.hpp"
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

using test::lessons;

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

struct Word {
  double x0, y0, x1, y1;
  std::string text;
};

/// The words of a PDF page and where they are, as poppler's pdftotext reads them.
std::vector<Word> pdfWords(const std::string& pdf) {
  const auto dir = std::filesystem::temp_directory_path() / ("quatviz-words-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "figure.pdf", std::ios::binary) << pdf; }
  const std::string command = "pdftotext -bbox '" + (dir / "figure.pdf").string() + "' '" + (dir / "words.html").string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(dir / "words.html");
  const std::string html((std::istreambuf_iterator<char>(in)), {});
  std::filesystem::remove_all(dir);
  std::vector<Word> words;
  const std::regex word(R"re(<word xMin="([0-9.]+)" yMin="([0-9.]+)" xMax="([0-9.]+)" yMax="([0-9.]+)">([^<]*)</word>)re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), word); it != std::sregex_iterator(); ++it) {
    words.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4]), (*it)[5]});
  }
  return words;
}

TEST(VectorFigure, PdfWordsAreLargeApartAndWhereTheLayoutPutsThem) {
  constexpr int width = 1200, height = 900;
  for (const auto& file : lessons()) {
    const Scene scene = loadScene(file);
    const SampledScene sampled(scene);
    for (ViewKind view : scene.views) {
      const Figure figure = buildFigure(sampled, view, ViewOptions::of(scene, double(width) / height));
      std::ostringstream pdf;
      detail::writeVectorFigure(figure, FigureFormat::Pdf, width, height, pdf);
      const auto words = pdfWords(pdf.str());
      const std::string where = file.stem().string() + " " + viewName(view);
      ASSERT_GT(words.size(), 10u) << where;
      for (std::size_t i = 0; i < words.size(); ++i) {
        EXPECT_GE(words[i].y1 - words[i].y0, 0.018 * height) << where << ": '" << words[i].text << "'";
        for (std::size_t j = i + 1; j < words.size(); ++j) {
          const Word &a = words[i], &b = words[j];
          const bool overlap = a.x0 + 0.5 < b.x1 && b.x0 + 0.5 < a.x1 && a.y0 + 0.5 < b.y1 && b.y0 + 0.5 < a.y1;
          EXPECT_FALSE(overlap) << where << ": '" << a.text << "' overlaps '" << b.text << "'";
        }
      }
      // Each text of the layout (which the PNG draws through the same painter) starts in the PDF
      // where the layout put it.
      const FigureLayout layout = layoutFigure(figure, width, height);
      for (const auto& t : layout.texts) {
        const auto found = std::find_if(words.begin(), words.end(), [&](const Word& w) {
          return std::abs(w.x0 - t.box.x) < 1.5 && std::abs((w.y0 + w.y1) / 2 - (t.y - 0.3 * t.size)) < 0.3 * t.size;
        });
        EXPECT_NE(found, words.end()) << where << ": '" << t.text << "' is not where the layout put it";
      }
    }
  }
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
