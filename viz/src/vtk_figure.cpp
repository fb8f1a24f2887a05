#include "quatviz/viz/vtk_figure.hpp"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

namespace quatviz::viz {

namespace {

void setColour(vtkProperty* p, const Rgb& c) { p->SetColor(c.r, c.g, c.b); }

unsigned char byte(double v) { return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); }

vtkSmartPointer<vtkActor> lineActor(const std::vector<std::vector<Point>>& pieces, const Rgb& colour, double width,
                                    double opacity) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  for (const auto& piece : pieces) {
    cells->InsertNextCell(static_cast<vtkIdType>(piece.size()));
    for (const auto& p : piece) cells->InsertCellPoint(points->InsertNextPoint(p.x(), p.y(), p.z()));
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(cells);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  setColour(actor->GetProperty(), colour);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->SetOpacity(opacity);
  actor->GetProperty()->SetLighting(false);
  return actor;
}

vtkSmartPointer<vtkActor> markerActor(const Markers& m) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetName("colour");
  for (std::size_t i = 0; i < m.centres.size(); ++i) {
    points->InsertNextPoint(m.centres[i].x(), m.centres[i].y(), m.centres[i].z());
    const Rgb& c = m.colours[i];
    const unsigned char rgb[3] = {byte(c.r), byte(c.g), byte(c.b)};
    colours->InsertNextTypedTuple(rgb);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->GetPointData()->SetScalars(colours);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(m.radius);
  sphere->SetThetaResolution(20);
  sphere->SetPhiResolution(14);
  vtkNew<vtkGlyph3DMapper> mapper;
  mapper->SetInputData(data);
  mapper->SetSourceConnection(sphere->GetOutputPort());
  mapper->ScalingOff();
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetOpacity(m.opacity);
  actor->GetProperty()->SetSpecular(0.25);
  actor->GetProperty()->SetSpecularPower(30);
  return actor;
}

vtkSmartPointer<vtkActor> meshActor(const Mesh& mesh) {
  vtkNew<vtkPoints> points;
  for (const auto& v : mesh.vertices) points->InsertNextPoint(v.x(), v.y(), v.z());
  vtkNew<vtkCellArray> cells;
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    cells->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(cells);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  setColour(actor->GetProperty(), mesh.colour);
  actor->GetProperty()->SetInterpolationToFlat();
  actor->GetProperty()->SetOpacity(mesh.opacity);
  actor->GetProperty()->SetAmbient(0.25);
  actor->GetProperty()->SetDiffuse(0.75);
  actor->GetProperty()->BackfaceCullingOff();
  return actor;
}

void styleText(vtkTextProperty* p, const Rgb& colour, double size, bool bold) {
  p->SetColor(colour.r, colour.g, colour.b);
  p->SetFontSize(static_cast<int>(std::lround(size)));
  p->SetFontFamilyToArial();
  p->SetBold(bold);
  p->SetShadow(false);
}

}  // namespace

void applyCamera(vtkCamera* camera, const CameraSpec& spec, const Figure& figure, double aspect) {
  (void)aspect;
  const auto [lo, hi] = figureBounds(figure);
  const double radius = std::max((hi - lo).norm() / 2, 1e-6);
  const double distance = radius * 4 + spec.halfHeight;
  const Point eye = spec.focalPoint + spec.direction * distance;
  camera->SetFocalPoint(spec.focalPoint.x(), spec.focalPoint.y(), spec.focalPoint.z());
  camera->SetPosition(eye.x(), eye.y(), eye.z());
  camera->SetViewUp(spec.viewUp.x(), spec.viewUp.y(), spec.viewUp.z());
  camera->SetParallelProjection(spec.parallel);
  camera->SetParallelScale(spec.halfHeight);
  camera->SetViewAngle(spec.viewAngle);
  // Everything lies within the bounding sphere, so this range never clips.
  const Point centre = (lo + hi) / 2;
  const double depth = (eye - centre).dot(spec.direction);
  camera->SetClippingRange(std::max(depth - radius * 1.1, distance * 1e-3), depth + radius * 1.1);
}

FigureRenderers buildRenderers(const Figure& figure, int width, int height, double scale) {
  const Overlay overlay = layoutOverlay(figure, width, height, scale);
  FigureRenderers r{vtkSmartPointer<vtkRenderer>::New(), vtkSmartPointer<vtkRenderer>::New()};
  const Rgb& bg = figure.theme.background;
  r.scene->SetBackground(bg.r, bg.g, bg.b);
  const Rect& p = overlay.plot;
  r.scene->SetViewport(p.x / width, 1 - (p.y + p.height) / height, (p.x + p.width) / width, 1 - p.y / height);

  const auto [lo, hi] = figureBounds(figure);
  const double dash = (hi - lo).norm() * 0.012;
  for (const auto& line : figure.lines) {
    const auto pieces = line.dashed ? dashPieces(line.points, dash) : std::vector<std::vector<Point>>{line.points};
    r.scene->AddActor(lineActor(pieces, line.colour, line.width * scale, line.opacity));
  }
  for (const auto& m : figure.markers) {
    if (!m.centres.empty()) r.scene->AddActor(markerActor(m));
  }
  for (const auto& mesh : figure.meshes) r.scene->AddActor(meshActor(mesh));
  for (const auto& label : figure.labels) {
    vtkNew<vtkBillboardTextActor3D> text;
    text->SetInput(label.text.c_str());
    text->SetPosition(label.position.x(), label.position.y(), label.position.z());
    styleText(text->GetTextProperty(), label.colour, label.size * scale, false);
    text->GetTextProperty()->SetJustificationToCentered();
    text->GetTextProperty()->SetVerticalJustificationToBottom();
    r.scene->AddActor(text);
  }
  r.scene->AutomaticLightCreationOff();
  vtkNew<vtkLight> light;
  light->SetLightTypeToHeadlight();
  light->SetIntensity(figure.lightIntensity);
  r.scene->AddLight(light);
  applyCamera(r.scene->GetActiveCamera(), figure.camera, figure, p.width / p.height);

  // The overlay layer, in pixels with the origin at the bottom left.
  r.overlay->SetLayer(1);
  r.overlay->InteractiveOff();
  for (const auto& t : overlay.texts) {
    vtkNew<vtkTextActor> text;
    text->SetInput(t.text.c_str());
    styleText(text->GetTextProperty(), t.colour, t.size, t.bold);
    if (t.anchor == OverlayText::Anchor::Right) text->GetTextProperty()->SetJustificationToRight();
    if (t.anchor == OverlayText::Anchor::Centre) text->GetTextProperty()->SetJustificationToCentered();
    // VTK places the bottom of the text box; the baseline sits about a fifth of the size above it.
    text->SetDisplayPosition(static_cast<int>(std::lround(t.x)), static_cast<int>(std::lround(height - t.y - 0.22 * t.size)));
    r.overlay->AddActor2D(text);
  }
  for (const auto& line : overlay.lines) {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    const double dash2d = 5 * scale;
    // Dashes in 2D: every other piece of length dash2d.
    std::vector<std::vector<Point>> pieces;
    std::vector<Point> pts;
    for (const auto& q : line.points) pts.push_back(Point(q[0], height - q[1], 0));
    pieces = line.dashed ? dashPieces(pts, dash2d) : std::vector<std::vector<Point>>{pts};
    for (const auto& piece : pieces) {
      cells->InsertNextCell(static_cast<vtkIdType>(piece.size()));
      for (const auto& q : piece) cells->InsertCellPoint(points->InsertNextPoint(q.x(), q.y(), 0));
    }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetLines(cells);
    vtkNew<vtkPolyDataMapper2D> mapper;
    mapper->SetInputData(data);
    vtkNew<vtkActor2D> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(line.colour.r, line.colour.g, line.colour.b);
    actor->GetProperty()->SetLineWidth(static_cast<float>(line.width));
    actor->GetProperty()->SetOpacity(line.opacity);
    r.overlay->AddActor2D(actor);
  }
  if (overlay.gradient) {
    // The colour bar as a stack of quads with the map's colours at their corners.
    const Rect& g = *overlay.gradient;
    constexpr int bands = 32;
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    for (int k = 0; k <= bands; ++k) {
      const double f = double(k) / bands;
      const double y = height - (g.y + g.height * (1 - f));
      points->InsertNextPoint(g.x, y, 0);
      points->InsertNextPoint(g.x + g.width, y, 0);
      const Rgb c = stepColour(f);
      const unsigned char rgb[3] = {byte(c.r), byte(c.g), byte(c.b)};
      colours->InsertNextTypedTuple(rgb);
      colours->InsertNextTypedTuple(rgb);
      if (k > 0) {
        const vtkIdType ids[4] = {2 * k - 2, 2 * k - 1, 2 * k + 1, 2 * k};
        cells->InsertNextCell(4, ids);
      }
    }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetPolys(cells);
    data->GetPointData()->SetScalars(colours);
    vtkNew<vtkPolyDataMapper2D> mapper;
    mapper->SetInputData(data);
    mapper->SetColorModeToDirectScalars();
    vtkNew<vtkActor2D> actor;
    actor->SetMapper(mapper);
    r.overlay->AddActor2D(actor);
  }
  return r;
}

void showRenderers(vtkRenderWindow* window, const FigureRenderers& renderers) {
  window->GetRenderers()->RemoveAllItems();
  window->SetNumberOfLayers(2);
  // The scene renderer's viewport leaves margins: a full-window background renderer fills them.
  auto background = vtkSmartPointer<vtkRenderer>::New();
  double rgb[3];
  renderers.scene->GetBackground(rgb);
  background->SetBackground(rgb);
  background->InteractiveOff();
  window->AddRenderer(background);
  window->AddRenderer(renderers.scene);
  window->AddRenderer(renderers.overlay);
}

}  // namespace quatviz::viz
