// Every lesson's figures fit for a slide at every size: checked on the laid-out figure, and each
// check shown to catch a figure broken on purpose.
#include <sstream>
#include <gmock/gmock.h>

#include <filesystem>
#include <optional>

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

/// The pages the window gives its views: the centre and a dock of a 1024 x 640 window (as a laptop
/// shows it, with the readouts taller or shorter) and of a 1600 x 1000 one, at the window's text
/// size (13 px body text, none under 11).
struct WindowPage {
  int width, height;
};
constexpr WindowPage kWindowPages[] = {{448, 400}, {448, 352}, {302, 354}, {302, 310}, {708, 785}, {480, 750}};
constexpr double kWindowText = 13, kWindowLeastText = 11;

ViewOptions windowOptions(const Scene& scene, const WindowPage& page) {
  ViewOptions o = ViewOptions::of(scene, double(page.width) / page.height);
  o.pageHeight = page.height, o.minTextPixels = kWindowLeastText, o.textPixels = kWindowText;
  return o;
}

FigureLayout windowLayout(const Figure& f, const WindowPage& page) {
  LayoutOptions options;
  options.minTextPixels = kWindowLeastText, options.textPixels = kWindowText;
  return layoutFigure(f, page.width, page.height, options);
}

std::string windowPageName(const WindowPage& p) { return std::to_string(p.width) + "x" + std::to_string(p.height) + " in the window"; }

/// Texts overlapping or crossing the page's edge (the window's text is smaller than a slide's
/// share of the page by design, so that check is left out).
std::vector<std::string> textProblems(const Figure& f, const FigureLayout& layout) {
  std::vector<std::string> out;
  for (auto& p : layoutProblems(f, layout)) {
    if (p.find("overlaps") != std::string::npos || p.find("crosses the edge") != std::string::npos) out.push_back(std::move(p));
  }
  return out;
}

/// The figure of `view` for the scene, or none where the scene has no such figure.
std::optional<Figure> windowFigure(const SampledScene& sampled, ViewKind view, const WindowPage& page) {
  try {
    return buildFigure(sampled, view, windowOptions(sampled.scene(), page));
  } catch (const InvalidInput&) {
    return std::nullopt;
  }
}

TEST(WindowFit, ChartsKeepTheirTicksApartTheirDataAreaAndTheirTextOffTheCaption) {
  int charts = 0;
  for (const auto& file : lessons()) {
    const Scene scene = loadScene(file);
    const SampledScene sampled(scene);
    for (const WindowPage& page : kWindowPages) {
      const auto f = windowFigure(sampled, ViewKind::Plots, page);
      if (!f) continue;
      const FigureLayout layout = windowLayout(*f, page);
      const std::string where = file.stem().string() + " plots at " + windowPageName(page);
      // Tick labels apart (fewer ticks where there is no room), no chart text over the caption.
      EXPECT_THAT(textProblems(*f, layout), testing::IsEmpty()) << where;
      for (const ChartArea& c : layout.charts) {
        // The curves seen: the data area a few text lines high at the least.
        EXPECT_GE(c.data.height, 4.5 * kWindowLeastText) << where;
        EXPECT_GE(c.data.width, 4.5 * kWindowLeastText) << where;
        EXPECT_LE(c.data.bottom(), layout.plot.bottom()) << where;
        ++charts;
      }
      // Every text of the charts inside the plot area: none reaches the caption or the legend.
      for (const PageText& t : layout.texts) {
        if (t.box.y >= layout.plot.y && t.box.y < layout.plot.bottom()) {
          EXPECT_LE(t.box.bottom(), layout.plot.bottom() + 1) << where << ": " << t.text;
        }
      }
    }
  }
  EXPECT_GT(charts, 40);
}

TEST(WindowFit, TheS3PictureKeepsOverHalfOfASmallView) {
  int checked = 0;
  for (const auto& file : lessons()) {
    const Scene scene = loadScene(file);
    const SampledScene sampled(scene);
    for (const WindowPage& page : kWindowPages) {
      for (ViewKind view : {ViewKind::S3, ViewKind::Circle, ViewKind::Projections}) {
        const auto f = windowFigure(sampled, view, page);
        if (!f) continue;
        const FigureLayout layout = windowLayout(*f, page);
        const std::string where = file.stem().string() + " " + viewName(view) + " at " + windowPageName(page);
        // The title, notes, legend and caption give way: the picture keeps 55 % of the height.
        EXPECT_GE(layout.plot.height, 0.55 * page.height - 1) << where;
        EXPECT_THAT(textProblems(*f, layout), testing::IsEmpty()) << where;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
}

// The window's teaching view keeps its caption whole at the smallest window's centre (448 x 352
// at 1024 x 640): the caption states the lesson's point; only the notes and title give way.
TEST(WindowFit, TheTeachingViewKeepsItsCaptionWhole) {
  int checked = 0;
  for (const auto& file : lessons()) {
    const Scene scene = loadScene(file);
    const SampledScene sampled(scene);
    const ViewKind view = scene.views.front();
    for (const WindowPage& page : {kWindowPages[0], kWindowPages[1]}) {
      const auto f = windowFigure(sampled, view, page);
      // Figures of bodies and spheres (meshes) plan their own text and keep their captions.
      if (!f || f->caption.empty() || !f->meshes.empty()) continue;
      LayoutOptions options;
      options.minTextPixels = kWindowLeastText, options.textPixels = kWindowText, options.keepCaption = true;
      const FigureLayout layout = layoutFigure(*f, page.width, page.height, options);
      // Every word of it is on the page, and no line of it was cut short.
      std::string onPage;
      for (const PageText& t : layout.texts) onPage += " " + t.text;
      std::istringstream words(f->caption);
      for (std::string w; words >> w;) EXPECT_NE(onPage.find(w), std::string::npos) << file.stem() << " at " << windowPageName(page) << ": '" << w << "'";
      for (const PageText& t : layout.texts) {
        if (!t.text.ends_with("…")) continue;
        EXPECT_EQ(f->caption.find(t.text.substr(0, t.text.size() - std::string(" …").size())), std::string::npos) << t.text;
      }
      EXPECT_THAT(textProblems(*f, layout), testing::IsEmpty()) << file.stem() << " at " << windowPageName(page);
      ++checked;
    }
  }
  EXPECT_GT(checked, 15);
}

TEST(WindowFit, NamesInThePictureAreSetApart) {
  // "q₀" beside "1" read as "q₀1", "−k" against "k": each name some way from the next.
  int checked = 0;
  for (const std::string name : {"default", "projections", "curves", "lerp-vs-slerp"}) {
    const Scene scene = test::lesson(name);
    const SampledScene sampled(scene);
    for (const WindowPage& page : kWindowPages) {
      for (ViewKind view : {ViewKind::S3, ViewKind::Circle, ViewKind::Projections}) {
        const auto f = windowFigure(sampled, view, page);
        if (!f) continue;
        const FigureLayout layout = windowLayout(*f, page);
        std::vector<const PageText*> names;
        for (const PageText& t : layout.texts) {
          if (t.backed) names.push_back(&t);
        }
        for (std::size_t i = 0; i < names.size(); ++i) {
          for (std::size_t j = i + 1; j < names.size(); ++j) {
            EXPECT_FALSE(names[i]->box.overlaps(names[j]->box, 0.45 * std::min(names[i]->size, names[j]->size)))
                << name << " " << viewName(view) << " at " << windowPageName(page) << ": '" << names[i]->text << "' against '" << names[j]->text << "'";
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(WindowFit, OnAWideSmallViewTheLegendGoesBesideThePicture) {
  Figure f = goodFigure();
  f.caption = "A caption of a line or two under the picture, saying what it shows.";
  for (const char* name : {"lerp", "nlerp", "slerp", "axis-angle", "euler:XYZ", "fixed:XYZ", "matrix", "lerp = nlerp (same points)"}) {
    f.legend.push_back({.text = name, .colour = okabe_ito::blue});
  }
  LayoutOptions window;
  window.textPixels = kWindowText, window.minTextPixels = kWindowLeastText;
  const FigureLayout layout = layoutFigure(f, 640, 330, window);
  const auto entry = std::find_if(layout.texts.begin(), layout.texts.end(), [](const PageText& t) { return t.text == "axis-angle"; });
  ASSERT_NE(entry, layout.texts.end());
  EXPECT_GE(entry->box.x, layout.plot.right());
  EXPECT_GE(layout.plot.height, 0.55 * 330 - 1);
}

TEST(WindowFit, TextCutForThePictureEndsInAnEllipsis) {
  Figure f = goodFigure();
  f.caption = std::string(40, 'x') + " " + std::string(600, ' ');
  for (int i = 0; i < 40; ++i) f.caption += "word" + std::to_string(i) + " ";
  f.notes = {"a note that runs on and on over many words to take a few lines of the page's width"};
  LayoutOptions window;
  window.textPixels = kWindowText, window.minTextPixels = kWindowLeastText;
  const FigureLayout layout = layoutFigure(f, 300, 320, window);
  EXPECT_GE(layout.plot.height, 0.55 * 320 - 1);
  EXPECT_FALSE(layout.dropped.empty());
  EXPECT_TRUE(std::any_of(layout.texts.begin(), layout.texts.end(), [](const PageText& t) { return t.text.ends_with("…"); }));
  // A figure exported to a file keeps all its text.
  EXPECT_TRUE(layoutFigure(f, 1200, 900).dropped.empty());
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
