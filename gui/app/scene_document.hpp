#pragma once
// The open scene: its JSON (the file format, kept as written so that saving and undoing are
// byte-exact), the scene parsed and sampled from it (once per change), the undo stack and the
// unsaved-changes flag. Every edit builds a candidate JSON, parses and samples it with the same
// validation as the CLI, and is refused whole (with the parser's message) if it is not valid.
#include <memory>
#include <optional>

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <nlohmann/json.hpp>

#include "quatviz/sampled_scene.hpp"

namespace quatviz::gui {

class SceneDocument : public QObject {
  Q_OBJECT
 public:
  using Json = nlohmann::ordered_json;

  explicit SceneDocument(QObject* parent = nullptr);

  /// Replaces the document with the scene file at `path` (not undoable). Throws InvalidInput
  /// and keeps the current document when the file is bad.
  void open(const QString& path);
  /// Replaces the document with scene JSON text; `source` names it in messages.
  void openText(const std::string& text, const QString& source, const QString& path = {});
  /// Writes the JSON to `path` atomically. Throws InvalidInput and keeps the session.
  void save(const QString& path);

  const Scene& scene() const { return sampled_->scene(); }
  /// The scene sampled: what every view, readout and export reads. Replaced (never changed) on
  /// every change of the scene, so a view may keep the one it drew.
  const std::shared_ptr<const SampledScene>& sampled() const { return sampled_; }
  const Json& json() const { return json_; }
  /// The text save() writes.
  std::string text() const;
  /// Where the document is saved (empty until it is: the default scene, a lesson).
  const QString& path() const { return path_; }
  /// Where it was read from (the lesson's file, "default scene").
  const QString& source() const { return source_; }
  bool isModified() const { return !undo_.isClean(); }
  QUndoStack* undoStack() { return &undo_; }

  /// Applies `candidate` as one undoable edit called `what`. Throws InvalidInput (the document
  /// unchanged) if the candidate is not a valid scene.
  void edit(const Json& candidate, const QString& what);

  // Edits of the keyframes and the comparison; each throws InvalidInput like edit().
  void setKeyRotation(int key, const std::string& rotation);
  /// A key moved by a drag: shown at once, not yet a step of undo. Throws InvalidInput like edit().
  void previewKeyRotation(int key, const std::string& rotation);
  /// An RBF handle moved to `to` by a drag, shown at once like a key drag. Throws InvalidInput like edit().
  void previewRbfHandle(int handle, const Vector3<double>& to);
  /// The stereographic pole moved by a drag (S^3 turned in 4D), shown at once like a key drag.
  void previewPole(const std::string& rotation);
  /// The previews since the last commit become one undoable edit called `what`.
  void commitPreview(const QString& what);
  void setKeyTime(int key, double time);
  void insertKey(int at, const std::string& rotation, double time);
  void duplicateKey(int key);
  void removeKey(int key);
  void moveKey(int key, int offset);
  void setMethodEnabled(const std::string& method, bool enabled);
  void setSteps(int steps);
  void setArc(Arc arc);
  void setProjection(const std::string& projection);
  void setPole(const std::string& rotation);

 signals:
  /// The scene changed (an edit, undo, redo or a new document).
  void changed();
  /// A new document replaced the old one (open, lesson).
  void replaced();

 private:
  friend class JsonEdit;
  /// Shows `candidate` (validated) without a step of undo, until commitPreview.
  void preview(const Json& candidate);
  /// Sets the JSON and the scene sampled from it (sampled here when not given).
  void apply(const Json& json, std::shared_ptr<const SampledScene> sampled = nullptr);
  /// The keys with explicit times (spread evenly if the file has none), for edits of times.
  Json keysWithTimes() const;

  Json json_;
  std::shared_ptr<const SampledScene> sampled_;
  QString path_, source_;
  QUndoStack undo_;
  /// The JSON before the drag in progress, if one is.
  std::optional<Json> previewBase_;
};

}  // namespace quatviz::gui
