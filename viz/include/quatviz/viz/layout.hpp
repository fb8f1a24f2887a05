#pragma once
/// @file layout.hpp
/// @brief A figure laid out on a page of pixels: where the 3D content goes and through which
/// camera, and every 2D item -- title, notes, legend, captions, labels, glyphs, charts -- as plain
/// texts, lines, glyphs and rectangles in pixels. All layout is computed here, once; the backends
/// (VTK for the screen and PNG, cairo for SVG and PDF) only draw it, so every format shows the same
/// things at the same places in the same font.

#include <optional>
#include <string>
#include <vector>

#include "quatviz/viz/figure.hpp"

namespace quatviz::viz {

/// A rectangle in page pixels, origin at the top left.
struct Rect {
  double x = 0, y = 0, width = 0, height = 0;
  double right() const { return x + width; }
  double bottom() const { return y + height; }
  bool overlaps(const Rect& o, double gap = 0) const {
    return x < o.right() + gap && o.x < right() + gap && y < o.bottom() + gap && o.y < bottom() + gap;
  }
  bool inside(const Rect& o) const { return x >= o.x && y >= o.y && right() <= o.right() && bottom() <= o.bottom(); }
};

enum class Anchor { Left, Centre, Right };

/// Text on the page: `y` is the baseline; `box` is where its glyphs are (from the font's metrics).
struct PageText {
  double x = 0, y = 0;
  std::string text;
  double size = 12;  ///< pixels
  Rgb colour;
  bool bold = false;
  Anchor anchor = Anchor::Left;
  Rect box;
  /// Drawn on a translucent patch of the background (a label over the drawing).
  bool backed = false;
  /// The method a legend entry's text names, or -1.
  int method = -1;
};

struct PageLine {
  std::vector<std::array<double, 2>> points;
  Rgb colour;
  double width = 1;
  Dash dash = Dash::Solid;
  double dashUnit = 4;  ///< pixels per step of the pattern
  double opacity = 1;
  /// Drawn only inside this rectangle (a chart's data area).
  std::optional<Rect> clip;
  int method = -1;
};

struct PageGlyph {
  double x = 0, y = 0;
  MarkerShape shape = MarkerShape::Circle;
  Rgb fill, outline;
  double size = 10, outlineWidth = 1;
  int method = -1;
  int key = -1;
  /// The 3D point it marks.
  Point anchor = Point::Zero();
  /// The RBF handle it marks, or -1.
  int handle = -1;
};

/// A filled rectangle (the colour bar's gradient in `scale` when `gradient`).
struct PageRect {
  Rect rect;
  Rgb colour;
  double opacity = 1;
  bool gradient = false;
  ColourScale scale = ColourScale::Viridis;
};

/// Projects world points into the plot area through a parallel camera, as VTK does.
class ScreenProjection {
 public:
  ScreenProjection(const CameraSpec& camera, const Rect& plot);
  struct Projected {
    double x, y, depth;  ///< depth grows away from the viewer
  };
  Projected operator()(const Point& p) const;
  double pixelsPerUnit() const { return pixelsPerUnit_; }

 private:
  Point focal_, right_, up_, toViewer_;
  Rect plot_;
  double pixelsPerUnit_;
};

/// Where a chart's data are drawn, and the x range they span.
struct ChartArea {
  Rect data;
  double xLo = 0, xHi = 1;
  std::optional<std::pair<double, double>> time;  ///< as the chart's
};

struct FigureLayout {
  int width = 0, height = 0;
  /// Page pixels per pixel of the 1200 x 900 reference canvas.
  double unit = 1;
  /// The same for the text: `unit` on a page of its own, the window's text size in a view.
  double textUnit = 1;
  /// Where the 3D content (or the charts) go.
  Rect plot;
  CameraSpec camera;
  /// The screen box of the data: the 3D geometry, or the charts' data areas.
  Rect dataBox;
  std::vector<PageRect> rects;
  std::vector<PageLine> lines;
  std::vector<PageGlyph> glyphs;
  std::vector<PageText> texts;
  std::vector<ChartArea> charts;
  /// Labels left out because no free place was found beside their anchors.
  std::vector<std::string> dropped;
};

struct LayoutOptions {
  /// Smallest text in pixels (the window keeps text readable in a small view).
  double minTextPixels = 0;
  /// The body text's size in pixels (the window's font), the other texts in proportion and the
  /// title somewhat larger, whatever the size of the canvas; unset, the text is a share of the
  /// canvas, as a figure exported to a file has it.
  std::optional<double> textPixels = std::nullopt;
  /// The camera to project through instead of the figure's framing (the window's, once moved).
  std::optional<CameraSpec> camera;
  /// With textPixels: the caption is never shortened to give the picture room (the window's
  /// teaching view, whose caption states the lesson's point); the notes, legend notes and title
  /// still give way.
  bool keepCaption = false;
};

FigureLayout layoutFigure(const Figure& figure, int width, int height, const LayoutOptions& options = {});

/// Width of `text` in pixels at `size` in the figures' font (DejaVu Sans).
double textWidth(const std::string& text, double size, bool bold = false);

/// What makes a laid-out figure unfit for a slide, one line each (empty when it is fit): two
/// texts overlapping, text crossing the page's edge, text smaller than 1.8 % of the page height,
/// data filling less than 60 % of the plot area, a method drawn but nowhere visible.
std::vector<std::string> layoutProblems(const Figure& figure, const FigureLayout& layout);

}  // namespace quatviz::viz
