#include "quatviz/viz/style.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace quatviz::viz {

Theme Theme::light() {
  return {ThemeKind::Light, {1, 1, 1}, {0.1, 0.1, 0.1}, {0.78, 0.78, 0.8}, okabe_ito::black};
}

Theme Theme::dark() {
  return {ThemeKind::Dark, {0.1, 0.11, 0.13}, {0.92, 0.92, 0.92}, {0.35, 0.36, 0.4}, {0.95, 0.95, 0.95}};
}

Rgb methodColour(const Method& method, const Theme& theme) {
  using namespace okabe_ito;
  switch (method.kind) {
    case MethodKind::Slerp: return blue;
    case MethodKind::SlerpPower: return skyBlue;
    case MethodKind::Lerp: return vermillion;
    case MethodKind::Nlerp: return orange;
    case MethodKind::AxisAngle: return bluishGreen;
    case MethodKind::Euler: return reddishPurple;
    case MethodKind::Fixed: return theme.ink;
    // Okabe-Ito yellow is too pale on white: darkened in the light theme only.
    case MethodKind::Matrix: return theme.kind == ThemeKind::Light ? Rgb{0.70, 0.62, 0.0} : yellow;
    case MethodKind::Incremental: return bluishGreen;
    case MethodKind::PiecewiseSlerp: return blue;
    case MethodKind::Squad: return vermillion;
    case MethodKind::Bezier: return bluishGreen;
    case MethodKind::BSpline: return reddishPurple;
  }
  return theme.ink;
}

bool methodDashed(const Method& method) {
  // Colours are shared in pairs (there are eight in the palette); dashes keep the pairs apart.
  return method.kind == MethodKind::SlerpPower || method.kind == MethodKind::Squad ||
         method.kind == MethodKind::BSpline || method.kind == MethodKind::Incremental;
}

Rgb axisColour(int axis) {
  static constexpr std::array<Rgb, 3> colours = {okabe_ito::vermillion, okabe_ito::bluishGreen, okabe_ito::blue};
  return colours.at(static_cast<std::size_t>(axis));
}

Rgb stepColour(double fraction) {
  // Viridis at nine evenly spaced stops, interpolated linearly.
  static constexpr std::array<Rgb, 9> stops = {{{0.267, 0.005, 0.329},
                                                {0.283, 0.141, 0.458},
                                                {0.254, 0.265, 0.530},
                                                {0.207, 0.372, 0.553},
                                                {0.164, 0.471, 0.558},
                                                {0.128, 0.567, 0.551},
                                                {0.135, 0.659, 0.518},
                                                {0.478, 0.821, 0.318},
                                                {0.993, 0.906, 0.144}}};
  if (!std::isfinite(fraction)) fraction = 0;
  const double x = std::clamp(fraction, 0.0, 1.0) * double(stops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), stops.size() - 2);
  const double u = x - double(i);
  const Rgb& a = stops[i];
  const Rgb& b = stops[i + 1];
  return {a.r + (b.r - a.r) * u, a.g + (b.g - a.g) * u, a.b + (b.b - a.b) * u};
}

Rgb fade(const Rgb& c, const Theme& theme, double amount) {
  const Rgb& bg = theme.background;
  return {c.r + (bg.r - c.r) * amount, c.g + (bg.g - c.g) * amount, c.b + (bg.b - c.b) * amount};
}

std::string hex(const Rgb& c) {
  auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return text;
}

}  // namespace quatviz::viz
