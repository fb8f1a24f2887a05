#include "vector_export.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

#include <sstream>

#include "paint.hpp"

namespace quatviz::viz::detail {

namespace {

using Projected = ScreenProjection::Projected;

struct Item {
  double depth;
  std::function<void(cairo_t*)> draw;
};

cairo_status_t writeToStream(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return out->good() ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

void drawPolyline(cairo_t* cr, const std::vector<Projected>& points, const Rgb& colour, double width, double opacity) {
  cairo_move_to(cr, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x, points[i].y);
  setColour(cr, colour, opacity);
  cairo_set_line_width(cr, width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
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

}  // namespace

void writeVectorFigure(const Figure& figure, FigureFormat format, int width, int height, std::ostream& out) {
  const FigureLayout layout = layoutFigure(figure, width, height);
  // The 3D content, far to near (painter's algorithm), clipped to the plot rectangle.
  const ScreenProjection project(layout.camera, layout.plot);
  const double unit = layout.unit;
  std::vector<Item> items;
  for (const auto& line : figure.lines) {
    const double dashUnit = 4 * unit * std::max(line.width / 2.5, 0.6) / project.pixelsPerUnit();
    const auto pieces = line.dash != Dash::Solid ? dashPieces(line.points, line.dash, dashUnit) : std::vector<std::vector<Point>>{line.points};
    for (const auto& piece : pieces) {
      // Short runs so that lines and bodies occlude one another correctly.
      constexpr std::size_t run = 4;
      for (std::size_t start = 0; start + 1 < piece.size(); start += run) {
        std::vector<Projected> p;
        double depth = 0;
        for (std::size_t i = start; i <= std::min(start + run, piece.size() - 1); ++i) {
          p.push_back(project(piece[i]));
          depth += p.back().depth;
        }
        depth /= double(p.size());
        const double w = line.width * unit;
        items.push_back({depth, [p, c = line.colour, w, o = line.opacity](cairo_t* cr) { drawPolyline(cr, p, c, w, o); }});
      }
    }
  }
  for (const auto& m : figure.markers) {
    const double r = m.size * unit / 2;
    for (std::size_t i = 0; i < m.centres.size(); ++i) {
      const Projected c = project(m.centres[i]);
      items.push_back({c.depth, [c, r, colour = m.colours[i], o = m.opacity](cairo_t* cr) {
                         // A shaded ball, as VTK draws its point sprites: lit from the upper left.
                         std::unique_ptr<cairo_pattern_t, decltype(&cairo_pattern_destroy)> ball(
                             cairo_pattern_create_radial(c.x - 0.35 * r, c.y - 0.35 * r, 0.1 * r, c.x, c.y, r), cairo_pattern_destroy);
                         cairo_pattern_add_color_stop_rgba(ball.get(), 0, std::min(colour.r + 0.35, 1.0), std::min(colour.g + 0.35, 1.0),
                                                           std::min(colour.b + 0.35, 1.0), o);
                         cairo_pattern_add_color_stop_rgba(ball.get(), 1, colour.r * 0.7, colour.g * 0.7, colour.b * 0.7, o);
                         cairo_new_sub_path(cr);
                         cairo_arc(cr, c.x, c.y, r, 0, 2 * M_PI);
                         cairo_set_source(cr, ball.get());
                         cairo_fill(cr);
                       }});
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
      // The VTK scene's lighting: a headlight, the mesh's ambient share, the rest diffuse, two-sided.
      const double shade = std::clamp((mesh.ambient + (1 - mesh.ambient) * std::abs(n.normalized().dot(toViewer))) * figure.lightIntensity, 0.0, 1.0);
      const Rgb colour{base.r * shade, base.g * shade, base.b * shade};
      const Projected pa = project(a), pb = project(b), pc = project(c);
      items.push_back({(pa.depth + pb.depth + pc.depth) / 3, [pa, pb, pc, colour, o = mesh.opacity, unit](cairo_t* cr) {
                         cairo_move_to(cr, pa.x, pa.y);
                         cairo_line_to(cr, pb.x, pb.y);
                         cairo_line_to(cr, pc.x, pc.y);
                         cairo_close_path(cr);
                         setColour(cr, colour, o);
                         cairo_fill_preserve(cr);
                         // A hairline in the same colour hides the seams between triangles.
                         cairo_set_line_width(cr, 0.4 * unit);
                         cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
                         cairo_stroke(cr);
                       }});
    }
  }
  // Depth grows away from the viewer: the farthest first.
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.depth > b.depth; });

  auto draw = [&](std::ostream& stream, bool withText) {
    Page page(format, width, height, stream);
    cairo_t* cr = page.get();
    setColour(cr, figure.theme.background);
    cairo_paint(cr);
    cairo_save(cr);
    cairo_rectangle(cr, layout.plot.x, layout.plot.y, layout.plot.width, layout.plot.height);
    cairo_clip(cr);
    for (const auto& item : items) item.draw(cr);
    cairo_restore(cr);
    paintPage(cr, layout, figure.theme, withText);
    page.finish();
  };
  if (format == FigureFormat::Pdf) {
    draw(out, true);
    return;
  }
  // cairo writes SVG text as glyph outlines: the texts are added as <text>, editable and searchable.
  std::ostringstream svg;
  draw(svg, false);
  std::string document = svg.str();
  const std::size_t end = document.rfind("</svg>");
  if (end == std::string::npos) throw IoError("the SVG figure could not be written");
  document.insert(end, svgTexts(layout));
  out << document;
  if (!out) throw IoError("the SVG figure could not be written");
}

}  // namespace quatviz::viz::detail
