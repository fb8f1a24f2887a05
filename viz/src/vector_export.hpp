#pragma once
// Vector figures drawn with cairo from the Figure's geometry, projected through the same camera.
#include <ostream>

#include "quatviz/viz/figure.hpp"
#include "quatviz/viz/plots.hpp"
#include "quatviz/viz/render.hpp"

namespace quatviz::viz::detail {

/// Writes `figure` as an SVG or PDF page of width x height points to `out`.
void writeVectorFigure(const Figure& figure, FigureFormat format, int width, int height, double scale, std::ostream& out);

/// Writes the plots view -- `frame`'s text around `charts` laid out as the VTK chart matrix lays
/// them out -- as an SVG or PDF page.
void writeVectorCharts(const Figure& frame, const std::vector<Chart>& charts, FigureFormat format, int width, int height,
                       std::ostream& out);

}  // namespace quatviz::viz::detail
