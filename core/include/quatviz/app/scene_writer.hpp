#pragma once
/// @file scene_writer.hpp
/// @brief The scene file format written: the reader's inverse (parseScene(sceneText(s)) gives
/// back s), with the fields left at their defaults left out.

#include <string>

#include "quatviz/scene.hpp"

namespace quatviz::app {

/// The JSON text of `scene` (two-space indented, ending in a newline), as a scene file holds it.
/// Numbers are written with the fewest digits that read back as the same double.
std::string sceneText(const Scene& scene);

}  // namespace quatviz::app
