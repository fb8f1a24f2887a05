#pragma once
/// @file figure.hpp
/// @brief What a view shows, as plain geometry in world coordinates plus overlays: the one model
/// from which the VTK pipeline (screen, PNG, GUI) and the vector figure (SVG, PDF) are both made.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "quatviz/quaternion.hpp"
#include "quatviz/viz/style.hpp"

namespace quatviz::viz {

using Point = Vector3<double>;

struct Polyline {
  std::vector<Point> points;
  Rgb colour;
  double width = 2;  ///< pixels at scale 1
  double opacity = 1;
  bool dashed = false;
};

/// Small spheres (circles in a vector figure), one colour each.
struct Markers {
  std::vector<Point> centres;
  std::vector<Rgb> colours;
  double radius = 0.02;  ///< world units
  double opacity = 1;
  /// Drawn with an outline in the theme's foreground (keys, current-time markers).
  bool outlined = false;
};

/// A flat-shaded triangle mesh.
struct Mesh {
  std::vector<Point> vertices;
  std::vector<std::array<int, 3>> triangles;
  Rgb colour;
  double opacity = 1;
};

/// Text anchored at a 3D point, facing the viewer.
struct Label {
  Point position;
  std::string text;
  Rgb colour;
  double size = 13;  ///< points at scale 1
};

struct LegendEntry {
  std::string text;
  Rgb colour;
  bool dashed = false;
  double opacity = 1;
};

/// A colour bar for the step-angle map.
struct ColourBar {
  std::string title;
  double minimum = 0, maximum = 1;
};

struct CameraSpec {
  Point focalPoint = Point::Zero();
  /// Unit vector from the focal point toward the camera.
  Point direction = Point::UnitZ();
  Point viewUp = Point::UnitY();
  /// Half the height of the view in world units (parallel) or the distance giving it (perspective).
  double halfHeight = 1;
  bool parallel = false;
  double viewAngle = 30;  ///< degrees, perspective only
};

struct Figure {
  std::string title, caption;
  /// Lines of text under the title (state readouts, warnings such as gimbal lock).
  std::vector<std::string> notes;
  std::vector<Polyline> lines;
  std::vector<Markers> markers;
  std::vector<Mesh> meshes;
  std::vector<Label> labels;
  std::vector<LegendEntry> legend;
  std::optional<ColourBar> colourBar;
  CameraSpec camera;
  Theme theme = Theme::light();
  double lightIntensity = 1;
};

/// A rectangle in image pixels, origin at the top left.
struct Rect {
  double x = 0, y = 0, width = 0, height = 0;
};

/// 2D text in image pixels: `y` is the baseline.
struct OverlayText {
  enum class Anchor { Left, Right, Centre };
  double x = 0, y = 0;
  std::string text;
  double size = 12;  ///< pixels
  Rgb colour;
  bool bold = false;
  Anchor anchor = Anchor::Left;
};

struct OverlayLine {
  std::vector<std::array<double, 2>> points;
  Rgb colour;
  double width = 2;
  bool dashed = false;
  double opacity = 1;
};

/// Where everything that is not 3D goes on an image of a given size: the rectangle the 3D
/// content is drawn in, the title, notes, caption, legend and colour bar. Both the VTK scene and
/// the vector figure draw exactly this.
struct Overlay {
  Rect plot;
  std::vector<OverlayText> texts;
  std::vector<OverlayLine> lines;
  /// The colour bar's gradient (step angle map, bottom = minimum), if any.
  std::optional<Rect> gradient;
};

Overlay layoutOverlay(const Figure& figure, int width, int height, double scale);

/// Splits a polyline into dashes of `dash` length with equal gaps (in the points' units).
std::vector<std::vector<Point>> dashPieces(const std::vector<Point>& points, double dash);

/// Bounds of everything drawn in 3D: {min, max}.
std::pair<Point, Point> figureBounds(const Figure& figure);

/// A camera looking at the centre of `bounds` from `azimuth` and `elevation` (degrees, about the
/// world z axis and up from the x-y plane), framing the bounds at `zoom` 1 with a margin.
CameraSpec frameBounds(const std::pair<Point, Point>& bounds, double azimuth, double elevation, double zoom,
                       bool parallel, double aspect);

/// The same framing looking along -`direction` with `viewUp` up on the screen.
CameraSpec frameBoundsAlong(const std::pair<Point, Point>& bounds, const Point& direction, const Point& viewUp, double zoom,
                            double aspect);

}  // namespace quatviz::viz
