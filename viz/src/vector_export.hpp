#pragma once
// Vector figures drawn with cairo from the Figure's geometry, projected through the same camera.
#include <ostream>

#include "quatviz/viz/figure.hpp"
#include "quatviz/viz/render.hpp"

namespace quatviz::viz::detail {

/// Writes `figure` as an SVG or PDF page of width x height points to `out`.
void writeVectorFigure(const Figure& figure, FigureFormat format, int width, int height, std::ostream& out);

}  // namespace quatviz::viz::detail
