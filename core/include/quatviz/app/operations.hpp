#pragma once
/// @file operations.hpp
/// @brief The use cases the command line, the window and the Python module share, each written
/// once: a scene of keys, the length of a Bezier curve and its reparameterization by arc length,
/// the incremental-rotation drift, the lesson catalogue and the text of a quaternion key.
///
/// Every check is made here. An error about an argument is an InvalidInput whose field() is the
/// argument's name ("steps", "keys[2]", "times[1]", "tolerance", "samples", "frames"), which each
/// front-end spells its own way (renamedField): the CLI's "--steps", Python's keyword "steps".

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "quatviz/arc_length.hpp"
#include "quatviz/easing.hpp"
#include "quatviz/errors.hpp"
#include "quatviz/position_curve.hpp"
#include "quatviz/sampled_scene.hpp"
#include "quatviz/scene.hpp"

namespace quatviz::app {

// -- Field names --------------------------------------------------------------------------------

/// How a front-end spells the fields of core's errors: pairs (core's first path component, the
/// front-end's spelling), e.g. {"keys[0]", "--from"} or {"degreesPerFrame", "degrees_per_frame"},
/// and a prefix put before any other field ("--" for the CLI, "" for Python).
struct FieldSpelling {
  std::vector<std::pair<std::string, std::string>> names;
  std::string prefix;
};

/// The same error with its field spelt as `spelling` says. A pair matches the whole field or its
/// start up to a '.' or '[' ("keys" matches "keys[2].rotation"); the first matching pair wins.
/// Errors read from a source (a file), and errors of no field, are returned as they are.
InvalidInput renamedField(const InvalidInput& error, const FieldSpelling& spelling);

/// Runs `f`, rethrowing any InvalidInput about one of its arguments under `spelling`.
template <typename F>
decltype(auto) withFieldSpelling(const FieldSpelling& spelling, F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const InvalidInput& e) {
    throw renamedField(e, spelling);
  }
}

// -- Keys ---------------------------------------------------------------------------------------

/// The ROT text of a quaternion, "quat:w,x,y,z", with numbers that read back exactly. Throws
/// InvalidInput for a zero or non-finite quaternion.
std::string quaternionText(const Quaternion<double>& q);

/// A key as a front-end is given it: a ROT text or a quaternion (w, x, y, z).
using KeyInput = std::variant<std::string, Quaternion<double>>;

struct KeyWarning {
  std::size_t key = 0;
  std::string text;
};

/// Keys read from what a front-end was given.
struct ReadKeys {
  std::vector<SceneKey> keys;
  /// What the keys' reading said (a quaternion that was normalized), by key.
  std::vector<KeyWarning> warnings;
};

/// 2 to kMaxKeys keys, each a ROT or a quaternion, at `times` (as many as keys, strictly
/// increasing: findKeyTimeProblem), or evenly spread over [0, 1] without them. Throws InvalidInput
/// about "keys", "keys[I]", "times" or "times[I]".
ReadKeys readKeys(const std::vector<KeyInput>& keys, const std::optional<std::vector<double>>& times);

/// A scene of keys, one method and a number of steps, as `quatviz sample --keys` and Python's
/// sample_keys ask for it.
struct KeyedSceneRequest {
  std::string method;
  std::vector<KeyInput> keys;
  /// One time a key, strictly increasing; evenly spread over [0, 1] when absent.
  std::optional<std::vector<double>> times;
  long long steps = 64;
  Arc arc = Arc::Shortest;
  /// The scene's name.
  std::string name = "keys";
};

struct KeyedScene {
  Scene scene;
  /// What the keys' reading said (a quaternion that was normalized), by key.
  std::vector<KeyWarning> warnings;
};

/// The scene of `request`: its keys as readKeys reads them, 1 to kMaxSteps steps (checkSteps).
/// Throws InvalidInput about "method", "keys", "keys[I]", "times", "times[I]" or "steps".
KeyedScene keyedScene(const KeyedSceneRequest& request);

// -- Curves -------------------------------------------------------------------------------------

/// A cubic Bezier curve of 3n + 1 finite control points. Throws InvalidInput about "points".
PositionCurve<double> bezierCurve(const std::vector<Vector3<double>>& points);

/// How arcLength measures: adaptive Gauss-Legendre quadrature, or the forward-differencing table.
enum class ArcLengthMethod { Gauss, Table };
/// gauss, table.
const NameTable<ArcLengthMethod>& arcLengthMethodNames();

inline constexpr double kDefaultArcLengthTolerance = 1e-12;
inline constexpr long long kDefaultArcLengthSamples = 1000;

/// The length of `curve` and the evaluations it took: Gauss to the relative `tolerance` in (0, 1)
/// (default 1e-12), or the table of `samples` chords in [1, kMaxArcLengthTable] (default 1000).
/// The tolerance goes with gauss only, the samples with table only. Throws InvalidInput about
/// "method", "tolerance" or "samples".
LengthEstimate<double> arcLength(const PositionCurve<double>& curve, const std::string& method,
                                 std::optional<double> tolerance = std::nullopt, std::optional<long long> samples = std::nullopt);

/// One sample of a curve reparameterized by arc length: time t, the distance s = L ease(t) along
/// the curve, the curve parameter u = G⁻¹(s) there and the point.
struct ArcLengthRow {
  double t = 0, u = 0, s = 0;
  Vector3<double> point = Vector3<double>::Zero();
};

/// steps + 1 samples of `curve` equally spaced in eased arc length (t = i / steps, the last
/// exactly at the end). Throws InvalidInput about "steps".
std::vector<ArcLengthRow> reparameterize(const PositionCurve<double>& curve, long long steps, const Easing<double>& easing);

// -- Incremental rotation -----------------------------------------------------------------------

enum class Precision { Float, Double };
/// float, double.
const NameTable<Precision>& precisionNames();

/// The lecture's three incremental strategies (rotate the object, accumulate the matrix, rebuild
/// it from the angle) turning about `axis` (finite, non-zero) by `degreesPerFrame` (finite) for
/// 1 to kMaxIncrementalFrames `frames`, computed in `precision`. Throws InvalidInput about "axis",
/// "degreesPerFrame" or "frames".
IncrementalDrift runDrift(const Vector3<double>& axis, double degreesPerFrame, long long frames, Precision precision);

/// The name of a strategy: rotate-object, accumulate-matrix, rebuild-matrix.
const NameTable<IncrementalStrategy>& incrementalStrategyNames();

// -- Lessons ------------------------------------------------------------------------------------

struct Lesson {
  /// The file's stem ("lerp-vs-slerp").
  std::string name;
  std::filesystem::path file;
  /// The scene's "name", when it has one and it can be read; else empty.
  std::string title;
  /// Named in lessons.txt (the lecture's order); false for any other scene of the folder.
  bool inLecture = false;
};

struct LessonCatalogue {
  std::filesystem::path directory;
  /// The lessons of lessons.txt in its order (those whose file exists), then every other scene
  /// of the folder by name.
  std::vector<Lesson> lessons;
  /// The lessons in the lecture's order, without the other scenes.
  std::vector<Lesson> lecture() const;
  /// The lesson called `name`; throws InvalidInput about "name" listing the lecture's lessons.
  const Lesson& find(const std::string& name) const;
};

/// The first of `directories` that exists (the source tree's scenes, then the installed ones).
/// Throws InvalidInput when none does.
std::filesystem::path lessonDirectory(const std::vector<std::filesystem::path>& directories);

/// The lessons of the first existing of `directories`. Throws InvalidInput when none exists.
LessonCatalogue lessonCatalogue(const std::vector<std::filesystem::path>& directories);

}  // namespace quatviz::app
