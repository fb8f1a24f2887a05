#pragma once
/// @file presentation.hpp
/// @brief App-facing parts of a scene: which figures it is drawn as, in which theme, from where.
/// The numbers of a scene do not depend on anything here.

#include <string>
#include <vector>

#include "quatviz/names.hpp"

namespace quatviz {

/// The figures a scene can be drawn as.
enum class ViewKind { S3, Body, Gimbal, Plots, Curve, Circle, Projections, Rotate, Shape, Rbf };
/// s3, body, gimbal, plots, curve -- also the menu order.
const NameTable<ViewKind>& viewNames();
/// viewNames().name(view).
std::string viewName(ViewKind view);

enum class ThemeKind { Light, Dark };
/// light, dark.
const NameTable<ThemeKind>& themeNames();

/// Where the camera looks from, around the view's centre (degrees), and how close (> 0).
struct SceneCamera {
  double azimuth = 0, elevation = 0, zoom = 1;
};

}  // namespace quatviz
