#include "scene_document.hpp"

#include <QUndoCommand>

#include "quatviz/app/scene_writer.hpp"
#include "quatviz/atomic_file.hpp"

namespace quatviz::gui {

/// One step of undo: the scene before and after, each with its samples (undo samples nothing).
class SceneChange : public QUndoCommand {
 public:
  SceneChange(SceneDocument* doc, SceneDocument::State before, SceneDocument::State after, const QString& what)
      : QUndoCommand(what), doc_(doc), before_(std::move(before)), after_(std::move(after)) {}
  void undo() override { doc_->show(before_); }
  void redo() override { doc_->show(after_); }

 private:
  SceneDocument* doc_;
  SceneDocument::State before_, after_;
};

namespace {
SceneDocument::State stateOf(Scene scene) {
  auto sampled = app::sampleForFigures(scene);
  return {std::move(scene), std::move(sampled)};
}
}  // namespace

SceneDocument::SceneDocument(QObject* parent) : QObject(parent), state_(stateOf(defaultScene())), source_("default scene") {
  // Each step keeps two sampled scenes; a long session keeps the last few hundred.
  undo_.setUndoLimit(500);
}

void SceneDocument::open(const QString& path) { openText(readSceneFile(path.toStdString()), path, path); }

void SceneDocument::openText(const std::string& text, const QString& source, const QString& path) {
  State state = stateOf(parseScene(text, source.toStdString()));  // throws: the document stays as it was
  previewBase_.reset();
  state_ = std::move(state);
  path_ = path;
  source_ = source;
  undo_.clear();
  emit replaced();
  emit changed();
}

std::string SceneDocument::text() const { return app::sceneText(state_.scene); }

void SceneDocument::save(const QString& path) {
  writeFileAtomically(path.toStdString(), text());
  path_ = path;
  undo_.setClean();
}

void SceneDocument::show(State state) {
  state_ = std::move(state);
  emit changed();
}

SceneDocument::State SceneDocument::candidate(const app::SceneEdit& edit) const { return stateOf(app::edited(state_.scene, edit)); }

void SceneDocument::apply(const app::SceneEdit& edit) {
  State after = candidate(edit);
  // Pushing shows the new state (QUndoStack::push redoes the step).
  undo_.push(new SceneChange(this, state_, std::move(after), QString::fromStdString(app::describe(edit))));
}

void SceneDocument::preview(const app::SceneEdit& edit) {
  State after = candidate(edit);
  if (!previewBase_) previewBase_ = state_;
  show(std::move(after));
}

void SceneDocument::commitPreview(const QString& what) {
  if (!previewBase_) return;
  State before = std::move(*previewBase_);
  previewBase_.reset();
  if (before.sampled == state_.sampled) return;
  undo_.push(new SceneChange(this, std::move(before), state_, what));
}

}  // namespace quatviz::gui
