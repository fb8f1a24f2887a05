#pragma once
/// @file plots.hpp
/// @brief The plots view: charts that answer the lesson -- every method's angular speed against t
/// with the key times marked; det M(t) and the loss of orthogonality for matrix interpolation; how
/// far slerp's two formulas differ; the scene's curve (G(u), s(t), v(t)); the incremental-rotation
/// drift against frames. Charts are part of the figure model (figure.hpp) and laid out with it.

#include <vector>

#include "quatviz/viz/figure.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::viz {

/// The charts of the plots view, computed from core's numbers.
std::vector<Chart> buildCharts(const SampledScene& scene, const ViewOptions& options);

/// The plots view: the charts with the figure's title, notes, legend and caption.
Figure buildPlotsFigure(const SampledScene& scene, const ViewOptions& options);

}  // namespace quatviz::viz
