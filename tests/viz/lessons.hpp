#pragma once
// The lesson scenes shipped in data/scenes/, for the tests that go through all of them.
#include <algorithm>
#include <filesystem>
#include <vector>

namespace quatviz::viz::test {

inline std::vector<std::filesystem::path> lessons() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(QUATVIZ_SCENE_DIR)) {
    if (e.path().extension() == ".json") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace quatviz::viz::test
