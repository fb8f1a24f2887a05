// The rbf view: one sphere edited by moving a few handles, the deformation interpolated with each
// kernel the scene lists, side by side -- how local (Gaussian) or global (multiquadric, thin-plate
// spline) the same edit is, and how well conditioned each system is.
#include <algorithm>
#include <cmath>

#include "quatviz/number_text.hpp"
#include "view_support.hpp"

namespace quatviz::viz {

namespace {

std::string kernelTitle(RbfKernel kernel) {
  switch (kernel) {
    case RbfKernel::Gaussian: return "Gaussian";
    case RbfKernel::Multiquadric: return "multiquadric";
    case RbfKernel::InverseMultiquadric: return "inverse multiquadric";
    case RbfKernel::ThinPlate: return "thin-plate spline";
  }
  return "";
}

/// A condition number to two significant figures: "31", "4.2×10³".
std::string conditionText(double c) {
  if (c < 1000) return detail::formatFixed(c, c < 10 ? 1 : 0);
  const int exponent = int(std::floor(std::log10(c)));
  std::string digits;
  for (char d : std::to_string(exponent)) digits += std::string("⁰¹²³⁴⁵⁶⁷⁸⁹").substr(std::size_t(d - '0') * 3, 3);
  return detail::formatFixed(c / std::pow(10.0, exponent), 1) + "×10" + digits;
}

}  // namespace

Figure buildRbfFigure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  if (!scene.rbf) throw InvalidInput("the rbf view needs an \"rbf\" in the scene");
  const Scene::RbfEdit& edit = *scene.rbf;
  Figure f;
  f.theme = options.theme;
  detail::addSceneText(f, scene, "one edit, " + std::to_string(edit.kernels.size()) + (edit.kernels.size() == 1 ? " kernel" : " kernels"));
  // From the side: x to the right, z up, y away from the viewer.
  f.framing = framingFrom(scene.camera.azimuth - 70, scene.camera.elevation + 20, scene.camera.zoom);
  const Point right = f.framing.viewUp.cross(f.framing.direction).normalized();
  const Point up = f.framing.direction.cross(right).normalized();

  static const TriangleMesh sphere = icosphere(4);
  const Rgb moved = okabe_ito::vermillion, fg = f.theme.foreground, outline = f.theme.ink;
  // Two columns for four kernels, else one row.
  const std::size_t panels = edit.kernels.size(), columns = panels == 4 ? 2 : panels;
  // The vertex of the sphere farthest from every moved handle: how far the edit reaches.
  std::size_t far = 0;
  double farthest = -1;
  for (std::size_t v = 0; v < sphere.vertices.size(); ++v) {
    double nearest = HUGE_VAL;
    for (std::size_t h = 0; h < edit.at.size(); ++h) {
      if ((edit.to[h] - edit.at[h]).norm() > 0) nearest = std::min(nearest, (sphere.vertices[v] - edit.at[h]).norm());
    }
    if (nearest > farthest && nearest < HUGE_VAL) farthest = nearest, far = v;
  }
  // Every panel's surface coloured by how far it moved, on one scale.
  std::vector<std::vector<Point>> deformed;
  double largest = 0;
  for (const RbfDeformation& deformation : edit.deformations) {
    deformed.push_back(deformation.apply(sphere.vertices));
    for (std::size_t v = 0; v < sphere.vertices.size(); ++v) largest = std::max(largest, (deformed.back()[v] - sphere.vertices[v]).norm());
  }
  const double scaleTop = largest > 0 ? largest : 1;
  for (std::size_t p = 0; p < panels; ++p) {
    const RbfDeformation& deformation = edit.deformations[p];
    const Point at = right * (4.4 * double(p % columns)) - up * (4.4 * double(p / columns));
    Mesh surface{{}, sphere.triangles, okabe_ito::blue};
    for (const auto& x : deformed[p]) surface.vertices.push_back(x + at);
    for (const auto& [a, b, c] : sphere.triangles) {
      double moves = 0;
      for (int v : {a, b, c}) moves += (deformed[p][std::size_t(v)] - sphere.vertices[std::size_t(v)]).norm() / 3;
      surface.triangleColours.push_back(sequentialColour(moves / scaleTop));
    }
    f.meshes.push_back(std::move(surface));
    // The sphere before the edit as its outline, in front of everything (the projection is parallel).
    f.lines.push_back({detail::circle(at + f.framing.direction * 3, right, up, 1.0, 120), outline, 1.8, 1, Dash::Dashed});
    for (std::size_t h = 0; h < edit.at.size(); ++h) {
      if ((edit.to[h] - edit.at[h]).norm() == 0) {
        f.glyphs.push_back({edit.at[h] + at, MarkerShape::Square, fg, f.theme.background, 11, -1, -1, int(h)});
        continue;
      }
      f.lines.push_back({{edit.at[h] + at + f.framing.direction * 3, edit.to[h] + at + f.framing.direction * 3}, moved, 3});
      f.glyphs.push_back({edit.at[h] + at, MarkerShape::Circle, f.theme.background, moved, 10});
      f.glyphs.push_back({edit.to[h] + at, MarkerShape::Circle, moved, fg, 15, -1, -1, int(h)});
    }
    // Two short lines under the panel, so that neighbouring panels' labels never meet.
    if (farthest >= 0) {
      f.labels.push_back({at - up * 1.95, "far side moves " + detail::formatFixed((deformed[p][far] - sphere.vertices[far]).norm(), 2), fg, 19, 2, true});
    }
    const bool affine = deformation.options().affine;
    f.labels.push_back({at + up * 1.6, kernelTitle(edit.kernels[p]) + (affine && edit.kernels[p] != RbfKernel::ThinPlate ? " + affine" : ""), fg, 23, 4, true});
    f.labels.push_back({at - up * 1.5, "condition " + conditionText(deformation.condition()), fg, 19, 3, true});
    // Framed on the panel with room for its two labels.
    for (double x : {-2.1, 2.1}) {
      for (double y : {-2.2, 1.85}) f.framing.fit.push_back(at + right * x + up * y);
    }
  }
  f.colourBar = ColourBar{"how far each point moved", 0, largest};
  std::size_t pins = 0;
  for (std::size_t h = 0; h < edit.at.size(); ++h) pins += (edit.to[h] - edit.at[h]).norm() == 0;
  const bool thinPlate = std::count(edit.kernels.begin(), edit.kernels.end(), RbfKernel::ThinPlate) > 0;
  f.notes.push_back(std::to_string(edit.at.size() - pins) + " handles moved (arrows), " + std::to_string(pins) +
                    " pinned (squares); each point x moves by d(x) = Σ wⱼ φ(|x − hⱼ|)" +
                    (edit.affine ? " + A x + b" : thinPlate ? ", + A x + b for the thin-plate spline" : ""));
  // The kernels' formulas, the scale with those that have one; no break inside "s = 0.6".
  std::string scaled, unscaled;
  for (RbfKernel k : edit.kernels) {
    std::string& text = k == RbfKernel::ThinPlate ? unscaled : scaled;
    text += (text.empty() ? "" : ", ") + kernelTitle(k) + " φ = " + rbfKernelFormula(k);
  }
  f.notes.push_back(scaled + (scaled.empty() ? "" : " with s\u00a0=\u00a0" + detail::formatFixed(edit.scale, 3)) + (scaled.empty() || unscaled.empty() ? "" : "; ") + unscaled);
  f.legend.push_back({"the sphere before", outline, Dash::Dashed});
  f.legend.push_back({"handle moved", moved, Dash::Solid, MarkerShape::Circle});
  if (pins) f.legend.push_back({"pinned handle", fg, Dash::Solid, MarkerShape::Square});
  return f;
}

}  // namespace quatviz::viz
