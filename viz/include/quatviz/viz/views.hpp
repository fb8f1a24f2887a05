#pragma once
/// @file views.hpp
/// @brief The scene builders: a sampled scene and the current time in, a Figure out. The S^3 view, the
/// body view, the gimbal view and the curve view are Figures; the plots are VTK charts (plots.hpp).

#include <optional>

#include "quatviz/app/caption.hpp"
#include "quatviz/sampled_scene.hpp"
#include "quatviz/viz/figure.hpp"

namespace quatviz::viz {

struct ViewOptions {
  /// Current time (clamped to the key range by the builders).
  double time = 0;
  Theme theme = Theme::light();
  /// Width / height of the image, for framing.
  double aspect = 4.0 / 3.0;
  /// The page's height in pixels and the layout's least text size (LayoutOptions::minTextPixels)
  /// when they are known (the window): a view that sizes its cells to its text plans for the text
  /// as large as the layout will make it. 0: a page of `aspect` with no least text size.
  double pageHeight = 0, minTextPixels = 0;
  /// The window's body text size in pixels (LayoutOptions::textPixels), when it sets one.
  std::optional<double> textPixels = std::nullopt;
  /// The caption is laid out whole (LayoutOptions::keepCaption: the window's teaching view).
  bool keepCaption = false;
  /// A method brought forward, the others faded (highlightMethod); empty for none.
  std::string highlight;

  /// The scene's own time and theme.
  static ViewOptions of(const Scene& scene, double aspect);
};

/// Every selected method's path on S^3, projected to 3D, with its samples coloured by step angle,
/// the keys, the reference surface, the axes and, when the scene asks, the antipodal copies and
/// the long-way slerp.
Figure buildS3Figure(const SampledScene& scene, const ViewOptions& options);

/// A grid of bodies: a row per method (methods that turn the body alike share one), a column per
/// pose the lesson needs: the keys, the events found in the samples (the gimbal lock, the least
/// det M, a key where the angular speed jumps), now, and evenly spaced times between two keys;
/// under each body what it shows (the angle turned so far, the Euler angles, det M, ‖q‖², ω).
Figure buildBodyFigure(const SampledScene& scene, const ViewOptions& options);

/// Three nested gimbal rings turned by the Euler or fixed angles at the current time.
Figure buildGimbalFigure(const SampledScene& scene, const ViewOptions& options);

/// The scene's position curve sampled uniformly in u, uniformly in arc length (table and
/// quadrature) and with the scene's easing, one row each.
Figure buildCurveFigure(const SampledScene& scene, const ViewOptions& options);

/// The great circle through the keys of the current segment, drawn exactly in the plane they
/// span in R^4: lerp's chord, nlerp and slerp on the arc, q2 and -q2, the short and long arc.
Figure buildCircleFigure(const SampledScene& scene, const ViewOptions& options);

/// The same paths in all four projections side by side (stereographic, log ball, hemisphere, Hopf).
Figure buildProjectionsFigure(const SampledScene& scene, const ViewOptions& options);

/// What the first two keys do to the scene's vector: v, q v q⁻¹ along its circle about q's axis,
/// with "products" both compositions step by step; and v carried by each method over time.
Figure buildRotateFigure(const SampledScene& scene, const ViewOptions& options);

/// The scene's shape keys (as given, at their times) and the blended shape at evenly spaced times,
/// turned by the scene's first method. Throws InvalidInput without a "shape".
Figure buildShapeFigure(const SampledScene& scene, const ViewOptions& options);

/// The scene's sphere edited by its RBF handles, one panel per kernel: the sphere before (faint)
/// and after, the handles' arrows and pins, each system's condition number. Throws InvalidInput
/// without an "rbf".
Figure buildRbfFigure(const SampledScene& scene, const ViewOptions& options);

/// The builder for `view`, with the view's caption (its numbers computed, app::viewCaption).
/// Throws InvalidInput when the scene lacks what the view needs.
Figure buildFigure(const SampledScene& scene, ViewKind view, const ViewOptions& options);

/// The Euler or fixed order the gimbal view uses (app::gimbalMethod).
using app::gimbalMethod;

/// The time at the start and end of the scene's keys.
std::pair<double, double> timeRange(const Scene& scene);

}  // namespace quatviz::viz
