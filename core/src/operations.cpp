#include "quatviz/app/operations.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "quatviz/incremental.hpp"
#include "quatviz/limits.hpp"
#include "quatviz/method.hpp"
#include "quatviz/number_text.hpp"
#include "quatviz/rotation_text.hpp"

namespace quatviz::app {

// -- Field names --------------------------------------------------------------------------------

InvalidInput renamedField(const InvalidInput& error, const FieldSpelling& spelling) {
  const std::string& field = error.field();
  if (field.empty() || !error.source().empty()) return error;
  for (const auto& [from, to] : spelling.names) {
    if (field == from || (field.starts_with(from) && (field[from.size()] == '.' || field[from.size()] == '['))) {
      return InvalidInput(to + field.substr(from.size()), error.problem(), error.source());
    }
  }
  return InvalidInput(spelling.prefix + field, error.problem(), error.source());
}

// -- Keys ---------------------------------------------------------------------------------------

std::string quaternionText(const Quaternion<double>& q) {
  if (!q.isFinite()) throw InvalidInput("a quaternion must be finite");
  if (!(q.coeffs().cwiseAbs().maxCoeff() > 0)) throw InvalidInput("a zero quaternion is not a rotation");
  return formatRotation(KeyRotation<double>::fromQuaternion(q), "quat");
}

ReadKeys readKeys(const std::vector<KeyInput>& keys, const std::optional<std::vector<double>>& times) {
  ReadKeys out;
  const std::size_t count = keys.size();
  if (count < 2) throw InvalidInput("keys", "at least two keys are needed, got " + std::to_string(count));
  if (count > kMaxKeys) throw InvalidInput("keys", "at most " + std::to_string(kMaxKeys) + " keys, got " + std::to_string(count));
  for (std::size_t i = 0; i < count; ++i) {
    try {
      const KeyInput& given = keys[i];
      std::string text = std::holds_alternative<std::string>(given) ? std::get<std::string>(given) : quaternionText(std::get<Quaternion<double>>(given));
      ParsedRotation parsed = parseRotation(text);
      for (auto& w : parsed.warnings) out.warnings.push_back(KeyWarning{i, std::move(w)});
      out.keys.push_back(SceneKey{parsed.key, std::move(text), double(i) / double(count - 1)});
    } catch (const InvalidInput& e) {
      throw e.within("keys[" + std::to_string(i) + "]");
    }
  }
  if (times) {
    if (times->size() != count) {
      throw InvalidInput("times", "has " + std::to_string(times->size()) + " values for " + std::to_string(count) + " keys");
    }
    if (const auto problem = findKeyTimeProblem(*times)) throw InvalidInput("times[" + std::to_string(problem->key) + "]", problem->message);
    for (std::size_t i = 0; i < count; ++i) out.keys[i].time = (*times)[i];
  }
  return out;
}

KeyedScene keyedScene(const KeyedSceneRequest& request) {
  KeyedScene out;
  Scene& scene = out.scene;
  scene.name = request.name;
  try {
    scene.methods = {Method::parse(request.method)};
  } catch (const InvalidInput& e) {
    throw e.within("method");
  }
  ReadKeys read = readKeys(request.keys, request.times);
  scene.keys = std::move(read.keys);
  out.warnings = std::move(read.warnings);
  checkSteps(request.steps, "steps");
  scene.steps = static_cast<int>(request.steps);
  scene.arc = request.arc;
  return out;
}

// -- Curves -------------------------------------------------------------------------------------

PositionCurve<double> bezierCurve(const std::vector<Vector3<double>>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) throw InvalidInput("points[" + std::to_string(i) + "]", "is not finite");
  }
  if (points.size() < 4 || (points.size() - 1) % 3 != 0) {
    throw InvalidInput("points", "a Bezier curve needs 3n + 1 control points (4 for one cubic), got " + std::to_string(points.size()));
  }
  return PositionCurve<double>::bezier(points);
}

const NameTable<ArcLengthMethod>& arcLengthMethodNames() {
  static const NameTable<ArcLengthMethod> names("arc-length method", {{ArcLengthMethod::Gauss, "gauss"}, {ArcLengthMethod::Table, "table"}});
  return names;
}

LengthEstimate<double> arcLength(const PositionCurve<double>& curve, const std::string& methodName, std::optional<double> tolerance,
                                 std::optional<long long> samples) {
  ArcLengthMethod method;
  try {
    method = arcLengthMethodNames().parse(methodName);
  } catch (const InvalidInput& e) {
    throw e.within("method");
  }
  if (method == ArcLengthMethod::Gauss) {
    if (samples) throw InvalidInput("samples", "goes with the table method");
    const double relative = tolerance.value_or(kDefaultArcLengthTolerance);
    if (!(relative > 0) || !(relative < 1)) {
      throw InvalidInput("tolerance", "must be in (0, 1) (relative to the length), got " + formatNumber(relative));
    }
    return adaptiveGaussLength(curve, 0.0, 1.0, relative * controlPolygonLength(curve));
  }
  if (tolerance) throw InvalidInput("tolerance", "goes with the gauss method");
  const long long chords = samples.value_or(kDefaultArcLengthSamples);
  if (chords < 1 || chords > kMaxArcLengthTable) {
    throw InvalidInput("samples", "must be in [1, " + std::to_string(kMaxArcLengthTable) + "], got " + std::to_string(chords));
  }
  const ArcLengthTable<double> table(curve, static_cast<int>(chords));
  return {table.totalLength(), table.evaluations()};
}

std::vector<ArcLengthRow> reparameterize(const PositionCurve<double>& curve, long long steps, const Easing<double>& easing) {
  checkSteps(steps, "steps");
  const ArcLengthParametrization<double> arc(curve, 1e-13 * controlPolygonLength(curve));
  const double total = arc.totalLength();
  std::vector<ArcLengthRow> rows;
  rows.reserve(static_cast<std::size_t>(steps) + 1);
  for (long long i = 0; i <= steps; ++i) {
    ArcLengthRow row;
    row.t = i == steps ? 1.0 : double(i) / double(steps);
    row.s = i == steps ? total : total * easing.position(row.t);
    row.u = arc.parameterAt(row.s);
    row.point = curve.position(row.u);
    rows.push_back(row);
  }
  return rows;
}

// -- Incremental rotation -----------------------------------------------------------------------

const NameTable<Precision>& precisionNames() {
  static const NameTable<Precision> names("precision", {{Precision::Float, "float"}, {Precision::Double, "double"}});
  return names;
}

const NameTable<IncrementalStrategy>& incrementalStrategyNames() {
  static const NameTable<IncrementalStrategy> names("strategy", {{IncrementalStrategy::RotateObject, "rotate-object"},
                                                                  {IncrementalStrategy::AccumulateMatrix, "accumulate-matrix"},
                                                                  {IncrementalStrategy::RebuildMatrix, "rebuild-matrix"}});
  return names;
}

IncrementalDrift runDrift(const Vector3<double>& axis, double degreesPerFrame, long long frames, Precision precision) {
  if (!axis.allFinite()) throw InvalidInput("axis", "must be finite");
  if (axis.isZero(0)) throw InvalidInput("axis", "has no direction");
  if (!std::isfinite(degreesPerFrame)) throw InvalidInput("degreesPerFrame", "must be finite");
  if (frames < 1 || frames > kMaxIncrementalFrames) {
    throw InvalidInput("frames", "must be in [1, " + std::to_string(kMaxIncrementalFrames) + "], got " + std::to_string(frames));
  }
  // Made a unit here, in double: an axis of subnormal components has no direction in float.
  const Vector3<double> unit = unitDirection<double>(axis);
  IncrementalDrift drift;
  for (IncrementalStrategy strategy : incrementalStrategyNames().values()) {
    IncrementalDrift::Run run{strategy, {}, {}};
    if (precision == Precision::Float) {
      const auto r = simulateIncremental<float>(strategy, unit.cast<float>(), Angle<float>::degrees(float(degreesPerFrame)), int(frames));
      run.errorToExact.assign(r.errorToExact.begin(), r.errorToExact.end());
      run.orthogonalityError.assign(r.orthogonalityError.begin(), r.orthogonalityError.end());
    } else {
      auto r = simulateIncremental<double>(strategy, unit, Angle<double>::degrees(degreesPerFrame), int(frames));
      run.errorToExact = std::move(r.errorToExact);
      run.orthogonalityError = std::move(r.orthogonalityError);
    }
    drift.runs.push_back(std::move(run));
  }
  return drift;
}

// -- Lessons ------------------------------------------------------------------------------------

namespace {

/// The scene's "name", or empty when the file cannot be read as a scene object with one.
std::string titleOf(const std::filesystem::path& file) {
  try {
    const nlohmann::json j = nlohmann::json::parse(readSceneFile(file), nullptr, false);
    if (j.is_object() && j.contains("name") && j["name"].is_string()) return j["name"].get<std::string>();
  } catch (const std::exception&) {
  }
  return {};
}

}  // namespace

std::filesystem::path lessonDirectory(const std::vector<std::filesystem::path>& directories) {
  std::string looked;
  for (const auto& d : directories) {
    std::error_code ec;
    if (std::filesystem::is_directory(d, ec)) return d;
    looked += (looked.empty() ? "" : " and ") + d.string();
  }
  throw InvalidInput("the lessons are not installed (looked in " + looked + ")");
}

LessonCatalogue lessonCatalogue(const std::vector<std::filesystem::path>& directories) {
  LessonCatalogue catalogue;
  catalogue.directory = lessonDirectory(directories);
  auto add = [&](const std::string& name, bool inLecture) {
    const std::filesystem::path file = catalogue.directory / (name + ".json");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) return;
    for (const Lesson& l : catalogue.lessons) {
      if (l.name == name) return;
    }
    catalogue.lessons.push_back(Lesson{name, file, titleOf(file), inLecture});
  };
  // The lecture's order: one file stem a line, '#' starting a comment line.
  std::ifstream order(catalogue.directory / "lessons.txt");
  for (std::string line; std::getline(order, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    add(line.substr(first, line.find_last_not_of(" \t\r") + 1 - first), true);
  }
  std::vector<std::string> others;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(catalogue.directory, ec)) {
    if (entry.path().extension() == ".json") others.push_back(entry.path().stem().string());
  }
  std::sort(others.begin(), others.end());
  for (const auto& name : others) add(name, false);
  return catalogue;
}

std::vector<Lesson> LessonCatalogue::lecture() const {
  std::vector<Lesson> out;
  for (const Lesson& l : lessons) {
    if (l.inLecture) out.push_back(l);
  }
  return out;
}

const Lesson& LessonCatalogue::find(const std::string& name) const {
  for (const Lesson& l : lessons) {
    if (l.name == name) return l;
  }
  std::string names;
  for (const Lesson& l : lecture()) names += (names.empty() ? "" : ", ") + l.name;
  throw InvalidInput("name", "no lesson " + quatviz::quoted(name) + " (lessons: " + names + ")");
}

}  // namespace quatviz::app
