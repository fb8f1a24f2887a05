#pragma once
/// @file render.hpp
/// @brief Offscreen figures: a scene and a view to a PNG (any size, anti-aliased), or to a true
/// vector SVG or PDF. Files are written atomically.

#include <filesystem>
#include <functional>
#include <optional>

#include "quatviz/sampled_scene.hpp"

#include <vtkSmartPointer.h>

class vtkImageData;
class vtkRenderWindow;

namespace quatviz::viz {

enum class FigureFormat { Png, Svg, Pdf };

/// The format of an output path, from its extension (.png, .svg, .pdf); throws InvalidInput.
FigureFormat formatOf(const std::filesystem::path& path);

struct RenderRequest {
  ViewKind view = ViewKind::S3;
  int width = 1200, height = 900;
  /// Pixels per point: the image is width*scale x height*scale, lines and text scaled alike.
  double scale = 1;
  std::optional<ThemeKind> theme;
  std::optional<double> time;
  /// A method of the scene drawn forward, the others faded; empty for none.
  std::string highlight;
  /// Draw the figure's texts; false leaves them out of a PNG (a check of where the texts' pixels
  /// fall compares the two).
  bool text = true;
};

/// Smallest and largest image side, in points and in pixels (after scaling).
inline constexpr int kMinImageSide = 64;
inline constexpr int kMaxImageSide = 16384;
/// Largest number of pixels a point.
inline constexpr double kMaxScale = 16;

/// The one check of a request's limits, for every front-end: each side of the size in
/// [kMinImageSide, kMaxImageSide] points and, times the scale, pixels; the scale in
/// (0, kMaxScale]; the time finite. Throws InvalidInput about field "size", "scale" or "time".
void validate(const RenderRequest& request);

/// Throws InvalidInput with what to do when there is no X display to render with.
void requireDisplay();

/// Builds the figure `request` asks for without drawing it: throws InvalidInput when the scene
/// cannot be shown so (checked before any file of a batch is written).
void checkFigure(const SampledScene& scene, const RenderRequest& request);

/// Renders `scene` as `request` says and writes `output` (format from its extension).
void renderFigure(const SampledScene& scene, const RenderRequest& request, const std::filesystem::path& output);

/// The RGB pixels of the view, as renderFigure would write them to a PNG: width*scale x
/// height*scale, rows from the top, 3 bytes a pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};
Image renderImage(const SampledScene& scene, const RenderRequest& request);

/// The image as VTK image data (rows from the bottom), for VTK's writers and comparisons.
vtkSmartPointer<vtkImageData> toVtkImage(const Image& image);

/// Renders `frames` images of the view at times evenly spread over the keys, and writes them as
/// PNG files FRAME-0000.png ... into the folder `output` (made if missing), or as an Ogg Theora
/// video when `output` ends in .ogv (written to a temporary file beside it, then renamed).
/// `progress`, if given, is told after each frame how many are done; returning false cancels the
/// export, which then removes what it wrote and returns false.
bool renderAnimation(const SampledScene& scene, RenderRequest request, int frames, const std::filesystem::path& output,
                     const std::function<bool(int done, int total)>& progress = {});

}  // namespace quatviz::viz
