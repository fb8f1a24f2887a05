#pragma once
/// @file vtk_figure.hpp
/// @brief Figures as VTK pipelines: the 3D content in one renderer, the overlay (title, legend,
/// colour bar, caption) in a second layer above it. The GUI embeds the same renderers.

#include <vtkSmartPointer.h>

#include <memory>

#include "quatviz/viz/figure.hpp"

class vtkCamera;
class vtkRenderWindow;
class vtkRenderer;

namespace quatviz::viz {

/// Points `camera` as `spec` says, with a clipping range that holds everything in `figure`.
void applyCamera(vtkCamera* camera, const CameraSpec& spec, const Figure& figure);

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

  /// Shows `figure` in a window of `width` x `height` pixels; `scale` multiplies line widths
  /// and font sizes. The camera is set from the figure unless `keepCamera`.
  void update(const Figure& figure, int width, int height, double scale, bool keepCamera = false);
  const FigureRenderers& renderers() const { return renderers_; }

 private:
  struct Pools;
  FigureRenderers renderers_;
  std::unique_ptr<Pools> pools_;
};

/// Builds the figure's renderers (not yet added to a window). `scale` multiplies line widths and
/// font sizes, for images with more pixels per point.
FigureRenderers buildRenderers(const Figure& figure, int width, int height, double scale);

/// Adds the renderers to `window` (layer 0 and 1), replacing what it showed.
void showRenderers(vtkRenderWindow* window, const FigureRenderers& renderers);

}  // namespace quatviz::viz
