#pragma once
/// @file scene.hpp
/// @brief Lesson scenes: the keys, the methods to compare and the sampling, read from JSON with
/// strict validation (see data/scenes/README.md), and sampled the way the CLI and views do.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "quatviz/easing.hpp"
#include "quatviz/interpolation.hpp"
#include "quatviz/orientation_curve.hpp"
#include "quatviz/position_curve.hpp"
#include "quatviz/projection.hpp"
#include "quatviz/rotation_text.hpp"
#include "quatviz/track.hpp"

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

/// The figures a scene can be drawn as.
enum class ViewKind { S3, Body, Gimbal, Plots, Curve };
/// "s3", "body", "gimbal", "plots", "curve".
std::string viewName(ViewKind view);
/// Parses a view name; throws InvalidInput listing the names.
ViewKind parseView(const std::string& name);
/// Every view, in menu order.
const std::vector<ViewKind>& allViews();

enum class ThemeKind { Light, Dark };

/// Where the camera looks from, around the view's centre (degrees), and how close (> 0).
struct SceneCamera {
  double azimuth = 0, elevation = 0, zoom = 1;
};

enum class CurveShape { Linear, CatmullRom, Centripetal };

/// A position curve for the curve view: its key points, how it is eased along its length, and
/// how many samples each row of the figure shows.
struct SceneCurve {
  std::vector<Vector3<double>> points;
  CurveShape shape = CurveShape::CatmullRom;
  Easing<double> easing = Easing<double>::sine(0.3, 0.7);
  std::string easingName = "sine:0.3,0.7";
  int samples = 16;
  /// Intervals of the forward-differencing arc-length table (the lecture's table method).
  int tableIntervals = 16;
  PositionCurve<double> build() const;
};

/// An incremental-rotation experiment (plotted as drift against frame count).
struct SceneIncremental {
  Vector3<double> axis = Vector3<double>::UnitZ();
  double degreesPerFrame = 1;
  int frames = 100000;
  bool singlePrecision = true;
};

struct Scene {
  std::string name;
  std::string caption;
  /// At least two keys with strictly increasing times.
  std::vector<SceneKey> keys;
  std::vector<Method> methods;
  int steps = 64;
  Arc arc = Arc::Shortest;
  /// The views the scene is meant for, the first being its main figure.
  std::vector<ViewKind> views = {ViewKind::S3, ViewKind::Body, ViewKind::Plots};
  Projection projection;
  ThemeKind theme = ThemeKind::Light;
  SceneCamera camera;
  /// The current time of the figures (default: halfway between the first and last key).
  std::optional<double> time;
  /// S^3 view extras: the antipodal copy -q of every path, and slerp the long way round.
  bool showAntipodes = false, showLongWay = false;
  /// The order the gimbal view turns its rings in (an euler: or fixed: method).
  std::optional<Method> gimbal;
  std::optional<SceneCurve> curve;
  std::optional<SceneIncremental> incremental;
  /// Keyframed body colour, light intensity and camera zoom, over the keys' time.
  std::optional<ColourTrack<double>> colourTrack;
  std::optional<IntensityTrack<double>> lightTrack;
  std::optional<ZoomTrack<double>> zoomTrack;
  /// Warnings met while reading (normalized quaternions), one line each.
  std::vector<std::string> warnings;
};

/// Parses scene JSON. `source` names the file in messages, which read
/// "SOURCE: keys[2].rotation: expected ...". Throws InvalidInput.
Scene parseScene(const std::string& json, const std::string& source);

/// The text of a scene file. Throws InvalidInput for a missing or unreadable file.
std::string readSceneFile(const std::filesystem::path& path);

/// Reads and parses a scene file. Throws InvalidInput (also for a missing or unreadable file).
Scene loadScene(const std::filesystem::path& path);

/// One sample of a scene path.
struct SceneSample {
  double t = 0;
  /// Not unit for raw lerp.
  Quaternion<double> q;
  /// For matrix interpolation: the raw interpolated matrix M, ||M^T M - I|| and det M.
  std::optional<Matrix3<double>> matrix;
  std::optional<double> orthogonalityError, determinant;
  /// For Euler and fixed interpolation: the interpolated triad.
  std::optional<EulerAngles<double>> euler;
};

/// The scene's current time: its "time", else halfway between the first and last key.
double sceneTime(const Scene& scene);

/// Samples `method` at the given times (each clamped to the key range).
std::vector<SceneSample> sampleSceneAt(const Scene& scene, const Method& method, const std::vector<double>& times);

/// The curve `method` (piecewise-slerp, squad, bezier or bspline) through the scene's keys; the
/// scene's arc picks the hemisphere of each key relative to the one before.
OrientationCurve<double> sceneCurve(const Scene& scene, const Method& method);

/// Samples `method` over the scene's keys: steps + 1 samples evenly spread over the key times,
/// each segment between consecutive keys interpolated on its own. For the quaternion methods each
/// key is first moved to the hemisphere the scene's arc asks for from its predecessor, so the path
/// is continuous on S^3.
std::vector<SceneSample> sampleScene(const Scene& scene, const Method& method);

}  // namespace quatviz
