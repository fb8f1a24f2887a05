#pragma once
/// @file scene.hpp
/// @brief Lesson scenes: the keys, the methods to compare and the sampling, read from JSON with
/// strict validation (see data/scenes/README.md), and sampled the way the CLI and views do.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "quatviz/interpolation.hpp"
#include "quatviz/orientation_curve.hpp"
#include "quatviz/rotation_text.hpp"

namespace quatviz {

/// Largest number of steps a path may be sampled with (steps + 1 samples).
inline constexpr int kMaxSteps = 1'000'000;
/// Largest number of keys in a scene or on the command line.
inline constexpr std::size_t kMaxKeys = 100'000;

struct SceneKey {
  KeyRotation<double> rotation;
  /// The ROT text the key was given as.
  std::string text;
  double time = 0;
};

struct Scene {
  std::string name;
  std::string caption;
  /// At least two keys with strictly increasing times.
  std::vector<SceneKey> keys;
  std::vector<Method> methods;
  int steps = 64;
  Arc arc = Arc::Shortest;
  /// Warnings met while reading (normalized quaternions), one line each.
  std::vector<std::string> warnings;
};

/// Parses scene JSON. `source` names the file in messages, which read
/// "SOURCE: keys[2].rotation: expected ...". Throws InvalidInput.
Scene parseScene(const std::string& json, const std::string& source);

/// Reads and parses a scene file. Throws InvalidInput (also for a missing or unreadable file).
Scene loadScene(const std::filesystem::path& path);

/// One sample of a scene path.
struct SceneSample {
  double t = 0;
  Quaternion<double> q;
  /// For matrix interpolation: ||M^T M - I|| and det M of the raw interpolated matrix.
  std::optional<double> orthogonalityError, determinant;
};

/// The curve `method` (piecewise-slerp, squad, bezier or bspline) through the scene's keys; the
/// scene's arc picks the hemisphere of each key relative to the one before.
OrientationCurve<double> sceneCurve(const Scene& scene, const Method& method);

/// Samples `method` over the scene's keys: steps + 1 samples evenly spread over the key times,
/// each segment between consecutive keys interpolated on its own. For the quaternion methods each
/// key is first moved to the hemisphere the scene's arc asks for from its predecessor, so the path
/// is continuous on S^3.
std::vector<SceneSample> sampleScene(const Scene& scene, const Method& method);

}  // namespace quatviz
