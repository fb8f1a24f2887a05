#include "scene_document.hpp"

#include <QFileInfo>
#include <cmath>
#include <QUndoCommand>

#include "quatviz/atomic_file.hpp"

namespace quatviz::gui {

/// One undoable edit: the JSON before and after. The first redo (QUndoStack::push) takes the
/// scene already sampled when the edit was checked; later ones sample the JSON again.
class JsonEdit : public QUndoCommand {
 public:
  JsonEdit(SceneDocument* doc, SceneDocument::Json before, SceneDocument::Json after, const QString& what,
           std::shared_ptr<const SampledScene> prepared)
      : QUndoCommand(what), doc_(doc), before_(std::move(before)), after_(std::move(after)), prepared_(std::move(prepared)) {}
  void undo() override { doc_->apply(before_); }
  void redo() override { doc_->apply(after_, std::move(prepared_)); }

 private:
  SceneDocument* doc_;
  SceneDocument::Json before_, after_;
  std::shared_ptr<const SampledScene> prepared_;
};

namespace {
/// Parses and samples a scene: one that parses can still be impossible to sample (nlerp between
/// exact antipodes the long way), and is refused as a whole, like a parse error.
std::shared_ptr<const SampledScene> sample(const std::string& text, const std::string& source) {
  // The views draw at most kFigureSteps steps of a path; the JSON keeps the scene's own count.
  return std::make_shared<const SampledScene>(forFigures(parseScene(text, source)));
}
}  // namespace

SceneDocument::SceneDocument(QObject* parent) : QObject(parent), sampled_(sample(defaultSceneJson(), "default scene")) {
  json_ = Json::parse(defaultSceneJson());
}

void SceneDocument::open(const QString& path) { openText(readSceneFile(path.toStdString()), path, path); }

void SceneDocument::openText(const std::string& text, const QString& source, const QString& path) {
  std::shared_ptr<const SampledScene> sampled = sample(text, source.toStdString());
  previewBase_.reset();
  json_ = Json::parse(text);
  sampled_ = std::move(sampled);
  path_ = path;
  source_ = source;
  undo_.clear();
  emit replaced();
  emit changed();
}

std::string SceneDocument::text() const { return json_.dump(2) + "\n"; }

void SceneDocument::save(const QString& path) {
  writeFileAtomically(path.toStdString(), text());
  path_ = path;
  undo_.setClean();
}

void SceneDocument::apply(const Json& json, std::shared_ptr<const SampledScene> sampled) {
  sampled_ = sampled ? std::move(sampled) : sample(json.dump(), source_.toStdString());
  json_ = json;
  emit changed();
}

void SceneDocument::edit(const Json& candidate, const QString& what) {
  auto sampled = sample(candidate.dump(), "the edited scene");  // throws: the document stays as it was
  undo_.push(new JsonEdit(this, json_, candidate, what, std::move(sampled)));
}

SceneDocument::Json SceneDocument::keysWithTimes() const {
  Json keys = json_["keys"];
  for (std::size_t i = 0; i < keys.size(); ++i) keys[i]["time"] = scene().keys[i].time;
  return keys;
}

namespace {
void requireKey(const SceneDocument::Json& keys, int key) {
  if (key < 0 || key >= static_cast<int>(keys.size())) throw InvalidInput("there is no key " + std::to_string(key));
}
}  // namespace

void SceneDocument::setKeyRotation(int key, const std::string& rotation) {
  Json j = json_;
  requireKey(j["keys"], key);
  // Checked here too, so that the message names the entry rather than the JSON path.
  (void)parseRotation(rotation);
  j["keys"][static_cast<std::size_t>(key)]["rotation"] = rotation;
  edit(j, QString("Edit key %1").arg("q" + QString::number(key)));
}

void SceneDocument::previewKeyRotation(int key, const std::string& rotation) {
  Json j = json_;
  requireKey(j["keys"], key);
  (void)parseRotation(rotation);
  j["keys"][static_cast<std::size_t>(key)]["rotation"] = rotation;
  preview(j);
}

void SceneDocument::previewRbfHandle(int handle, const Vector3<double>& to) {
  Json j = json_;
  if (!j.contains("rbf") || !j["rbf"].contains("handles") || handle < 0 || handle >= static_cast<int>(j["rbf"]["handles"].size())) {
    throw InvalidInput("there is no RBF handle " + std::to_string(handle));
  }
  // To a millionth: finer than a pixel, and the saved file stays readable.
  Json point = Json::array();
  for (int a = 0; a < 3; ++a) point.push_back(std::round(to[a] * 1e6) / 1e6);
  j["rbf"]["handles"][static_cast<std::size_t>(handle)]["to"] = point;
  preview(j);
}

void SceneDocument::previewPole(const std::string& rotation) {
  Json j = json_;
  (void)parseRotation(rotation);
  j["pole"] = rotation;
  preview(j);
}

void SceneDocument::preview(const Json& candidate) {
  auto sampled = sample(candidate.dump(), "the edited scene");  // throws: the document stays as it was
  if (!previewBase_) previewBase_ = json_;
  apply(candidate, std::move(sampled));
}

void SceneDocument::commitPreview(const QString& what) {
  if (!previewBase_) return;
  Json before = std::move(*previewBase_);
  previewBase_.reset();
  if (before == json_) return;
  undo_.push(new JsonEdit(this, std::move(before), json_, what, sampled_));
}

void SceneDocument::setKeyTime(int key, double time) {
  Json j = json_;
  requireKey(j["keys"], key);
  if (!std::isfinite(time)) throw InvalidInput("a key time must be finite");
  j["keys"] = keysWithTimes();
  const auto i = static_cast<std::size_t>(key);
  if (i > 0 && !(time > scene().keys[i - 1].time)) {
    throw InvalidInput("key " + std::to_string(key) + "'s time must be after key " + std::to_string(key - 1) + "'s (" +
                       formatNumber(scene().keys[i - 1].time) + ")");
  }
  if (i + 1 < scene().keys.size() && !(time < scene().keys[i + 1].time)) {
    throw InvalidInput("key " + std::to_string(key) + "'s time must be before key " + std::to_string(key + 1) + "'s (" +
                       formatNumber(scene().keys[i + 1].time) + ")");
  }
  j["keys"][i]["time"] = time;
  edit(j, QString("Set the time of key %1").arg("q" + QString::number(key)));
}

void SceneDocument::insertKey(int at, const std::string& rotation, double time) {
  Json j = json_;
  Json keys = keysWithTimes();
  if (at < 0 || at > static_cast<int>(keys.size())) throw InvalidInput("cannot insert a key at " + std::to_string(at));
  (void)parseRotation(rotation);
  keys.insert(keys.begin() + at, Json{{"rotation", rotation}, {"time", time}});
  j["keys"] = keys;
  edit(j, "Add a key");
}

void SceneDocument::duplicateKey(int key) {
  requireKey(json_["keys"], key);
  const auto i = static_cast<std::size_t>(key);
  // Halfway to the next key, or one key interval past the last.
  const double time = i + 1 < scene().keys.size() ? (scene().keys[i].time + scene().keys[i + 1].time) / 2
                                                 : scene().keys[i].time + (scene().keys[i].time - scene().keys[i - 1].time);
  insertKey(key + 1, scene().keys[i].text, time);
}

void SceneDocument::removeKey(int key) {
  Json j = json_;
  requireKey(j["keys"], key);
  if (j["keys"].size() <= 2) throw InvalidInput("a scene needs at least two keys");
  j["keys"].erase(static_cast<std::size_t>(key));
  edit(j, QString("Delete key %1").arg("q" + QString::number(key)));
}

void SceneDocument::moveKey(int key, int offset) {
  Json j = json_;
  requireKey(j["keys"], key);
  const int other = key + offset;
  requireKey(j["keys"], other);
  // The rotations change places; the times stay in order.
  Json keys = keysWithTimes();
  std::swap(keys[static_cast<std::size_t>(key)]["rotation"], keys[static_cast<std::size_t>(other)]["rotation"]);
  j["keys"] = keys;
  edit(j, QString("Move key %1").arg("q" + QString::number(key)));
}

void SceneDocument::setMethodEnabled(const std::string& method, bool enabled) {
  Json j = json_;
  Json methods = j.contains("methods") ? j["methods"] : Json::array({"slerp"});
  Json updated = Json::array();
  bool present = false;
  for (const auto& m : methods) {
    if (m.get<std::string>() == method) {
      present = true;
      if (!enabled) continue;
    }
    updated.push_back(m);
  }
  if (enabled && !present) updated.push_back(method);
  if (updated.empty()) throw InvalidInput("keep at least one method");
  j["methods"] = updated;
  edit(j, QString::fromStdString((enabled ? "Compare " : "Hide ") + method));
}

void SceneDocument::setSteps(int steps) {
  Json j = json_;
  j["steps"] = steps;
  edit(j, "Set the sample count");
}

void SceneDocument::setArc(Arc arc) {
  Json j = json_;
  j["arc"] = arc == Arc::Longest ? "longest" : "shortest";
  edit(j, "Choose the arc");
}

void SceneDocument::setProjection(const std::string& projection) {
  Json j = json_;
  j["projection"] = projection;
  edit(j, "Choose the projection");
}

void SceneDocument::setPole(const std::string& rotation) {
  Json j = json_;
  (void)parseRotation(rotation);
  j["pole"] = rotation;
  edit(j, "Choose the pole");
}

}  // namespace quatviz::gui
