#pragma once
// The one painter of a laid-out page: cairo draws it onto an image (the VTK views' 2D layer and
// so every PNG), an SVG or a PDF alike.
#include <cairo.h>

#include <string>

#include "quatviz/viz/layout.hpp"

namespace quatviz::viz::detail {

void setColour(cairo_t* cr, const Rgb& c, double alpha = 1);

/// Draws the page's rectangles, lines, glyphs and (unless `withText` is false) texts.
void paintPage(cairo_t* cr, const FigureLayout& layout, const Theme& theme, bool withText = true);

/// The page's texts as SVG <text> elements (real, searchable text), in page pixels.
std::string svgTexts(const FigureLayout& layout);

/// The figures' font, as cairo names it.
inline constexpr const char* kFontFamily = "DejaVu Sans";

}  // namespace quatviz::viz::detail
