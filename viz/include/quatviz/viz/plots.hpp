#pragma once
/// @file plots.hpp
/// @brief The plots view: charts that answer each lesson's question. Gimbal lock: the three
/// angles over t and how close each path comes to the lock (|cos| of the middle angle), the lock
/// marked. The projections lesson: how each map of S³ stretches slerp's equal steps. Otherwise every
/// method's angular speed against t with the key times marked (the long way beside the short way;
/// a series far above the rest cut at the top with its peak written), det M(t) and the loss of
/// orthogonality for matrix interpolation, how far slerp's two formulas differ, the angular
/// acceleration beside the space-time optimum, and for curves through many keys where the
/// direction of angular velocity jumps. The curve lessons: G(u) by table and quadrature, or the
/// easing's s(t) and v(t); the incremental drift against frames on axes from 0. Series that are not
/// methods are drawn in the axis colours or the theme's ink, never in a method's colour. Charts are
/// part of the figure model (figure.hpp) and laid out with it.

#include <vector>

#include "quatviz/viz/figure.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::viz {

/// The charts of the plots view, computed from core's numbers.
std::vector<Chart> buildCharts(const SampledScene& scene, const ViewOptions& options);

/// The plots view: the charts with the figure's title, notes, legend and caption.
Figure buildPlotsFigure(const SampledScene& scene, const ViewOptions& options);

}  // namespace quatviz::viz
