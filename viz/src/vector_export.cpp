#include "vector_export.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>

#include "paint.hpp"

namespace quatviz::viz::detail {

namespace {

/// A point on the page, in pixels.
struct Pt {
  double x = 0, y = 0;
};

/// What the 3D content becomes on the page: strokes (pieces of lines), shaded balls (markers)
/// and flat faces (mesh triangles), each drawn whole at one depth.
enum class Kind { Stroke, Ball, Face };

struct Item {
  double depth = 0;
  Kind kind = Kind::Stroke;
  /// Stroke: polylines; Face: triangles; Ball: its centre. Several when items of one look that
  /// follow one another are drawn as one path.
  std::vector<std::vector<Pt>> paths;
  Rgb colour;
  double width = 0;  ///< Stroke: the line's width; Ball: the radius
  double opacity = 1;
};

/// Points closer than this (pixels) to the previous one of a line add nothing visible.
constexpr double kLineStep = 0.25;

/// The colour as the page can show it: 8 bits a channel (so faces of one shade are one colour).
Rgb quantized(const Rgb& c) {
  auto q = [](double v) { return std::round(std::clamp(v, 0.0, 1.0) * 255) / 255; };
  return {q(c.r), q(c.g), q(c.b)};
}

bool sameLook(const Item& a, const Item& b) {
  return a.kind == b.kind && a.colour.r == b.colour.r && a.colour.g == b.colour.g && a.colour.b == b.colour.b && a.width == b.width &&
         a.opacity == b.opacity;
}

/// Which of the page's samples (a grid of `scale` x `scale` a pixel over the plot area) the
/// nearer items already cover with opaque paint.
class Coverage {
 public:
  explicit Coverage(const Rect& plot) : plot_(plot) {
    const double area = std::max(plot.width * plot.height, 1.0);
    scale_ = std::clamp(int(std::sqrt(12e6 / area)), 1, 4);
    columns_ = std::max(1, int(std::ceil(plot.width * scale_)));
    rows_ = std::max(1, int(std::ceil(plot.height * scale_)));
    covered_.assign(static_cast<std::size_t>(columns_) * rows_, 0);
  }

  /// Whether `item` shows on a sample not yet covered; an opaque item then covers its samples.
  bool show(const Item& item) {
    bool visible = false;
    const bool opaque = item.opacity >= 1;
    const double spacing = 1.0 / scale_;
    auto visit = [&](int c, int r) {
      unsigned char& s = covered_[static_cast<std::size_t>(r) * columns_ + c];
      if (!s) visible = true;
      if (opaque) s = 1;
    };
    switch (item.kind) {
      case Kind::Face:
        for (const auto& t : item.paths) triangle(t[0], t[1], t[2], visit);
        break;
      case Kind::Ball: {
        // A ball smaller than the samples still shows where nothing covers it.
        const Pt c = item.paths[0][0];
        disc(c, std::max(item.width, 0.75 * spacing), item.width, visit);
        break;
      }
      case Kind::Stroke:
        for (const auto& p : item.paths) {
          for (std::size_t i = 0; i + 1 < p.size(); ++i) segment(p[i], p[i + 1], std::max(item.width / 2, 0.75 * spacing), item.width / 2, visit);
          if (p.size() == 1) disc(p[0], std::max(item.width / 2, 0.75 * spacing), item.width / 2, visit);
        }
        break;
    }
    return visible;
  }

 private:
  /// The sample at column c, row r sits at the centre of its cell.
  Pt sample(int c, int r) const { return {plot_.x + (c + 0.5) / scale_, plot_.y + (r + 0.5) / scale_}; }
  /// The sample column or row at or before a coordinate (clamped: a point far off the page).
  int column(double x) const { return int(std::floor(std::clamp((x - plot_.x) * scale_ - 0.5, -2.0, columns_ + 1.0))); }
  int row(double y) const { return int(std::floor(std::clamp((y - plot_.y) * scale_ - 0.5, -2.0, rows_ + 1.0))); }

  template <typename F>
  void box(double x0, double y0, double x1, double y1, F&& f) const {
    if (!(std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) && std::isfinite(y1))) return;
    const int c0 = std::max(column(x0), 0), c1 = std::min(column(x1) + 1, columns_ - 1);
    const int r0 = std::max(row(y0), 0), r1 = std::min(row(y1) + 1, rows_ - 1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) f(c, r);
    }
  }

  template <typename Visit>
  void triangle(Pt a, Pt b, Pt c, Visit& visit) const {
    const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (area == 0) return;
    if (area < 0) std::swap(b, c);
    auto edge = [](Pt p, Pt q, Pt s) { return (q.x - p.x) * (s.y - p.y) - (q.y - p.y) * (s.x - p.x); };
    box(std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}), [&](int col, int r) {
      const Pt s = sample(col, r);
      if (edge(a, b, s) >= 0 && edge(b, c, s) >= 0 && edge(c, a, s) >= 0) visit(col, r);
    });
  }

  /// Samples within `test` of the centre are tested; the opaque cover is `cover` wide.
  template <typename Visit>
  void disc(Pt centre, double test, double cover, Visit& visit) {
    box(centre.x - test, centre.y - test, centre.x + test, centre.y + test, [&](int c, int r) {
      const Pt s = sample(c, r);
      const double d2 = (s.x - centre.x) * (s.x - centre.x) + (s.y - centre.y) * (s.y - centre.y);
      if (d2 <= cover * cover) visit(c, r);
      else if (d2 <= test * test) testOnly(c, r, visit);
    });
  }

  template <typename Visit>
  void segment(Pt p, Pt q, double test, double cover, Visit& visit) {
    const double dx = q.x - p.x, dy = q.y - p.y, length2 = dx * dx + dy * dy;
    box(std::min(p.x, q.x) - test, std::min(p.y, q.y) - test, std::max(p.x, q.x) + test, std::max(p.y, q.y) + test, [&](int c, int r) {
      const Pt s = sample(c, r);
      const double t = length2 > 0 ? std::clamp(((s.x - p.x) * dx + (s.y - p.y) * dy) / length2, 0.0, 1.0) : 0;
      const double ex = s.x - (p.x + t * dx), ey = s.y - (p.y + t * dy), d2 = ex * ex + ey * ey;
      if (d2 <= cover * cover) visit(c, r);
      else if (d2 <= test * test) testOnly(c, r, visit);
    });
  }

  /// A sample the item shows on (if free) but does not cover.
  template <typename Visit>
  void testOnly(int c, int r, Visit& visit) {
    unsigned char& s = covered_[static_cast<std::size_t>(r) * columns_ + c];
    const unsigned char before = s;
    visit(c, r);
    s = before;
  }

  Rect plot_;
  int scale_ = 1, columns_ = 1, rows_ = 1;
  std::vector<unsigned char> covered_;
};

/// The points of a line the page can tell apart: each at least kLineStep from the one before,
/// the line's ends kept.
std::vector<Pt> distinctPoints(const std::vector<Pt>& line) {
  std::vector<Pt> points;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const Pt& p = line[i];
    const bool close = !points.empty() && std::hypot(p.x - points.back().x, p.y - points.back().y) < kLineStep;
    if (close && i + 1 < line.size()) continue;
    if (close && points.size() >= 2) points.back() = p;
    else points.push_back(p);
  }
  return points;
}

/// The figure's 3D content as page items, far to near (the painter's algorithm), without what the
/// page cannot show: points of a line closer than a quarter pixel, faces seen edge-on, and items
/// the nearer opaque ones cover (or too small to cover a sample); items of one look that follow
/// one another are joined.
std::vector<Item> pageItems(const Figure& figure, const FigureLayout& layout) {
  const ScreenProjection project(layout.camera, layout.plot);
  const double unit = layout.unit;
  std::vector<Item> items;
  for (const auto& line : figure.lines) {
    const double dashUnit = 4 * unit * std::max(line.width / 2.5, 0.6) / project.pixelsPerUnit();
    const auto pieces = line.dash != Dash::Solid ? dashPieces(line.points, line.dash, dashUnit) : std::vector<std::vector<Point>>{line.points};
    // Lines keep their exact colour (few paths; a method's colour is found in the file).
    const Rgb& colour = line.colour;
    for (const auto& piece : pieces) {
      if (piece.size() < 2) continue;
      std::vector<ScreenProjection::Projected> projected;
      for (const auto& q : piece) projected.push_back(project(q));
      // Short runs so that lines and bodies occlude one another correctly; within a run only the
      // points the page can tell apart (each run keeps its ends, and so its depth and place).
      constexpr std::size_t run = 4;
      for (std::size_t start = 0; start + 1 < projected.size(); start += run) {
        const std::size_t end = std::min(start + run, projected.size() - 1);
        double depth = 0;
        std::vector<Pt> points;
        for (std::size_t i = start; i <= end; ++i) {
          depth += projected[i].depth;
          points.push_back({projected[i].x, projected[i].y});
        }
        items.push_back({depth / double(end - start + 1), Kind::Stroke, {distinctPoints(points)}, colour, line.width * unit, line.opacity});
      }
    }
  }
  for (const auto& m : figure.markers) {
    for (std::size_t i = 0; i < m.centres.size(); ++i) {
      const auto c = project(m.centres[i]);
      items.push_back({c.depth, Kind::Ball, {{{c.x, c.y}}}, quantized(m.colours[i]), m.size * unit / 2, m.opacity});
    }
  }
  const Point toViewer = layout.camera.direction;
  for (const auto& mesh : figure.meshes) {
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
      const auto& t = mesh.triangles[k];
      const Rgb& base = k < mesh.triangleColours.size() ? mesh.triangleColours[k] : mesh.colour;
      const Point& a = mesh.vertices[static_cast<std::size_t>(t[0])];
      const Point& b = mesh.vertices[static_cast<std::size_t>(t[1])];
      const Point& c = mesh.vertices[static_cast<std::size_t>(t[2])];
      const Point n = (b - a).cross(c - a);
      if (!(n.norm() > 0)) continue;
      const auto pa = project(a), pb = project(b), pc = project(c);
      // Counter-clockwise on the page, so that faces joined into one path add up, never cancel.
      const double area = (pb.x - pa.x) * (pc.y - pa.y) - (pb.y - pa.y) * (pc.x - pa.x);
      if (area == 0) continue;  // seen edge-on: VTK draws nothing either
      std::vector<Pt> face = {{pa.x, pa.y}, {pb.x, pb.y}, {pc.x, pc.y}};
      if (area < 0) std::swap(face[1], face[2]);
      // The VTK scene's lighting: a headlight, the mesh's ambient share, the rest diffuse, two-sided.
      const double shade = std::clamp((mesh.ambient + (1 - mesh.ambient) * std::abs(n.normalized().dot(toViewer))) * figure.lightIntensity, 0.0, 1.0);
      items.push_back({(pa.depth + pb.depth + pc.depth) / 3, Kind::Face, {std::move(face)},
                       quantized({base.r * shade, base.g * shade, base.b * shade}), 0, mesh.opacity});
    }
  }
  // Depth grows away from the viewer: the farthest first.
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.depth > b.depth; });

  // Near to far: what nearer opaque items cover is never seen.
  Coverage coverage(layout.plot);
  std::vector<char> shown(items.size());
  for (std::size_t i = items.size(); i-- > 0;) shown[i] = coverage.show(items[i]);
  std::vector<Item> kept;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!shown[i]) continue;
    // Opaque faces and strokes of one look drawn one after another are one path (faces all turn
    // the same way, so their union is filled; translucent ones would blend once instead of twice).
    if (!kept.empty() && items[i].kind != Kind::Ball && items[i].opacity >= 1 && sameLook(kept.back(), items[i])) {
      auto& paths = kept.back().paths;
      for (auto& p : items[i].paths) {
        // A run that goes on where the last one ended continues its line.
        if (items[i].kind == Kind::Stroke && paths.back().back().x == p.front().x && paths.back().back().y == p.front().y) {
          paths.back().insert(paths.back().end(), p.begin() + 1, p.end());
        } else {
          paths.push_back(std::move(p));
        }
      }
      continue;
    }
    kept.push_back(std::move(items[i]));
  }
  for (auto& item : kept) {
    if (item.kind == Kind::Stroke) {
      for (auto& p : item.paths) p = distinctPoints(p);
    }
  }
  return kept;
}

// --- cairo (PDF) ---------------------------------------------------------------------------

void drawItem(cairo_t* cr, const Item& item, double unit) {
  switch (item.kind) {
    case Kind::Stroke:
      for (const auto& p : item.paths) {
        cairo_move_to(cr, p[0].x, p[0].y);
        for (std::size_t i = 1; i < p.size(); ++i) cairo_line_to(cr, p[i].x, p[i].y);
      }
      setColour(cr, item.colour, item.opacity);
      cairo_set_line_width(cr, item.width);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      cairo_stroke(cr);
      break;
    case Kind::Ball: {
      // A shaded ball, as VTK draws its point sprites: lit from the upper left.
      const Pt c = item.paths[0][0];
      const double r = item.width;
      const Rgb& colour = item.colour;
      std::unique_ptr<cairo_pattern_t, decltype(&cairo_pattern_destroy)> ball(
          cairo_pattern_create_radial(c.x - 0.35 * r, c.y - 0.35 * r, 0.1 * r, c.x, c.y, r), cairo_pattern_destroy);
      cairo_pattern_add_color_stop_rgba(ball.get(), 0, std::min(colour.r + 0.35, 1.0), std::min(colour.g + 0.35, 1.0),
                                        std::min(colour.b + 0.35, 1.0), item.opacity);
      cairo_pattern_add_color_stop_rgba(ball.get(), 1, colour.r * 0.7, colour.g * 0.7, colour.b * 0.7, item.opacity);
      cairo_new_sub_path(cr);
      cairo_arc(cr, c.x, c.y, r, 0, 2 * M_PI);
      cairo_set_source(cr, ball.get());
      cairo_fill(cr);
      break;
    }
    case Kind::Face:
      for (const auto& t : item.paths) {
        cairo_move_to(cr, t[0].x, t[0].y);
        cairo_line_to(cr, t[1].x, t[1].y);
        cairo_line_to(cr, t[2].x, t[2].y);
        cairo_close_path(cr);
      }
      setColour(cr, item.colour, item.opacity);
      cairo_fill_preserve(cr);
      // A hairline in the same colour hides the seams between triangles.
      cairo_set_line_width(cr, 0.4 * unit);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      cairo_stroke(cr);
      break;
  }
}

cairo_status_t writeToStream(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return out->good() ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

/// A cairo page writing to a stream; finish() checks that everything was written.
class Page {
 public:
  Page(FigureFormat format, int width, int height, std::ostream& out)
      : surface_(format == FigureFormat::Svg ? cairo_svg_surface_create_for_stream(writeToStream, &out, width, height)
                                             : cairo_pdf_surface_create_for_stream(writeToStream, &out, width, height),
                 cairo_surface_destroy),
        context_(cairo_create(surface_.get()), cairo_destroy) {}
  cairo_t* get() const { return context_.get(); }
  void finish() {
    cairo_show_page(context_.get());
    context_.reset();
    cairo_surface_finish(surface_.get());
    if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS) {
      throw IoError(std::string("the vector figure could not be written: ") + cairo_status_to_string(cairo_surface_status(surface_.get())));
    }
  }

 private:
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface_;
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context_;
};

// --- SVG -----------------------------------------------------------------------------------

/// A number in hundredths, as SVG reads it: no trailing zeros, no leading zero before the point.
void appendHundredths(std::string& out, std::int64_t v) {
  if (v < 0) out += '-', v = -v;
  const std::int64_t whole = v / 100, frac = v % 100;
  if (whole != 0 || frac == 0) out += std::to_string(whole);
  if (frac != 0) {
    out += '.';
    out += char('0' + frac / 10);
    if (frac % 10) out += char('0' + frac % 10);
  }
}

std::int64_t hundredths(double v) { return std::llround(std::clamp(v, -1e9, 1e9) * 100); }

/// `v` with two decimals at most.
std::string number(double v) {
  std::string s;
  appendHundredths(s, hundredths(v));
  return s;
}

/// Separates a number from the one before it (a minus sign does so by itself).
void appendCoordinate(std::string& out, std::int64_t v, bool first) {
  if (!first && v >= 0) out += ' ';
  appendHundredths(out, v);
}

/// Path data: each piece from an absolute start, then relative steps (short numbers).
std::string pathData(const std::vector<std::vector<Pt>>& paths, bool closed) {
  std::string d;
  for (const auto& p : paths) {
    std::int64_t x = hundredths(p[0].x), y = hundredths(p[0].y);
    d += 'M';
    appendCoordinate(d, x, true);
    appendCoordinate(d, y, false);
    bool first = true;
    for (std::size_t i = 1; i < p.size(); ++i) {
      const std::int64_t nx = hundredths(p[i].x), ny = hundredths(p[i].y);
      if (first) d += 'l';
      appendCoordinate(d, nx - x, first);
      appendCoordinate(d, ny - y, false);
      first = false;
      x = nx, y = ny;
    }
    if (closed) d += 'z';
  }
  return d;
}

/// rgb(R%,G%,B%) with two decimals: the notation of cairo's SVG.
std::string percentages(const Rgb& c) { return "rgb(" + number(c.r * 100) + "%," + number(c.g * 100) + "%," + number(c.b * 100) + "%)"; }

/// The 3D content as SVG elements, and the gradients its balls use.
struct SvgContent {
  std::string defs, body;
};

SvgContent svgItems(const std::vector<Item>& items) {
  SvgContent out;
  std::map<std::tuple<double, double, double, double>, std::string> gradients;
  for (const auto& item : items) {
    switch (item.kind) {
      case Kind::Stroke:
        out.body += "<path style=\"fill:none;stroke:" + percentages(item.colour) + ";stroke-width:" + number(item.width) +
                    (item.opacity < 1 ? ";stroke-opacity:" + number(item.opacity) : "") + "\" d=\"" + pathData(item.paths, false) + "\"/>\n";
        break;
      case Kind::Face: {
        const std::string colour = hex(item.colour);
        out.body += "<path fill=\"" + colour + "\" stroke=\"" + colour + "\"";
        if (item.opacity < 1) out.body += " fill-opacity=\"" + number(item.opacity) + "\" stroke-opacity=\"" + number(item.opacity) + "\"";
        out.body += " d=\"" + pathData(item.paths, true) + "\"/>\n";
        break;
      }
      case Kind::Ball: {
        // One gradient per colour, in the ball's own box: lit from the upper left.
        const Rgb& c = item.colour;
        auto [at, added] = gradients.try_emplace({c.r, c.g, c.b, item.opacity}, "qv-ball" + std::to_string(gradients.size()));
        if (added) {
          const Rgb light{std::min(c.r + 0.35, 1.0), std::min(c.g + 0.35, 1.0), std::min(c.b + 0.35, 1.0)};
          const Rgb dark{c.r * 0.7, c.g * 0.7, c.b * 0.7};
          const std::string opacity = item.opacity < 1 ? " stop-opacity=\"" + number(item.opacity) + "\"" : "";
          out.defs += "<radialGradient id=\"" + at->second + "\" cx=\".5\" cy=\".5\" r=\".5\" fx=\".33\" fy=\".33\">" + "<stop offset=\"0\" stop-color=\"" +
                      hex(light) + "\"" + opacity + "/><stop offset=\"1\" stop-color=\"" + hex(dark) + "\"" + opacity + "/></radialGradient>\n";
        }
        const Pt p = item.paths[0][0];
        out.body += "<circle cx=\"" + number(p.x) + "\" cy=\"" + number(p.y) + "\" r=\"" + number(item.width) + "\" fill=\"url(#" + at->second + ")\"/>\n";
        break;
      }
    }
  }
  return out;
}

/// The SVG that cairo wrote, without its XML declaration and root element: its content only.
std::string svgContent(const std::string& document) {
  const std::size_t open = document.find("<svg");
  const std::size_t start = open == std::string::npos ? std::string::npos : document.find('>', open);
  const std::size_t end = document.rfind("</svg>");
  if (start == std::string::npos || end == std::string::npos || end < start) throw IoError("the SVG figure could not be written");
  return document.substr(start + 1, end - start - 1);
}

}  // namespace

void writeVectorFigure(const Figure& figure, FigureFormat format, int width, int height, std::ostream& out) {
  const FigureLayout layout = layoutFigure(figure, width, height);
  const std::vector<Item> items = pageItems(figure, layout);
  const Rect& plot = layout.plot;
  if (format == FigureFormat::Pdf) {
    Page page(format, width, height, out);
    cairo_t* cr = page.get();
    setColour(cr, figure.theme.background);
    cairo_paint(cr);
    cairo_save(cr);
    cairo_rectangle(cr, plot.x, plot.y, plot.width, plot.height);
    cairo_clip(cr);
    for (const auto& item : items) drawItem(cr, item, layout.unit);
    cairo_restore(cr);
    paintPage(cr, layout, figure.theme, true);
    page.finish();
    return;
  }
  // SVG: the 3D content written compactly (two decimals, relative steps, a colour attribute), the
  // page's 2D layer by cairo (the painter of the PNG's and PDF's), the texts as <text> elements,
  // editable and searchable (cairo would write glyph outlines).
  std::ostringstream page2d;
  {
    Page page(format, width, height, page2d);
    paintPage(page.get(), layout, figure.theme, false);
    page.finish();
  }
  const SvgContent content = svgItems(items);
  const std::string w = std::to_string(width), h = std::to_string(height);
  std::string document = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                         "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"" +
                         w + "pt\" height=\"" + h + "pt\" viewBox=\"0 0 " + w + " " + h + "\" version=\"1.1\">\n";
  document += "<rect x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h + "\" style=\"fill:" + percentages(figure.theme.background) +
              ";fill-opacity:1;stroke:none;\"/>\n";
  document += "<defs>\n<clipPath id=\"qv-plot\"><rect x=\"" + number(plot.x) + "\" y=\"" + number(plot.y) + "\" width=\"" + number(plot.width) +
              "\" height=\"" + number(plot.height) + "\"/></clipPath>\n" + content.defs + "</defs>\n";
  // Faces' hairline (hiding the seams between triangles) is the group's stroke width.
  document += "<g clip-path=\"url(#qv-plot)\" stroke-width=\"" + number(0.4 * layout.unit) + "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n" +
              content.body + "</g>\n";
  document += svgContent(page2d.str());
  document += svgTexts(layout);
  document += "</svg>\n";
  out << document;
  if (!out) throw IoError("the SVG figure could not be written");
}

}  // namespace quatviz::viz::detail
