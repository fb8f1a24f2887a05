// The rbf view: one sphere edited by moving a few handles, the deformation interpolated with each
// kernel the scene lists, side by side -- how local (Gaussian, inverse multiquadric) or global
// (multiquadric, the biharmonic spline) the same edit is, and how well conditioned each system is.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "quatviz/number_text.hpp"
#include "view_support.hpp"

namespace quatviz::viz {

namespace {

std::string kernelTitle(RbfKernel kernel) {
  switch (kernel) {
    case RbfKernel::Gaussian: return "Gaussian";
    case RbfKernel::Multiquadric: return "multiquadric";
    case RbfKernel::InverseMultiquadric: return "inverse multiquadric";
    case RbfKernel::ThinPlate: return "biharmonic";
  }
  return "";
}

/// A condition number to three significant figures: "1.02", "31.4", "4.2×10³".
std::string conditionText(double c) {
  if (c < 1000) return detail::formatFixed(c, c < 10 ? 2 : c < 100 ? 1 : 0);
  const int exponent = int(std::floor(std::log10(c)));
  std::string digits;
  for (char d : std::to_string(exponent)) digits += std::string("⁰¹²³⁴⁵⁶⁷⁸⁹").substr(std::size_t(d - '0') * 3, 3);
  return detail::formatFixed(c / std::pow(10.0, exponent), 1) + "×10" + digits;
}

/// Two decimals, kept: "0.00", "0.10".
std::string twoDecimals(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", x);
  return text;
}

}  // namespace

Figure buildRbfFigure(const SampledScene& sampled, const ViewOptions& options) {
  const Scene& scene = sampled.scene();
  if (!scene.rbf) throw InvalidInput("the rbf view needs an \"rbf\" in the scene");
  const Scene::RbfEdit& edit = *scene.rbf;
  Figure f;
  f.theme = options.theme;
  detail::addSceneText(f, sampled, ViewKind::Rbf, "one edit, " + std::to_string(edit.kernels.size()) + (edit.kernels.size() == 1 ? " kernel" : " kernels"));
  // From the side: x to the right, z up, y away from the viewer.
  f.framing = framingFrom(scene.camera.azimuth - 70, scene.camera.elevation + 20, scene.camera.zoom);
  const Point toViewer = f.framing.direction;
  const Point right = f.framing.viewUp.cross(toViewer).normalized();
  const Point up = toViewer.cross(right).normalized();

  static const TriangleMesh sphere = icosphere(4);
  const Rgb moved = okabe_ito::vermillion, fg = f.theme.foreground, outline = fade(f.theme.foreground, f.theme, 0.45);
  // One row on a wide page, else two columns for four kernels.
  const std::size_t panels = edit.kernels.size();
  const std::size_t columns = panels == 4 && options.aspect < 1.6 ? 2 : panels;
  // The far side: the points farther than 1.5 radii from every moved handle.
  constexpr double kFar = 1.5;
  std::vector<std::size_t> far;
  for (std::size_t v = 0; v < sphere.vertices.size(); ++v) {
    bool isFar = true, anyMoved = false;
    for (std::size_t h = 0; h < edit.at.size(); ++h) {
      if ((edit.to[h] - edit.at[h]).norm() == 0) continue;
      anyMoved = true;
      isFar = isFar && (sphere.vertices[v] - edit.at[h]).norm() > kFar;
    }
    if (anyMoved && isFar) far.push_back(v);
  }
  // Every panel's surface coloured by how far it moved, on one scale that shows small moves:
  // capped at half the largest, beyond which it is all the top colour.
  std::vector<std::vector<Point>> deformed;
  double largest = 0;
  for (const RbfDeformation& deformation : sampled.rbfDeformations()) {
    deformed.push_back(deformation.apply(sphere.vertices));
    for (std::size_t v = 0; v < sphere.vertices.size(); ++v) largest = std::max(largest, (deformed.back()[v] - sphere.vertices[v]).norm());
  }
  const double cap = largest > 0 ? largest / 2 : 1;
  for (std::size_t p = 0; p < panels; ++p) {
    const RbfDeformation& deformation = sampled.rbfDeformations()[p];
    const Point at = right * (4.8 * double(p % columns)) - up * (5.0 * double(p / columns));
    Mesh surface{{}, sphere.triangles, okabe_ito::blue};
    for (const auto& x : deformed[p]) surface.vertices.push_back(x + at);
    for (const auto& [a, b, c] : sphere.triangles) {
      double moves = 0;
      for (int v : {a, b, c}) moves += (deformed[p][std::size_t(v)] - sphere.vertices[std::size_t(v)]).norm() / 3;
      surface.triangleColours.push_back(sequentialColour(std::min(moves / cap, 1.0)));
    }
    surface.ambient = 0.6;
    f.meshes.push_back(std::move(surface));
    // The sphere's outline before the edit, in front of everything (the projection is parallel).
    f.lines.push_back({detail::circle(at + toViewer * 3, right, up, 1.0, 120), outline, 1.5, 1, Dash::Dashed});
    for (std::size_t h = 0; h < edit.at.size(); ++h) {
      // Handles on the far side of the sphere from the viewer are drawn hollow.
      const bool behind = edit.at[h].dot(toViewer) < -0.2;
      if ((edit.to[h] - edit.at[h]).norm() == 0) {
        f.glyphs.push_back({edit.at[h] + at, MarkerShape::Square, behind ? f.theme.background : fg, fg, 12, -1, -1, int(h)});
        continue;
      }
      f.lines.push_back({{edit.at[h] + at + toViewer * 3, edit.to[h] + at + toViewer * 3}, moved, 3});
      f.glyphs.push_back({edit.at[h] + at, MarkerShape::Circle, f.theme.background, moved, 11});
      f.glyphs.push_back({edit.to[h] + at, MarkerShape::Circle, moved, fg, 16, -1, -1, int(h)});
    }
    const bool affine = deformation.options().affine;
    f.labels.push_back({at + up * 1.6, kernelTitle(edit.kernels[p]) + (affine ? " + affine" : ""), fg, 23, 4, true});
    f.labels.push_back({at - up * 1.45, "cond₂ " + conditionText(deformation.condition()), fg, 20, 3, true});
    if (!far.empty()) {
      double mean = 0;
      for (std::size_t v : far) mean += (deformed[p][v] - sphere.vertices[v]).norm() / double(far.size());
      f.labels.push_back({at - up * 2.05, "far side moves " + twoDecimals(mean), fg, 20, 2, true});
    }
    // Framed on the panel with room for its labels.
    for (double x : {-2.3, 2.3}) {
      for (double y : {-2.35, 1.85}) f.framing.fit.push_back(at + right * x + up * y);
    }
  }
  f.colourBar = ColourBar{"distance moved (radii); the top colour is " + twoDecimals(cap) + " or more (the most: " + twoDecimals(largest) + ")", 0, cap};

  std::size_t pins = 0;  // handles that stay where they are
  for (std::size_t h = 0; h < edit.at.size(); ++h) pins += (edit.to[h] - edit.at[h]).norm() == 0;
  const bool thinPlate = std::count(edit.kernels.begin(), edit.kernels.end(), RbfKernel::ThinPlate) > 0;
  f.notes.push_back("d(x) = Σ wⱼ φ(|x − hⱼ|)" + std::string(edit.affine ? " + A x + b" : thinPlate ? " (+ A x + b for the biharmonic spline)" : "") +
                    ", the wⱼ solved so that each handle hⱼ lands where it was moved; far side: the points over " + detail::formatFixed(kFar, 1) +
                    " from every moved handle");
  // The kernels' formulas, the scale with those that have one; no break inside "s = 0.6".
  std::string formulas;
  for (RbfKernel k : edit.kernels) {
    if (k != RbfKernel::ThinPlate) formulas += (formulas.empty() ? "φ: " : ", ") + kernelTitle(k) + " " + rbfKernelFormula(k);
  }
  if (!formulas.empty()) formulas += " with s\u00a0=\u00a0" + detail::formatFixed(edit.scale, 3);
  if (thinPlate) formulas += (formulas.empty() ? "φ: " : "; ") + std::string("biharmonic (3D thin-plate) r");
  f.notes.push_back(formulas);
  f.legend.push_back({.text = "the sphere's outline before", .colour = outline, .dash = Dash::Dashed});
  f.legend.push_back({.text = "handle moved from ○ to ●", .colour = moved, .dash = Dash::Solid, .shape = MarkerShape::Circle});
  if (pins) f.legend.push_back({.text = "pinned handle (□ behind)", .colour = fg, .dash = Dash::Solid, .shape = MarkerShape::Square});
  return f;
}

}  // namespace quatviz::viz
