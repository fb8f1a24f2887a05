#pragma once
/// @file figure.hpp
/// @brief What a view shows, as plain data: 3D geometry in world coordinates, text and glyphs
/// anchored at 3D points, and charts. layoutFigure (layout.hpp) turns it into one page of pixels
/// for any canvas; every backend (VTK on screen and in PNGs, cairo in SVG and PDF) draws that page.
///
/// Sizes (line widths, text, glyphs) are given in pixels of a 1200 x 900 canvas; the layout scales
/// them with the canvas, so a figure at 640 x 480 or 3840 x 2160 looks like the same slide.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "quatviz/app/caption.hpp"
#include "quatviz/quaternion.hpp"
#include "quatviz/viz/style.hpp"

namespace quatviz::viz {

using Point = Vector3<double>;

struct Polyline {
  std::vector<Point> points;
  Rgb colour;
  double width = 2;
  double opacity = 1;
  Dash dash = Dash::Solid;
  /// The method path this line draws (an index into the figure's methods), or -1.
  int method = -1;
};

/// Small shaded spheres in 3D, one colour each.
struct Markers {
  std::vector<Point> centres;
  std::vector<Rgb> colours;
  double size = 8;  ///< diameter
  double opacity = 1;
};

/// A flat-shaded triangle mesh.
struct Mesh {
  std::vector<Point> vertices;
  std::vector<std::array<int, 3>> triangles;
  Rgb colour;
  double opacity = 1;
  /// The method whose body this is (an index into the figure's methods), or -1.
  int method = -1;
  /// A colour per triangle (a colour map over the surface); empty: all `colour`.
  std::vector<Rgb> triangleColours = {};
  /// The share of the colour lit from everywhere (the rest by the headlight): high for a colour
  /// map, which the shading would otherwise misread.
  double ambient = 0.25;
};

/// A marker drawn flat on the page over the 3D content at a 3D point: keys, where each method
/// is now, landmarks. Never hidden behind geometry.
struct Glyph {
  Point position;
  MarkerShape shape = MarkerShape::Circle;
  Rgb fill, outline;
  double size = 14;  ///< diameter
  int method = -1;
  /// The key this glyph marks (a handle the window lets the student drag), or -1.
  int key = -1;
  /// The RBF handle this glyph marks (dragged in the window to move the handle), or -1.
  int handle = -1;
};

/// Text anchored at a 3D point. The layout places it beside its anchor where it overlaps no other
/// text and covers as little of the drawing as it can, or leaves it out when nothing is free.
struct Label {
  Point position;
  std::string text;
  Rgb colour;
  double size = 21;
  /// Labels are placed in order of priority (highest first); ties keep the figure's order.
  int priority = 0;
  /// Centred on the anchor when true (a caption for the thing under it), else beside it.
  bool centred = false;
};

struct LegendEntry {
  std::string text{};
  Rgb colour{};
  Dash dash = Dash::Solid;
  std::optional<MarkerShape> shape{};
  double opacity = 1;
  /// The method the entry names (an index into the figure's methods), or -1.
  int method = -1;
};

/// A sample of a method's path where it is drawn: what the window finds under the pointer.
struct PickableSample {
  Point position;
  int method = -1;  ///< an index into the figure's methods
  double t = 0;
};

/// A colour bar (the optional step-angle map, the RBF displacement).
struct ColourBar {
  std::string title;
  double minimum = 0, maximum = 1;
  ColourScale scale = ColourScale::Viridis;
};

/// One series of a chart.
struct Series {
  std::string name;
  std::vector<double> x, y;
  Rgb colour;
  Dash dash = Dash::Solid;
  int method = -1;
  double width = 3;
};

/// A vertical reference line in a chart (a key time, an ease phase), with a short name.
struct ChartMark {
  double x = 0;
  std::string text;
};

struct Chart {
  // Every member initialized: a chart is built with designated initializers naming only some.
  std::string title{}, xLabel{}, yLabel{};
  std::vector<Series> series{};
  bool logY = false;
  /// Where the cursor (the current time) is on the x axis, if the chart has one.
  std::optional<double> cursor{};
  std::vector<ChartMark> marks{};
  /// The ranges the axes show (else fitted to the data); series beyond the y range are cut at the box.
  std::optional<std::pair<double, double>> xRange{}, yRange{};
  /// Notes drawn in the chart's corner: which series coincide.
  std::vector<std::string> notes{};
  /// When the x axis is time (or a fraction of it): t = first + second * x, so a click picks a time.
  std::optional<std::pair<double, double>> time{};
};

struct CameraSpec {
  Point focalPoint = Point::Zero();
  /// Unit vector from the focal point toward the camera.
  Point direction = Point::UnitZ();
  Point viewUp = Point::UnitY();
  /// Half the height of the view in world units (parallel projection).
  double halfHeight = 1;
};

/// How a figure's 3D content is framed: seen along `direction` with `viewUp` up, the points `fit`
/// (as they are seen) fitted to the plot area at zoom 1 with a `margin` (a fraction) around them.
/// The layout makes the camera for the plot area's own shape.
struct Framing {
  Point direction = Point::UnitZ();
  Point viewUp = Point::UnitY();
  std::vector<Point> fit;  ///< default: everything drawn
  double zoom = 1;
  double margin = 0.04;
  /// The least half-height shown, in scene units: what a fit of one point (equal keys, a tiny
  /// step) frames around it, instead of magnifying rounding.
  double minimumHalfHeight = 0;
};

struct Figure {
  std::string title, caption;
  /// The numbers the caption states, each with the value it was computed from.
  std::vector<app::StatedNumber> captionNumbers;
  /// Lines of text under the title (the state, warnings such as gimbal lock).
  std::vector<std::string> notes;
  std::vector<Polyline> lines;
  std::vector<Markers> markers;
  std::vector<Mesh> meshes;
  std::vector<Glyph> glyphs;
  std::vector<Label> labels;
  std::vector<LegendEntry> legend;
  /// The legend in rows under the drawing rather than in a column beside it (a wide drawing).
  bool legendBelow = false;
  std::optional<ColourBar> colourBar;
  /// A figure of charts (the plots view) has no 3D content.
  std::vector<Chart> charts;
  /// The names of the methods the lines' and glyphs' `method` refer to.
  std::vector<std::string> methods;
  /// Where the methods' samples are drawn, for picking (not drawn themselves).
  std::vector<PickableSample> samples;
  Framing framing;
  Theme theme = Theme::light();
  double lightIntensity = 1;
};

/// Brings the method called `name` forward: its lines wider, every other method's lines, glyphs,
/// series and legend entries faded toward the background. Nothing changes when the figure does
/// not draw that method.
void highlightMethod(Figure& figure, const std::string& name);

/// On and off lengths of a pattern, in pattern units (empty for solid).
const std::vector<double>& dashPattern(Dash dash);

/// Splits a polyline into the pieces of `dash`, `unit` long per pattern step (in the points' units).
std::vector<std::vector<Point>> dashPieces(const std::vector<Point>& points, Dash dash, double unit);

/// Bounds of everything drawn in 3D: {min, max}.
std::pair<Point, Point> figureBounds(const Figure& figure);

/// Looking from `azimuth` and `elevation` (degrees, about the world z axis and up from the x-y
/// plane) with z up.
Framing framingFrom(double azimuth, double elevation, double zoom = 1);

/// The eight corners of a box.
std::vector<Point> corners(const std::pair<Point, Point>& box);

/// The camera that fits `points`, seen as `framing` says, into a plot area of `aspect` (width /
/// height).
CameraSpec frameCamera(const std::vector<Point>& points, const Framing& framing, double aspect);

}  // namespace quatviz::viz
