#include "quatviz/viz/vtk_figure.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCullerCollection.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderUtilities.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtkUnsignedCharArray.h>
#include <vtk_glew.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "paint.hpp"

namespace quatviz::viz {

namespace {


unsigned char byte(double v) { return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); }

/// One RGB tuple per colour, for a mapper's direct scalars.
vtkSmartPointer<vtkUnsignedCharArray> colourArray(const std::vector<Rgb>& colours) {
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(colours.size()));
  for (std::size_t k = 0; k < colours.size(); ++k) {
    const unsigned char rgb[3] = {byte(colours[k].r), byte(colours[k].g), byte(colours[k].b)};
    array->SetTypedTuple(static_cast<vtkIdType>(k), rgb);
  }
  return array;
}

/// Polylines into a polydata, replacing what it held.
void fillLines(vtkPolyData* data, const std::vector<std::vector<Point>>& pieces) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  for (const auto& piece : pieces) {
    cells->InsertNextCell(static_cast<vtkIdType>(piece.size()));
    for (const auto& q : piece) cells->InsertCellPoint(points->InsertNextPoint(q.x(), q.y(), q.z()));
  }
  data->SetPoints(points);
  data->SetLines(cells);
}

/// @brief The page's 2D layer (title, legend, labels, glyphs, charts) drawn over the 3D scene:
/// one texture of the page as cairo painted it, straight alpha, rows from the bottom.
///
/// A new page is compared with the one shown row by row: only the rows that changed are uploaded
/// (a time step moves the time readout and the current-time glyphs, a few rows of the page), and
/// only the tiles of kTile x kTile pixels that hold something are drawn (most of the page is the
/// clear plot, where blending changes nothing). Every pixel comes out as the whole page blended
/// over the scene would, by the same blending, so the images are the same. (A 2D texture: a 3D
/// one may be no wider than 2048 pixels in Mesa's llvmpipe, less than a 4K page.)
class PageLayer : public vtkProp {
 public:
  static PageLayer* New();
  vtkTypeMacro(PageLayer, vtkProp)

  static constexpr int kTile = 32;

  /// Takes the page painted into `surface` (cairo's premultiplied ARGB32, rows from the top).
  void setPage(cairo_surface_t* surface) {
    const int w = cairo_image_surface_get_width(surface), h = cairo_image_surface_get_height(surface);
    const unsigned char* src = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    if (w != width_ || h != height_) {
      width_ = w;
      height_ = h;
      columns_ = (w + kTile - 1) / kTile;
      rows_ = (h + kTile - 1) / kTile;
      // A clear page, as a clear surface would be.
      painted_.assign(static_cast<std::size_t>(w) * h, 0);
      pixels_.assign(painted_.size(), 0);
      dirty_.assign(static_cast<std::size_t>(h), 1);
      filled_.assign(static_cast<std::size_t>(columns_) * rows_, 0);
      spans_.clear();
      resized_ = true;
    }
    const std::size_t rowBytes = static_cast<std::size_t>(w) * 4;
    bool refill = false;
    for (int tileRow = 0; tileRow < rows_; ++tileRow) {
      const int r0 = tileRow * kTile, r1 = std::min(h, r0 + kTile);
      bool changed = false;
      // Rows from the bottom, as OpenGL has them.
      for (int r = r0; r < r1; ++r) {
        const auto* row = reinterpret_cast<const std::uint32_t*>(src + static_cast<std::ptrdiff_t>(h - 1 - r) * stride);
        std::uint32_t* before = painted_.data() + static_cast<std::ptrdiff_t>(r) * w;
        if (std::memcmp(row, before, rowBytes) == 0) continue;
        std::memcpy(before, row, rowBytes);
        std::uint32_t* out = pixels_.data() + static_cast<std::ptrdiff_t>(r) * w;
        for (int x = 0; x < w; ++x) out[x] = straight(row[x]);
        dirty_[static_cast<std::size_t>(r)] = 1;
        changed = true;
      }
      if (!changed) continue;
      for (int c = 0; c < columns_; ++c) {
        const int x0 = c * kTile, x1 = std::min(w, x0 + kTile);
        unsigned char any = 0;
        for (int r = r0; r < r1 && !any; ++r) {
          const std::uint32_t* row = painted_.data() + static_cast<std::ptrdiff_t>(r) * w;
          for (int x = x0; x < x1; ++x) any |= (row[x] >> 24) != 0;
        }
        unsigned char& tile = filled_[static_cast<std::size_t>(tileRow) * columns_ + c];
        refill |= tile != any;
        tile = any;
      }
    }
    if (refill) {
      spans_.clear();
      // Runs of filled tiles along each row of tiles: a quad each.
      for (int r = 0; r < rows_; ++r) {
        for (int c = 0; c < columns_;) {
          if (!filled_[static_cast<std::size_t>(r) * columns_ + c]) {
            ++c;
            continue;
          }
          const int c0 = c;
          while (c < columns_ && filled_[static_cast<std::size_t>(r) * columns_ + c]) ++c;
          spans_.push_back({c0 * kTile, r * kTile, std::min(width_, c * kTile), std::min(height_, (r + 1) * kTile)});
        }
      }
    }
  }

  int RenderOverlay(vtkViewport* viewport) override {
    auto* window = vtkOpenGLRenderWindow::SafeDownCast(viewport->GetVTKWindow());
    if (!window || width_ == 0 || spans_.empty()) return 0;
    // Shown in another window now: the texture goes with the old one's context.
    if (texture_ && texture_->GetContext() != window) texture_ = nullptr;
    if (!texture_) {
      texture_ = vtkSmartPointer<vtkTextureObject>::New();
      texture_->SetContext(window);
      texture_->SetMinificationFilter(vtkTextureObject::Nearest);
      texture_->SetMagnificationFilter(vtkTextureObject::Nearest);
      texture_->SetWrapS(vtkTextureObject::ClampToEdge);
      texture_->SetWrapT(vtkTextureObject::ClampToEdge);
      resized_ = true;
    }
    texture_->Activate();
    if (resized_ || texture_->GetHandle() == 0 || int(texture_->GetWidth()) != width_ || int(texture_->GetHeight()) != height_) {
      texture_->Create2DFromRaw(static_cast<unsigned>(width_), static_cast<unsigned>(height_), 4, VTK_UNSIGNED_CHAR, pixels_.data());
      std::fill(dirty_.begin(), dirty_.end(), 0);
      resized_ = false;
    } else {
      window->GetState()->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 4);
      // Runs of changed rows: an upload each.
      for (int y = 0; y < height_;) {
        if (!dirty_[static_cast<std::size_t>(y)]) {
          ++y;
          continue;
        }
        const int y0 = y;
        while (y < height_ && dirty_[static_cast<std::size_t>(y)]) dirty_[static_cast<std::size_t>(y++)] = 0;
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, y0, width_, y - y0, GL_RGBA, GL_UNSIGNED_BYTE,
                        pixels_.data() + static_cast<std::ptrdiff_t>(y0) * width_);
      }
    }
    vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(kVertexShader, kFragmentShader, "");
    if (!program) {
      texture_->Deactivate();
      return 0;
    }
    // The page's pixels on the viewport's, one to one from its bottom left corner.
    const int* size = viewport->GetSize();
    std::vector<float> vertices, tcoords;
    std::vector<GLuint> indices;
    for (const auto& s : spans_) {
      const GLuint base = static_cast<GLuint>(vertices.size() / 3);
      for (const auto& [x, y] : {std::pair{s[0], s[1]}, {s[2], s[1]}, {s[2], s[3]}, {s[0], s[3]}}) {
        vertices.insert(vertices.end(), {2.0f * float(x) / float(size[0]) - 1, 2.0f * float(y) / float(size[1]) - 1, 0});
        tcoords.insert(tcoords.end(), {float(x) / float(width_), float(y) / float(height_)});
      }
      indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    program->SetUniformi("page", texture_->GetTextureUnit());
    vtkOpenGLState* state = window->GetState();
    vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
    state->vtkglDisable(GL_DEPTH_TEST);
    vtkNew<vtkOpenGLVertexArrayObject> vao;
    vtkOpenGLRenderUtilities::RenderTriangles(vertices.data(), static_cast<unsigned>(vertices.size() / 3), indices.data(),
                                              static_cast<unsigned>(indices.size()), tcoords.data(), program, vao);
    vao->ReleaseGraphicsResources();
    texture_->Deactivate();
    return 1;
  }

  void ReleaseGraphicsResources(vtkWindow* window) override {
    if (texture_) texture_->ReleaseGraphicsResources(window);
    texture_ = nullptr;
    resized_ = true;
  }

 private:
  PageLayer() = default;
  static constexpr const char* kVertexShader = R"(//VTK::System::Dec
in vec4 vertexMC;
in vec2 tcoordMC;
out vec2 tcoordVC;
void main() {
  tcoordVC = tcoordMC;
  gl_Position = vertexMC;
}
)";
  static constexpr const char* kFragmentShader = R"(//VTK::System::Dec
//VTK::Output::Dec
in vec2 tcoordVC;
uniform sampler2D page;
void main() { gl_FragData[0] = texture(page, tcoordVC); }
)";
  /// A pixel of cairo's (premultiplied ARGB, one word) as RGBA bytes with straight alpha.
  static std::uint32_t straight(std::uint32_t argb) {
    const unsigned a = argb >> 24;
    if (a == 0) return 0;
    if (a == 255) return ((argb >> 16) & 0xff) | (argb & 0xff00) | (argb & 0xff) << 16 | 0xff000000u;
    const unsigned red = ((((argb >> 16) & 0xff) * 255 + a / 2) / a);
    const unsigned green = ((((argb >> 8) & 0xff) * 255 + a / 2) / a);
    const unsigned blue = (((argb & 0xff) * 255 + a / 2) / a);
    return red | green << 8 | blue << 16 | a << 24;
  }

  int width_ = 0, height_ = 0, columns_ = 0, rows_ = 0;
  /// The page as cairo painted it, rows from the bottom; and as uploaded, RGBA bytes (one word
  /// a pixel) with straight alpha.
  std::vector<std::uint32_t> painted_, pixels_;
  /// Per row from the bottom: changed since the last upload. Per tile, rows of tiles from the
  /// bottom: holding any pixel.
  std::vector<unsigned char> dirty_, filled_;
  /// Runs of filled tiles: x0, y0, x1, y1 in pixels from the bottom left.
  std::vector<std::array<int, 4>> spans_;
  bool resized_ = true;
  vtkSmartPointer<vtkTextureObject> texture_;
};
vtkStandardNewMacro(PageLayer)

/// The page's 2D layer painted by cairo into `surface` (made, or made anew, at the page's size).
void paintLayer(std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>& surface, const FigureLayout& layout,
                const Theme& theme, bool text) {
  const int w = layout.width, h = layout.height;
  if (!surface || cairo_image_surface_get_width(surface.get()) != w || cairo_image_surface_get_height(surface.get()) != h) {
    surface.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
  }
  {
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
    cairo_set_operator(cr.get(), CAIRO_OPERATOR_CLEAR);
    cairo_paint(cr.get());
    cairo_set_operator(cr.get(), CAIRO_OPERATOR_OVER);
    detail::paintPage(cr.get(), layout, theme, text);
  }
  cairo_surface_flush(surface.get());
}

template <typename T>
vtkSmartPointer<T> make() {
  return vtkSmartPointer<T>::New();
}

}  // namespace

/// Actors by kind, reused in order from one update to the next; surplus ones are hidden.
struct FigureView::Pools {
  struct Slot3D {
    vtkSmartPointer<vtkActor> actor;
    vtkSmartPointer<vtkPolyData> data;
    /// What the data was made from, flattened: an update with the same geometry (most of a
    /// figure on a time step) leaves the data, and so the GPU's buffers, as they are.
    std::vector<double> source;
    /// True (and `source` replaced) when `next` differs from what the slot shows.
    bool changed(std::vector<double>&& next) {
      if (next == source) return false;
      source = std::move(next);
      return true;
    }
  };
  std::vector<Slot3D> lines, markers, meshes;
  /// The page's 2D layer (title, legend, labels, glyphs, charts) as one image drawn by cairo, the
  /// same painter as the SVG and PDF figures'.
  vtkSmartPointer<PageLayer> page;
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> pageSurface{nullptr, cairo_surface_destroy};
  vtkSmartPointer<vtkLight> light;

  Slot3D& slot3D(std::vector<Slot3D>& pool, std::size_t i, vtkRenderer* renderer) {
    while (pool.size() <= i) {
      Slot3D s{make<vtkActor>(), make<vtkPolyData>(), {}};
      auto mapper = make<vtkPolyDataMapper>();
      mapper->SetInputData(s.data);
      // Colours come with the cells or points, as they are.
      mapper->SetColorModeToDirectScalars();
      s.actor->SetMapper(mapper);
      renderer->AddActor(s.actor);
      pool.push_back(s);
    }
    pool[i].actor->VisibilityOn();
    return pool[i];
  }
  template <typename Pool>
  static void hideFrom(Pool& pool, std::size_t used) {
    for (std::size_t i = used; i < pool.size(); ++i) {
      if constexpr (requires { pool[i].actor; }) pool[i].actor->VisibilityOff();
      else pool[i]->VisibilityOff();
    }
  }
};

FigureView::FigureView()
    : renderers_{vtkSmartPointer<vtkRenderer>::New(), vtkSmartPointer<vtkRenderer>::New()}, pools_(std::make_unique<Pools>()) {
  renderers_.scene->AutomaticLightCreationOff();
  // Nothing to cull: a figure is framed whole, and hidden slots are not drawn anyway. (The culler
  // would ask every actor for its bounds on every frame.)
  renderers_.scene->GetCullers()->RemoveAllItems();
  pools_->light = make<vtkLight>();
  pools_->light->SetLightTypeToHeadlight();
  renderers_.scene->AddLight(pools_->light);
  renderers_.overlay->SetLayer(1);
  renderers_.overlay->InteractiveOff();
}

FigureView::~FigureView() = default;

void FigureView::update(const Figure& figure, int width, int height, const ViewLayoutOptions& options) {
  Pools& pools = *pools_;
  vtkRenderer* scene = renderers_.scene;
  vtkRenderer* overlayRenderer = renderers_.overlay;
  LayoutOptions layoutOptions;
  layoutOptions.minTextPixels = options.minTextPixels;
  layoutOptions.textPixels = options.textPixels;
  layoutOptions.keepCaption = options.keepCaption;
  if (options.keepCamera) layoutOptions.camera = cameraSpecOf(scene->GetActiveCamera());
  layout_ = layoutFigure(figure, width, height, layoutOptions);
  const FigureLayout& layout = layout_;
  const Rgb& bg = figure.theme.background;
  scene->SetBackground(bg.r, bg.g, bg.b);
  const Rect& p = layout.plot;
  scene->SetViewport(p.x / width, 1 - (p.y + p.height) / height, (p.x + p.width) / width, 1 - p.y / height);

  // Sizes are in pixels of the reference canvas; lengths along lines (dashes) in world units.
  const double unit = layout.unit;
  const double pixelsPerUnit = p.height / (2 * layout.camera.halfHeight);
  // Everything of one width (lines), size (markers) or opacity (meshes) is drawn by one actor with
  // a colour per cell or point: a draw call costs more than its pixels in software rendering.
  // Within an actor the cells keep the figure's order.
  struct LineBatch {
    double width, opacity;
    std::vector<std::vector<Point>> pieces;
    std::vector<Rgb> colours;
  };
  std::vector<LineBatch> lineBatches;
  for (const Polyline& line : figure.lines) {
    auto batch = std::find_if(lineBatches.begin(), lineBatches.end(),
                              [&](const LineBatch& b) { return b.width == line.width && b.opacity == line.opacity; });
    if (batch == lineBatches.end()) batch = lineBatches.insert(lineBatches.end(), LineBatch{line.width, line.opacity, {}, {}});
    if (line.dash != Dash::Solid) {
      const double dashUnit = 4 * unit * std::max(line.width / 2.5, 0.6) / pixelsPerUnit;
      for (auto& d : dashPieces(line.points, line.dash, dashUnit)) batch->pieces.push_back(std::move(d)), batch->colours.push_back(line.colour);
    } else {
      batch->pieces.push_back(line.points);
      batch->colours.push_back(line.colour);
    }
  }
  for (std::size_t i = 0; i < lineBatches.size(); ++i) {
    const LineBatch& batch = lineBatches[i];
    auto& slot = pools.slot3D(pools.lines, i, scene);
    std::vector<double> source;
    for (std::size_t k = 0; k < batch.pieces.size(); ++k) {
      source.insert(source.end(), {double(batch.pieces[k].size()), batch.colours[k].r, batch.colours[k].g, batch.colours[k].b});
      for (const auto& q : batch.pieces[k]) source.insert(source.end(), {q.x(), q.y(), q.z()});
    }
    if (slot.changed(std::move(source))) {
      fillLines(slot.data, batch.pieces);
      slot.data->GetCellData()->SetScalars(colourArray(batch.colours));
    }
    vtkProperty* property = slot.actor->GetProperty();
    property->SetLineWidth(static_cast<float>(batch.width * unit));
    property->SetOpacity(batch.opacity);
    property->SetLighting(false);
  }
  Pools::hideFrom(pools.lines, lineBatches.size());

  // Markers are points drawn as shaded spheres by the GPU (one vertex each, not a sphere mesh),
  // so thousands of samples stay cheap, also in software; the world radius becomes a point size
  // at the figure's framing.
  struct MarkerBatch {
    double size, opacity;
    std::vector<const Markers*> sets;
  };
  std::vector<MarkerBatch> markerBatches;
  for (const Markers& m : figure.markers) {
    if (m.centres.empty()) continue;
    auto batch = std::find_if(markerBatches.begin(), markerBatches.end(),
                              [&](const MarkerBatch& b) { return b.size == m.size && b.opacity == m.opacity; });
    if (batch == markerBatches.end()) batch = markerBatches.insert(markerBatches.end(), MarkerBatch{m.size, m.opacity, {}});
    batch->sets.push_back(&m);
  }
  for (std::size_t i = 0; i < markerBatches.size(); ++i) {
    const MarkerBatch& batch = markerBatches[i];
    auto& slot = pools.slot3D(pools.markers, i, scene);
    std::vector<double> source;
    std::vector<Rgb> colours;
    for (const Markers* m : batch.sets) {
      for (std::size_t k = 0; k < m->centres.size(); ++k) {
        source.insert(source.end(), {m->centres[k].x(), m->centres[k].y(), m->centres[k].z(), m->colours[k].r, m->colours[k].g, m->colours[k].b});
        colours.push_back(m->colours[k]);
      }
    }
    if (slot.changed(std::move(source))) {
      vtkNew<vtkPoints> points;
      vtkNew<vtkCellArray> vertices;
      for (const Markers* m : batch.sets) {
        for (const Point& c : m->centres) {
          vertices->InsertNextCell(1);
          vertices->InsertCellPoint(points->InsertNextPoint(c.x(), c.y(), c.z()));
        }
      }
      slot.data->SetPoints(points);
      slot.data->SetVerts(vertices);
      slot.data->GetPointData()->SetScalars(colourArray(colours));
    }
    vtkProperty* property = slot.actor->GetProperty();
    property->SetRenderPointsAsSpheres(true);
    property->SetPointSize(static_cast<float>(std::max(2.0, batch.size * unit)));
    property->SetOpacity(batch.opacity);
    property->SetSpecular(0.25);
    property->SetSpecularPower(30);
  }
  Pools::hideFrom(pools.markers, markerBatches.size());

  std::vector<std::vector<const Mesh*>> meshBatches;
  for (const Mesh& mesh : figure.meshes) {
    auto batch = std::find_if(meshBatches.begin(), meshBatches.end(), [&](const auto& b) { return b.front()->opacity == mesh.opacity && b.front()->ambient == mesh.ambient; });
    if (batch == meshBatches.end()) meshBatches.push_back({&mesh});
    else batch->push_back(&mesh);
  }
  for (std::size_t i = 0; i < meshBatches.size(); ++i) {
    auto& slot = pools.slot3D(pools.meshes, i, scene);
    std::vector<double> source;
    for (const Mesh* mesh : meshBatches[i]) {
      source.insert(source.end(), {double(mesh->vertices.size()), mesh->colour.r, mesh->colour.g, mesh->colour.b});
      for (const auto& v : mesh->vertices) source.insert(source.end(), {v.x(), v.y(), v.z()});
      for (const auto& t : mesh->triangles) source.insert(source.end(), {double(t[0]), double(t[1]), double(t[2])});
      for (const auto& c : mesh->triangleColours) source.insert(source.end(), {c.r, c.g, c.b});
    }
    if (slot.changed(std::move(source))) {
      vtkNew<vtkPoints> points;
      vtkNew<vtkCellArray> cells;
      std::vector<Rgb> colours;
      for (const Mesh* mesh : meshBatches[i]) {
        const vtkIdType base = points->GetNumberOfPoints();
        for (const auto& v : mesh->vertices) points->InsertNextPoint(v.x(), v.y(), v.z());
        for (std::size_t k = 0; k < mesh->triangles.size(); ++k) {
          const auto& t = mesh->triangles[k];
          const vtkIdType ids[3] = {base + t[0], base + t[1], base + t[2]};
          cells->InsertNextCell(3, ids);
          colours.push_back(k < mesh->triangleColours.size() ? mesh->triangleColours[k] : mesh->colour);
        }
      }
      slot.data->SetPoints(points);
      slot.data->SetPolys(cells);
      slot.data->GetCellData()->SetScalars(colourArray(colours));
    }
    vtkProperty* property = slot.actor->GetProperty();
    property->SetInterpolationToFlat();
    property->SetOpacity(meshBatches[i].front()->opacity);
    property->SetAmbient(meshBatches[i].front()->ambient);
    property->SetDiffuse(1 - meshBatches[i].front()->ambient);
    property->BackfaceCullingOff();
  }
  Pools::hideFrom(pools.meshes, meshBatches.size());

  pools.light->SetIntensity(figure.lightIntensity);
  if (!options.keepCamera) applyCamera(scene->GetActiveCamera(), layout.camera, figure);
  else holdAllInDepth(scene->GetActiveCamera(), figure);

  // The 2D layer: the page painted by cairo, straight alpha for VTK, rows from the bottom.
  if (!pools.page) {
    pools.page = make<PageLayer>();
    overlayRenderer->AddViewProp(pools.page);
  }
  paintLayer(pools.pageSurface, layout, figure.theme, textShown_);
  pools.page->setPage(pools.pageSurface.get());
}

void applyCamera(vtkCamera* camera, const CameraSpec& spec, const Figure& figure) {
  const auto [lo, hi] = figureBounds(figure);
  const double radius = std::max((hi - lo).norm() / 2, 1e-6);
  const double distance = radius * 4 + spec.halfHeight;
  const Point eye = spec.focalPoint + spec.direction * distance;
  camera->SetFocalPoint(spec.focalPoint.x(), spec.focalPoint.y(), spec.focalPoint.z());
  camera->SetPosition(eye.x(), eye.y(), eye.z());
  camera->SetViewUp(spec.viewUp.x(), spec.viewUp.y(), spec.viewUp.z());
  camera->SetParallelProjection(true);
  camera->SetParallelScale(spec.halfHeight);
  // Everything lies within the bounding sphere, so this range never clips.
  const Point centre = (lo + hi) / 2;
  const double depth = (eye - centre).dot(spec.direction);
  camera->SetClippingRange(std::max(depth - radius * 1.1, distance * 1e-3), depth + radius * 1.1);
}

void holdAllInDepth(vtkCamera* camera, const Figure& figure) {
  const CameraSpec spec = cameraSpecOf(camera);
  const auto [lo, hi] = figureBounds(figure);
  const Point centre = (lo + hi) / 2;
  const double radius = std::max((hi - lo).norm() / 2, 1e-6);
  // In a parallel projection the distance along the line of sight changes nothing seen: the eye
  // goes back behind the figure's bounding sphere, and the range holds the whole sphere.
  const double ahead = (centre - spec.focalPoint).dot(spec.direction);
  const double distance = camera->GetDistance() > ahead + radius * 1.5 ? camera->GetDistance() : ahead + radius * 4 + spec.halfHeight;
  const Point eye = spec.focalPoint + spec.direction * distance;
  camera->SetPosition(eye.x(), eye.y(), eye.z());
  const double depth = (eye - centre).dot(spec.direction);
  camera->SetClippingRange(std::max(depth - radius * 1.1, distance * 1e-3), depth + radius * 1.1);
}

CameraSpec cameraSpecOf(vtkCamera* camera) {
  CameraSpec spec;
  double focal[3], position[3], up[3];
  camera->GetFocalPoint(focal);
  camera->GetPosition(position);
  camera->GetViewUp(up);
  spec.focalPoint = Point(focal[0], focal[1], focal[2]);
  spec.direction = (Point(position[0], position[1], position[2]) - spec.focalPoint).normalized();
  spec.viewUp = Point(up[0], up[1], up[2]).normalized();
  spec.halfHeight = camera->GetParallelScale();
  return spec;
}

FigureRenderers buildRenderers(const Figure& figure, int width, int height, bool text) {
  // The renderers keep the view's actors alive after the view itself is gone.
  FigureView view;
  view.setTextShown(text);
  view.update(figure, width, height);
  return view.renderers();
}

void showRenderers(vtkRenderWindow* window, const FigureRenderers& renderers) {
  double rgb[3];
  renderers.scene->GetBackground(rgb);
  // Shown already: only the margins' colour may have changed (a new theme).
  vtkRendererCollection* shown = window->GetRenderers();
  if (shown->GetNumberOfItems() == 3 && shown->IsItemPresent(renderers.scene) && shown->IsItemPresent(renderers.overlay)) {
    auto* background = vtkRenderer::SafeDownCast(shown->GetItemAsObject(0));
    if (background && background != renderers.scene && background != renderers.overlay) {
      background->SetBackground(rgb);
      return;
    }
  }
  window->GetRenderers()->RemoveAllItems();
  window->SetNumberOfLayers(2);
  // The scene renderer's viewport leaves margins: a full-window background renderer fills them.
  auto background = vtkSmartPointer<vtkRenderer>::New();
  background->SetBackground(rgb);
  background->InteractiveOff();
  window->AddRenderer(background);
  window->AddRenderer(renderers.scene);
  window->AddRenderer(renderers.overlay);
}

}  // namespace quatviz::viz
