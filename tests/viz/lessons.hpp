#pragma once
// The lesson scenes shipped in data/scenes/, for the tests that go through all of them.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "quatviz/scene.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::viz::test {

inline std::vector<std::filesystem::path> lessons() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(QUATVIZ_SCENE_DIR)) {
    if (e.path().extension() == ".json") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// A lesson scene by name ("gimbal-lock").
inline Scene lesson(const std::string& name) { return loadScene(std::filesystem::path(QUATVIZ_SCENE_DIR) / (name + ".json")); }

/// The scene's own view options on a 4:3 page, at time t.
inline ViewOptions at(const Scene& scene, double t) {
  ViewOptions o = ViewOptions::of(scene, 4.0 / 3.0);
  o.time = t;
  return o;
}

}  // namespace quatviz::viz::test
