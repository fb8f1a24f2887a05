#include "quatviz/viz/vtk_figure.hpp"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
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
#include <vtkImageData.h>
#include <vtkImageMapper.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstdint>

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

/// Paints the page's 2D layer into `image` (RGBA, straight alpha, rows from the bottom).
void paintLayer(vtkImageData* image, const FigureLayout& layout, const Theme& theme, bool text) {
  const int w = layout.width, h = layout.height;
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h),
                                                                            cairo_surface_destroy);
  {
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
    detail::paintPage(cr.get(), layout, theme, text);
  }
  cairo_surface_flush(surface.get());
  int* dims = image->GetDimensions();
  if (dims[0] != w || dims[1] != h || image->GetNumberOfScalarComponents() != 4) {
    image->SetDimensions(w, h, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  }
  const unsigned char* src = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  auto* dst = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < h; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(src + static_cast<std::ptrdiff_t>(y) * stride);
    unsigned char* out = dst + static_cast<std::ptrdiff_t>(h - 1 - y) * w * 4;
    for (int x = 0; x < w; ++x, out += 4) {
      const std::uint32_t argb = row[x];
      const unsigned a = argb >> 24;
      if (a == 0) {
        out[0] = out[1] = out[2] = out[3] = 0;
        continue;
      }
      // cairo keeps colours premultiplied by alpha.
      out[0] = static_cast<unsigned char>((((argb >> 16) & 0xff) * 255 + a / 2) / a);
      out[1] = static_cast<unsigned char>((((argb >> 8) & 0xff) * 255 + a / 2) / a);
      out[2] = static_cast<unsigned char>(((argb & 0xff) * 255 + a / 2) / a);
      out[3] = static_cast<unsigned char>(a);
    }
  }
  image->Modified();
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
  vtkSmartPointer<vtkActor2D> page;
  vtkSmartPointer<vtkImageData> pageImage;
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

  // The 2D layer: the page painted by cairo, straight alpha for VTK, rows from the bottom.
  if (!pools.page) {
    pools.page = make<vtkActor2D>();
    pools.pageImage = make<vtkImageData>();
    auto mapper = make<vtkImageMapper>();
    mapper->SetInputData(pools.pageImage);
    mapper->SetColorWindow(255);
    mapper->SetColorLevel(127.5);
    pools.page->SetMapper(mapper);
    overlayRenderer->AddActor2D(pools.page);
  }
  paintLayer(pools.pageImage, layout, figure.theme, textShown_);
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
