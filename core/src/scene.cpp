#include "quatviz/scene.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace quatviz {

namespace {

using nlohmann::json;

class SceneReader {
 public:
  explicit SceneReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw InvalidInput(source_ + ": " + (path.empty() ? "" : path + ": ") + message);
  }

  static std::string typeName(const json& j) { return j.type_name(); }

  void onlyKeys(const json& object, const std::string& path, const std::set<std::string>& allowed) const {
    for (const auto& [key, value] : object.items()) {
      if (!allowed.contains(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(path.empty() ? key : path + "." + key, "unknown key (expected one of " + list + ")");
      }
    }
  }

  std::string string(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string, got " + typeName(j));
    return j.get<std::string>();
  }

  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "expected a number, got " + typeName(j));
    return j.get<double>();
  }

  Scene read(const json& root) const {
    if (!root.is_object()) fail("", "expected a JSON object at the top level, got " + typeName(root));
    onlyKeys(root, "", {"name", "caption", "keys", "methods", "steps", "arc"});
    Scene scene;
    if (root.contains("name")) scene.name = string(root["name"], "name");
    if (root.contains("caption")) scene.caption = string(root["caption"], "caption");
    readKeys(root, scene);
    readMethods(root, scene);
    if (root.contains("steps")) {
      const json& s = root["steps"];
      if (!s.is_number_integer()) fail("steps", "expected an integer, got " + typeName(s));
      const auto value = s.get<long long>();
      if (value < 1 || value > kMaxSteps) {
        fail("steps", "must be in [1, " + std::to_string(kMaxSteps) + "], got " + std::to_string(value));
      }
      scene.steps = static_cast<int>(value);
    }
    if (root.contains("arc")) {
      const std::string arc = string(root["arc"], "arc");
      if (arc == "shortest") scene.arc = Arc::Shortest;
      else if (arc == "longest") scene.arc = Arc::Longest;
      else fail("arc", "expected \"shortest\" or \"longest\", got \"" + arc + "\"");
    }
    return scene;
  }

 private:
  void readKeys(const json& root, Scene& scene) const {
    if (!root.contains("keys")) fail("keys", "missing (a scene needs at least two keys)");
    const json& keys = root["keys"];
    if (!keys.is_array()) fail("keys", "expected an array, got " + typeName(keys));
    if (keys.size() < 2) fail("keys", "expected at least 2 keys, got " + std::to_string(keys.size()));
    if (keys.size() > kMaxKeys) {
      fail("keys", "at most " + std::to_string(kMaxKeys) + " keys, got " + std::to_string(keys.size()));
    }
    std::size_t timed = 0;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const std::string path = "keys[" + std::to_string(i) + "]";
      const json& k = keys[i];
      if (!k.is_object()) fail(path, "expected an object with \"rotation\", got " + typeName(k));
      onlyKeys(k, path, {"rotation", "time"});
      if (!k.contains("rotation")) fail(path + ".rotation", "missing");
      SceneKey key;
      key.text = string(k["rotation"], path + ".rotation");
      try {
        ParsedRotation parsed = parseRotation(key.text);
        key.rotation = parsed.key;
        for (auto& w : parsed.warnings) scene.warnings.push_back(source_ + ": " + path + ".rotation: " + w);
      } catch (const InvalidInput& e) {
        fail(path + ".rotation", e.what());
      }
      if (k.contains("time")) {
        key.time = number(k["time"], path + ".time");
        if (!std::isfinite(key.time)) fail(path + ".time", "must be finite");
        ++timed;
      }
      scene.keys.push_back(std::move(key));
    }
    if (timed == 0) {
      for (std::size_t i = 0; i < scene.keys.size(); ++i) {
        scene.keys[i].time = double(i) / double(scene.keys.size() - 1);
      }
    } else if (timed != scene.keys.size()) {
      fail("keys", "either every key has a \"time\" or none has");
    }
    for (std::size_t i = 1; i < scene.keys.size(); ++i) {
      if (!(scene.keys[i].time > scene.keys[i - 1].time)) {
        fail("keys[" + std::to_string(i) + "].time", "must be greater than the time of the key before it (" +
                                                          formatNumber(scene.keys[i - 1].time) + ")");
      }
    }
  }

  void readMethods(const json& root, Scene& scene) const {
    if (!root.contains("methods")) {
      scene.methods = {Method::parse("slerp")};
      return;
    }
    const json& methods = root["methods"];
    if (!methods.is_array()) fail("methods", "expected an array of method names, got " + typeName(methods));
    if (methods.empty()) fail("methods", "expected at least one method");
    for (std::size_t i = 0; i < methods.size(); ++i) {
      const std::string path = "methods[" + std::to_string(i) + "]";
      const std::string name = string(methods[i], path);
      Method m;
      try {
        m = Method::parse(name);
      } catch (const InvalidInput& e) {
        fail(path, e.what());
      }
      if (std::find(scene.methods.begin(), scene.methods.end(), m) != scene.methods.end()) {
        fail(path, "method '" + name + "' is listed twice");
      }
      scene.methods.push_back(m);
    }
  }

  std::string source_;
};

}  // namespace

Scene parseScene(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    // e.byte locates the problem; nlohmann's own message repeats the library's prefix.
    throw InvalidInput(source + ": not valid JSON (at byte " + std::to_string(e.byte) + ")");
  } catch (const json::out_of_range&) {
    throw InvalidInput(source + ": not valid JSON (a number is too large for a double)");
  } catch (const json::exception&) {
    throw InvalidInput(source + ": not valid JSON");
  }
  try {
    return SceneReader(source).read(root);
  } catch (const json::exception& e) {
    // Every access is type-checked first; this is a last line of defence, not a path in use.
    throw InvalidInput(source + ": unexpected value (" + std::string(e.what()) + ")");
  }
}

Scene loadScene(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(path.string() + ": cannot open the scene file");
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw InvalidInput(path.string() + ": cannot read the scene file");
  return parseScene(content.str(), path.string());
}

CurveKind curveKind(const Method& method) {
  switch (method.kind) {
    case MethodKind::PiecewiseSlerp: return CurveKind::PiecewiseSlerp;
    case MethodKind::Squad: return CurveKind::Squad;
    case MethodKind::Bezier: return CurveKind::Bezier;
    case MethodKind::BSpline: return CurveKind::BSpline;
    default: break;
  }
  throw InvalidInput("method '" + method.name() + "' is not a curve");
}

OrientationCurve<double> sceneCurve(const Scene& scene, const Method& method) {
  std::vector<Quaternion<double>> keys;
  std::vector<double> times;
  for (const auto& k : scene.keys) {
    keys.push_back(k.rotation.quaternion());
    times.push_back(k.time);
  }
  const Hemisphere hemisphere = scene.arc == Arc::Shortest  ? Hemisphere::FollowPredecessor
                                : scene.arc == Arc::Longest ? Hemisphere::OpposePredecessor
                                                            : Hemisphere::AsGiven;
  return OrientationCurve<double>(curveKind(method), keys, times, hemisphere);
}

std::vector<SceneSample> sampleScene(const Scene& scene, const Method& method) {
  const auto& keys = scene.keys;
  if (keys.size() < 2) throw InvalidInput("a scene needs at least two keys");
  if (scene.steps < 1 || scene.steps > kMaxSteps) throw InvalidInput("steps out of range");
  if (method.isCurve()) {
    const OrientationCurve<double> curve = sceneCurve(scene, method);
    std::vector<SceneSample> samples;
    samples.reserve(static_cast<std::size_t>(scene.steps) + 1);
    for (int i = 0; i <= scene.steps; ++i) {
      SceneSample s;
      s.t = curve.timeOfSample(i, scene.steps);
      s.q = curve.value(s.t);
      samples.push_back(s);
    }
    return samples;
  }

  // Quaternion methods see a sign-continuous chain of keys; the others see the keys as given.
  std::vector<KeyRotation<double>> given;
  for (const auto& k : keys) given.push_back(k.rotation);
  const bool usesSign = method.usesQuaternionSign();
  const std::vector<KeyRotation<double>> chain = usesSign ? chainHemispheres(given, scene.arc) : given;
  std::vector<std::unique_ptr<OrientationPath<double>>> segments;
  std::vector<const MatrixPath<double>*> matrices;
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
    // The chain already sits on the hemispheres the arc asks for.
    segments.push_back(makePath(method, chain[i], chain[i + 1], usesSign ? Arc::AsGiven : scene.arc));
    matrices.push_back(dynamic_cast<const MatrixPath<double>*>(segments.back().get()));
  }

  const double t0 = keys.front().time, t1 = keys.back().time;
  std::vector<SceneSample> samples;
  samples.reserve(static_cast<std::size_t>(scene.steps) + 1);
  std::size_t segment = 0;
  for (int i = 0; i <= scene.steps; ++i) {
    const double t = i == scene.steps ? t1 : t0 + (t1 - t0) * (double(i) / double(scene.steps));
    while (segment + 1 < segments.size() && t >= keys[segment + 1].time) ++segment;
    const double start = keys[segment].time, end = keys[segment + 1].time;
    const double u = t >= end ? 1.0 : (t - start) / (end - start);
    SceneSample s;
    s.t = t;
    s.q = segments[segment]->value(u);
    if (const MatrixPath<double>* matrix = matrices[segment]) {
      const Matrix3<double> m = matrix->matrix(u);
      s.orthogonalityError = orthogonalityError(m);
      s.determinant = m.determinant();
    }
    samples.push_back(s);
  }
  return samples;
}

}  // namespace quatviz
