#pragma once
/// @file vtk_figure.hpp
/// @brief Figures as VTK pipelines: the 3D content in one renderer, the overlay (title, legend,
/// colour bar, caption) in a second layer above it. The GUI embeds the same renderers.

#include <vtkSmartPointer.h>

#include <memory>
#include <optional>

#include "quatviz/viz/layout.hpp"

class vtkCamera;
class vtkRenderWindow;
class vtkRenderer;

namespace quatviz::viz {

/// Points `camera` as `spec` says, with a clipping range that holds everything in `figure`.
void applyCamera(vtkCamera* camera, const CameraSpec& spec, const Figure& figure);
/// Keeps the way `camera` looks (its direction, focal point, up and scale) and moves it back along
/// its line of sight until everything in `figure` is in front of it, within its clipping range:
/// a kept camera never cuts a figure that has grown (another projection, the long way).
void holdAllInDepth(vtkCamera* camera, const Figure& figure);
/// The camera's pose and parallel scale.
CameraSpec cameraSpecOf(vtkCamera* camera);

struct ViewLayoutOptions {
  /// Keep the renderer's camera (the one the student moved) and lay the labels out through it.
  bool keepCamera = false;
  /// Smallest text in pixels.
  double minTextPixels = 0;
  /// The body text's size in pixels (the window's), whatever the size of the view; unset: a
  /// share of the canvas, as on a page of its own.
  std::optional<double> textPixels = std::nullopt;
  /// The caption is kept whole however small the view (LayoutOptions::keepCaption).
  bool keepCaption = false;
};

/// The two renderers of a figure drawn into a window of `width` x `height` pixels.
struct FigureRenderers {
  vtkSmartPointer<vtkRenderer> scene, overlay;
};

/// @brief A figure's VTK pipeline that is updated in place: a new Figure of the same view reuses
/// the actors, mappers and shaders it already has and only replaces their data, which is what
/// keeps scrubbing and editing interactive.
class FigureView {
 public:
  FigureView();
  ~FigureView();
  FigureView(const FigureView&) = delete;
  FigureView& operator=(const FigureView&) = delete;

  /// Shows `figure` laid out for a window of `width` x `height` pixels.
  void update(const Figure& figure, int width, int height, const ViewLayoutOptions& options = {});
  const FigureRenderers& renderers() const { return renderers_; }
  /// The layout last shown.
  const FigureLayout& layout() const { return layout_; }
  /// Draws the page's texts (the default) or leaves them out from the next update on (what a
  /// check of where the texts' pixels fall compares with).
  void setTextShown(bool shown) { textShown_ = shown; }

 private:
  struct Pools;
  FigureRenderers renderers_;
  FigureLayout layout_;
  bool textShown_ = true;
  std::unique_ptr<Pools> pools_;
};

/// Builds the figure's renderers (not yet added to a window) for an image of width x height pixels.
/// `text` false leaves the page's texts out.
FigureRenderers buildRenderers(const Figure& figure, int width, int height, bool text = true);

/// Adds the renderers to `window` (layer 0 and 1), replacing what it showed.
/// Called again with the same renderers, it only brings the margins to the scene's background.
void showRenderers(vtkRenderWindow* window, const FigureRenderers& renderers);

}  // namespace quatviz::viz
