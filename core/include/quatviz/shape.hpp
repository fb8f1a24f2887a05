#pragma once
/// @file shape.hpp
/// @brief Shape keyframes of the lessons' aircraft: each key is the same six boxes (one topology,
/// 48 vertices) with its own wing span, wing sweep and fin height, and the shapes in between are
/// blended vertex by vertex (ShapeTrack: step, linear or Catmull-Rom cubic through the keys).

#include <array>
#include <vector>

#include "quatviz/track.hpp"

namespace quatviz {

/// The parameters a shape key sets.
struct AircraftShape {
  double span = 1;   ///< wing half-span, in units of the default wing (0.2 to 3)
  double sweep = 0;  ///< wing sweep back, degrees (-60 to 60)
  double fin = 1;    ///< fin height, in units of the default fin (0.2 to 3)
};

/// The aircraft's vertices in body coordinates (x to the nose, y to the left wing, z up), 8 per
/// box: fuselage, wings, tailplane, nose, fin, left wing tip. Throws InvalidInput for parameters
/// outside their ranges.
Eigen::Matrix<double, 3, Eigen::Dynamic> aircraftVertices(const AircraftShape& shape);

/// The triangles of aircraftVertices (the same for every shape), and how many belong to the hull
/// (the rest are the accent: nose, fin, wing tip).
const std::vector<std::array<int, 3>>& aircraftTriangles();
constexpr std::size_t kAircraftHullTriangles = 36;

}  // namespace quatviz
