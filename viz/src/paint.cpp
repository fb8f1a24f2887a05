#include "paint.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <unordered_map>

namespace quatviz::viz {

namespace {

/// Unhinted outlines at unhinted (linearly scaled) advances, on every surface: the image of a PNG
/// places its glyphs where the layout measured them, as a PDF or SVG does, at any size.
void useLayoutFontOptions(cairo_t* cr) {
  std::unique_ptr<cairo_font_options_t, decltype(&cairo_font_options_destroy)> options(cairo_font_options_create(),
                                                                                      cairo_font_options_destroy);
  cairo_font_options_set_hint_metrics(options.get(), CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options.get(), CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_antialias(options.get(), CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, options.get());
}

void selectFont(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, detail::kFontFamily, CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

/// A context on a 1 x 1 image, for measuring text.
cairo_t* measuringContext() {
  static std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1),
                                                                                    cairo_surface_destroy);
  static std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context = [] {
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
    useLayoutFontOptions(cr.get());
    return cr;
  }();
  return context.get();
}

}  // namespace

double textWidth(const std::string& text, double size, bool bold) {
  // Measured at 100 px and scaled: unhinted advances grow linearly with the size, so this is the
  // width drawn at any size. A page measures the same texts on every update (its ticks, legend,
  // landmarks): each is measured once.
  thread_local std::unordered_map<std::string, double> measured[2];
  auto& widths = measured[bold ? 1 : 0];
  auto known = widths.find(text);
  if (known == widths.end()) {
    cairo_t* cr = measuringContext();
    selectFont(cr, 100, bold);
    cairo_text_extents_t extents;
    cairo_text_extents(cr, text.c_str(), &extents);
    // Bounded: the texts of a session are few, those of a long one (every time readout) not.
    if (widths.size() >= 4096) widths.clear();
    known = widths.emplace(text, extents.x_advance).first;
  }
  return known->second * size / 100;
}

namespace detail {

void setColour(cairo_t* cr, const Rgb& c, double alpha) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

namespace {

void glyphPath(cairo_t* cr, const PageGlyph& g) {
  const double r = g.size / 2;
  switch (g.shape) {
    case MarkerShape::Circle:
      cairo_new_sub_path(cr);
      cairo_arc(cr, g.x, g.y, r, 0, 2 * M_PI);
      break;
    case MarkerShape::Square: cairo_rectangle(cr, g.x - 0.88 * r, g.y - 0.88 * r, 1.76 * r, 1.76 * r); break;
    case MarkerShape::Diamond:
      cairo_move_to(cr, g.x, g.y - 1.15 * r);
      cairo_line_to(cr, g.x + 1.15 * r, g.y);
      cairo_line_to(cr, g.x, g.y + 1.15 * r);
      cairo_line_to(cr, g.x - 1.15 * r, g.y);
      cairo_close_path(cr);
      break;
    case MarkerShape::TriangleUp:
    case MarkerShape::TriangleDown: {
      const double s = g.shape == MarkerShape::TriangleUp ? 1 : -1;
      cairo_move_to(cr, g.x, g.y - s * 1.2 * r);
      cairo_line_to(cr, g.x + 1.1 * r, g.y + s * 0.75 * r);
      cairo_line_to(cr, g.x - 1.1 * r, g.y + s * 0.75 * r);
      cairo_close_path(cr);
      break;
    }
  }
}

void roundedRect(cairo_t* cr, const Rect& r, double radius) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, r.right() - radius, r.y + radius, radius, -M_PI / 2, 0);
  cairo_arc(cr, r.right() - radius, r.bottom() - radius, radius, 0, M_PI / 2);
  cairo_arc(cr, r.x + radius, r.bottom() - radius, radius, M_PI / 2, M_PI);
  cairo_arc(cr, r.x + radius, r.y + radius, radius, M_PI, 1.5 * M_PI);
  cairo_close_path(cr);
}

/// The patch a label sits on: a little larger than its glyphs.
Rect backing(const PageText& t) {
  const double pad = 0.15 * t.size;
  return {t.box.x - pad, t.box.y, t.box.width + 2 * pad, t.box.height};
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace

void paintPage(cairo_t* cr, const FigureLayout& layout, const Theme& theme, bool withText) {
  useLayoutFontOptions(cr);
  for (const auto& r : layout.rects) {
    if (r.gradient) {
      // The step-angle map, minimum at the bottom.
      std::unique_ptr<cairo_pattern_t, decltype(&cairo_pattern_destroy)> pattern(
          cairo_pattern_create_linear(0, r.rect.bottom(), 0, r.rect.y), cairo_pattern_destroy);
      for (int k = 0; k <= 8; ++k) {
        const Rgb c = scaleColour(r.scale, k / 8.0, theme);
        cairo_pattern_add_color_stop_rgb(pattern.get(), k / 8.0, c.r, c.g, c.b);
      }
      cairo_set_source(cr, pattern.get());
    } else {
      setColour(cr, r.colour, r.opacity);
    }
    cairo_rectangle(cr, r.rect.x, r.rect.y, r.rect.width, r.rect.height);
    cairo_fill(cr);
  }
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const auto& line : layout.lines) {
    if (line.points.size() < 2) continue;
    cairo_save(cr);
    if (line.clip) {
      cairo_rectangle(cr, line.clip->x, line.clip->y, line.clip->width, line.clip->height);
      cairo_clip(cr);
    }
    const auto& pattern = dashPattern(line.dash);
    std::vector<double> dashes;
    for (double d : pattern) dashes.push_back(d * line.dashUnit);
    cairo_set_dash(cr, dashes.data(), static_cast<int>(dashes.size()), 0);
    cairo_move_to(cr, line.points[0][0], line.points[0][1]);
    for (std::size_t i = 1; i < line.points.size(); ++i) cairo_line_to(cr, line.points[i][0], line.points[i][1]);
    setColour(cr, line.colour, line.opacity);
    cairo_set_line_width(cr, line.width);
    cairo_stroke(cr);
    cairo_restore(cr);
  }
  for (const auto& g : layout.glyphs) {
    glyphPath(cr, g);
    setColour(cr, g.fill);
    cairo_fill_preserve(cr);
    setColour(cr, g.outline);
    cairo_set_line_width(cr, g.outlineWidth);
    cairo_stroke(cr);
  }
  for (const auto& t : layout.texts) {
    if (t.backed) {
      roundedRect(cr, backing(t), 0.2 * t.size);
      setColour(cr, theme.background, 0.8);
      cairo_fill(cr);
    }
    if (!withText) continue;
    selectFont(cr, t.size, t.bold);
    setColour(cr, t.colour);
    cairo_move_to(cr, t.box.x, t.y);
    cairo_show_text(cr, t.text.c_str());
  }
}

std::string svgTexts(const FigureLayout& layout) {
  std::string out = "<g font-family=\"DejaVu Sans, sans-serif\">\n";
  for (const auto& t : layout.texts) {
    char head[256];
    std::snprintf(head, sizeof head, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"%.2f\" fill=\"%s\"%s>", t.box.x, t.y, t.size,
                  hex(t.colour).c_str(), t.bold ? " font-weight=\"bold\"" : "");
    out += head + escape(t.text) + "</text>\n";
  }
  return out + "</g>\n";
}

}  // namespace detail
}  // namespace quatviz::viz
