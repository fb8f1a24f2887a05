// Every lesson's figures fit for a slide at every size: checked on the laid-out figure, and each
// check shown to catch a figure broken on purpose.
#include <gmock/gmock.h>

#include <filesystem>

#include "lessons.hpp"
#include "quatviz/viz/layout.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::viz {
namespace {

using test::lessons;

TEST(SlideFit, EveryLessonFigureAtEverySize) {
  constexpr std::pair<int, int> sizes[] = {{640, 480}, {1600, 1200}, {3840, 2160}};
  int figures = 0;
  for (const auto& file : lessons()) {
    const Scene scene = loadScene(file);
    const SampledScene sampled(scene);
    for (ViewKind view : scene.views) {
      for (const auto& [w, h] : sizes) {
        const Figure f = buildFigure(sampled, view, ViewOptions::of(scene, double(w) / h));
        const FigureLayout layout = layoutFigure(f, w, h);
        EXPECT_THAT(layoutProblems(f, layout), testing::IsEmpty()) << file.stem() << " " << viewName(view) << " " << w << "x" << h;
        EXPECT_THAT(layout.dropped, testing::IsEmpty()) << file.stem() << " " << viewName(view) << " " << w << "x" << h;
        ++figures;
      }
    }
  }
  EXPECT_GE(figures, 3 * 40);
}

/// A plain figure that passes every check: two separate paths and a label.
Figure goodFigure() {
  Figure f;
  f.title = "A figure";
  f.methods = {"one", "two"};
  f.lines.push_back({{Point(0, 0, 0), Point(1, 0, 0)}, okabe_ito::blue, 3, 1, Dash::Solid, 0});
  f.lines.push_back({{Point(0, 1, 0), Point(1, 1, 0)}, okabe_ito::vermillion, 3, 1, Dash::Solid, 1});
  f.labels.push_back({Point(0.5, 0.5, 0), "label", okabe_ito::black});
  return f;
}

std::string problemsOf(const Figure& f, int w = 1200, int h = 900) {
  std::string all;
  for (const auto& p : layoutProblems(f, layoutFigure(f, w, h))) all += p + "\n";
  return all;
}

TEST(SlideFit, TheGoodFigurePasses) { EXPECT_EQ(problemsOf(goodFigure()), ""); }

TEST(SlideFit, OverlappingLabelsFail) {
  Figure f = goodFigure();
  FigureLayout layout = layoutFigure(f, 1200, 900);
  PageText copy = layout.texts.back();
  copy.box.x += 3;
  layout.texts.push_back(copy);
  EXPECT_THAT(layoutProblems(f, layout), testing::Contains(testing::HasSubstr("overlaps")));
}

TEST(SlideFit, TextAcrossTheEdgeFails) {
  Figure f = goodFigure();
  FigureLayout layout = layoutFigure(f, 1200, 900);
  layout.texts.back().box.x = 1190;
  EXPECT_THAT(layoutProblems(f, layout), testing::Contains(testing::HasSubstr("crosses the edge")));
}

TEST(SlideFit, SmallTextFails) {
  Figure f = goodFigure();
  FigureLayout layout = layoutFigure(f, 1200, 900);
  layout.texts.back().size = 12;
  EXPECT_THAT(layoutProblems(f, layout), testing::Contains(testing::HasSubstr("under 1.8 %")));
}

TEST(SlideFit, DataInACornerFails) {
  Figure f = goodFigure();
  f.framing.zoom = 0.3;  // the data shrunk to a third of the plot
  EXPECT_THAT(problemsOf(f), testing::HasSubstr("the data fill"));
}

TEST(SlideFit, AMethodUnderAnotherFails) {
  Figure f = goodFigure();
  f.lines[1].points = f.lines[0].points;  // two on one line, the same width: the first is hidden
  EXPECT_THAT(problemsOf(f), testing::HasSubstr("one is hidden"));
  f.lines[0].width = 8;  // drawn wider underneath, it shows on both sides
  EXPECT_EQ(problemsOf(f), "");
}

TEST(SlideFit, LabelsMoveAsideInsteadOfOverlapping) {
  Figure f = goodFigure();
  for (int i = 0; i < 6; ++i) f.labels.push_back({Point(0.5, 0.5, 0), "label " + std::to_string(i), okabe_ito::black});
  const FigureLayout layout = layoutFigure(f, 1200, 900);
  EXPECT_THAT(layoutProblems(f, layout), testing::IsEmpty());
  EXPECT_THAT(layout.dropped, testing::IsEmpty());
}

TEST(SlideFit, TextScalesWithTheCanvas) {
  const Figure f = goodFigure();
  const FigureLayout small = layoutFigure(f, 640, 480), large = layoutFigure(f, 3840, 2880);
  ASSERT_EQ(small.texts.size(), large.texts.size());
  for (std::size_t i = 0; i < small.texts.size(); ++i) EXPECT_NEAR(large.texts[i].size / small.texts[i].size, 6.0, 1e-9);
}

TEST(SlideFit, AGivenTextSizeIsKeptAtEveryCanvasSize) {
  // The window's views: the body text the window's size (here 13 px), the title a little larger,
  // whether the view is small or large.
  Figure f = goodFigure();
  f.notes = {"a note"};
  LayoutOptions window;
  window.textPixels = 13;
  const FigureLayout small = layoutFigure(f, 500, 400, window), large = layoutFigure(f, 1500, 1200, window);
  ASSERT_EQ(small.texts.size(), large.texts.size());
  for (std::size_t i = 0; i < small.texts.size(); ++i) {
    EXPECT_DOUBLE_EQ(small.texts[i].size, large.texts[i].size) << small.texts[i].text;
    EXPECT_GE(small.texts[i].size, 12) << small.texts[i].text;
    EXPECT_LE(small.texts[i].size, 13 * 1.3 + 1e-9) << small.texts[i].text;
  }
  // Unset, as for a file: a share of the canvas.
  EXPECT_GT(layoutFigure(f, 1500, 1200).texts.front().size, 2.5 * layoutFigure(f, 500, 400).texts.front().size);
}

TEST(Styles, NoTwoMethodsOfAFigureLookAlike) {
  std::vector<Method> all = Method::all();
  for (const char* order : {"euler:XYZ", "euler:ZYX", "euler:ZXZ", "fixed:XYZ", "fixed:ZYX", "fixed:YXY"}) all.push_back(Method::parse(order));
  for (const Theme& theme : {Theme::light(), Theme::dark()}) {
    const auto styles = methodStyles(all, theme);
    for (std::size_t i = 0; i < styles.size(); ++i) {
      for (std::size_t j = i + 1; j < styles.size(); ++j) {
        EXPECT_FALSE(styles[i].colour == styles[j].colour && styles[i].dash == styles[j].dash) << all[i].name() << " " << all[j].name();
      }
    }
  }
}

TEST(Styles, TheLessonsTwoKeyMethodsStayApartForColourBlindViewers) {
  // Methods drawn with the same pattern must differ in colour under every deficiency; and the
  // body axes must differ from every method colour.
  const std::vector<Method> methods = {Method::parse("slerp"), Method::parse("slerp-power"), Method::parse("lerp"), Method::parse("nlerp"),
                                       Method::parse("axis-angle"), Method::parse("euler:ZYX"), Method::parse("fixed:XYZ"),
                                       Method::parse("matrix")};
  const auto styles = methodStyles(methods, Theme::light());
  for (int deficiency = 0; deficiency < 3; ++deficiency) {
    for (std::size_t i = 0; i < styles.size(); ++i) {
      for (std::size_t j = i + 1; j < styles.size(); ++j) {
        if (styles[i].dash != styles[j].dash) continue;
        EXPECT_GT(deltaE(simulateDeficiency(styles[i].colour, deficiency), simulateDeficiency(styles[j].colour, deficiency)), 10)
            << methods[i].name() << " " << methods[j].name() << " deficiency " << deficiency;
      }
    }
    for (int axis = 0; axis < 3; ++axis) {
      for (const auto& s : styles) {
        EXPECT_GT(deltaE(simulateDeficiency(axisColour(axis, Theme::light()), deficiency), simulateDeficiency(s.colour, deficiency)), 8) << axis << " " << deficiency;
      }
    }
  }
}

}  // namespace
}  // namespace quatviz::viz
