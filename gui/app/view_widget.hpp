#pragma once
// One view of the scene in the window: exactly the viz builders' renderers, drawn by VTK into a
// native window of its own (QVTKOpenGLStereoWidget: a QVTKOpenGLWindow in a window container),
// so that a frame goes straight to the screen instead of through Qt's compositing of the whole
// window, which costs more than the frame itself in software rendering. The 3D views can be
// turned and zoomed with the mouse; the camera the student chose is kept while the scene and the
// time change, until Reset camera.
#include <QPointF>
#include <QTimer>
#include <optional>
#include <QVTKOpenGLStereoWidget.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <utility>

#include "drag_gestures.hpp"
#include "quatviz/sampled_scene.hpp"
#include "quatviz/viz/figure.hpp"
#include "quatviz/viz/views.hpp"
#include "quatviz/viz/vtk_figure.hpp"

class vtkCamera;
class QKeyEvent;
class QMouseEvent;
class vtkGenericOpenGLRenderWindow;

namespace quatviz::gui {

class ViewWidget : public QVTKOpenGLStereoWidget {
  Q_OBJECT
 public:
  ViewWidget(ViewKind view, QWidget* parent = nullptr);
  ~ViewWidget() override;
  ViewKind view() const { return view_; }
  /// Shows another view of the scene in this widget (the main view follows the lesson).
  void setView(ViewKind view);

  /// Shows `scene` at time `t`. A view the scene cannot show (the curve view of a scene without a
  /// curve) shows why instead. A hidden view waits until it is shown.
  void show(std::shared_ptr<const SampledScene> scene, double t, const viz::Theme& theme);
  /// Back to the view's own framing, now.
  void resetCamera();
  /// Back to the view's own framing the next time the view is drawn.
  void forgetCamera() { userCamera_ = dragHoldsCamera_ = false; }
  /// Set by a drag around the signals it sends: the scenes its edits make are shown through the
  /// camera it was grabbed with (a scene changed otherwise is framed afresh).
  void setShowingDrag(bool showing) { showingDrag_ = showing; }
  /// The page last laid out (where its glyphs and texts are, in device pixels).
  const viz::FigureLayout& layout() const { return figureView_.layout(); }
  /// The camera the 3D content is seen through.
  viz::CameraSpec camera() const;
  /// The figure last shown.
  const viz::Figure& figure() const { return figure_; }
  /// What the view builds its figure with now: the time, theme, highlight and its page's shape
  /// and text sizes (a scene must be shown).
  viz::ViewOptions figureOptions() const;
  /// The view is on the screen and its last frame shows what it shows now (the scene, the time,
  /// the camera), laid out for its present size. What waits on the view (a test, a benchmark)
  /// waits for this, or for `isResting`, rather than for a time.
  bool isDrawn() const;
  /// Drawn (`isDrawn`), its smooth (anti-aliased) frame too, and nothing more to draw until
  /// something changes.
  bool isResting() const;
  /// Whether the view can be seen: false while its dock is behind another tab, where Qt keeps it
  /// visible, only off the screen. A view off the screen draws nothing; it is brought up to date
  /// when it is back.
  bool isOnScreen() const { return isVisible() && onScreen_; }
  void setOnScreen(bool onScreen);
  /// Draws `method` forward and the others faded (empty: all alike).
  void setHighlight(const std::string& method);
  /// The window's teaching view (its centre): its caption, the lesson's point, is kept whole
  /// however small the view.
  void setTeaching(bool teaching) { teaching_ = teaching; }
  /// The method's sample nearest `at` (widget coordinates) within a few points, if any.
  struct SampleAt {
    QString method;
    double t = 0;
  };
  std::optional<SampleAt> sampleAt(const QPointF& at) const;
  /// The method whose legend entry is under `at`, if any.
  std::optional<QString> legendAt(const QPointF& at) const;

 signals:
  /// VTK has drawn a frame of the view.
  void frameDrawn();
  /// Ctrl+drag on the body view (Shoemake's arcball): the rotation from where the drag started, in
  /// world axes, at every step of the drag; `finished` on the last.
  void arcballDragged(const quatviz::Quaternion<double>& rotation, bool finished);
  /// A key's circle dragged on the S^3 view: where the key is now, at every step of the drag.
  void keyDragged(int key, const quatviz::Quaternion<double>& rotation, bool finished);
  /// A handle dragged on the rbf view: where it is moved to now, at every step of the drag.
  void handleDragged(int handle, const quatviz::Vector3<double>& to, bool finished);
  /// The pointer rests on an RBF handle.
  void handleHovered(int handle, const QPoint& global);
  /// Shift+drag on the S^3 view: the pole (and so the whole picture) turned in 4D.
  void poleDragged(const quatviz::Quaternion<double>& pole, bool finished);
  /// A click on a sample of a method's path: the method's name and the sample's time.
  void samplePicked(const QString& method, double t);
  /// The pointer rests over a sample (at `global`, screen coordinates); left when it is over none.
  void sampleHovered(const QString& method, double t, const QPoint& global);
  void sampleLeft();
  /// The pointer rests on a key's circle (one the student can drag).
  void keyHovered(int key, const QPoint& global);
  /// A click in a chart whose x axis is time: the time there.
  void timePicked(double t);
  /// A click on a method's legend entry.
  void legendClicked(const QString& method);
  /// The point dragged to cannot be mapped back (the Hopf view).
  void keyDragRefused(const QString& reason);
  /// v dragged on the rotate view: the point of its unit sphere under the pointer, at every step.
  void vectorDragged(const quatviz::Vector3<double>& v, bool finished);

 protected:
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;
  /// Ctrl+drag on the body view, taken from the embedded window before VTK's camera sees it.
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  /// Updates the pipeline for the scene, time and size, and draws it unless a paint will.
  void rebuild(bool render = true);
  /// How the page is laid out: the camera kept or framed afresh, the window's text sizes.
  viz::ViewLayoutOptions pageOptions() const;
  /// Lays the labels out again through the camera the student is turning.
  void followCamera();

  ViewKind view_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  /// The 3D views' pipeline, updated in place; the plots' renderers are rebuilt.
  viz::FigureView figureView_;
  viz::FigureRenderers renderers_;
  /// Set when the scene or time changed while the view was hidden (a tab behind another).
  bool stale_ = false;
  /// Cleared while the view's dock is behind another tab (setOnScreen).
  bool onScreen_ = true;
  /// Anti-aliasing (FXAA) costs as much as the frame in software rendering: frames drawn while
  /// the scene or the time is changing go without, and the view is drawn smooth once, when it
  /// has rested for a moment; then nothing is drawn until something changes.
  QTimer smooth_;
  /// The drag in progress (a key, a handle, the pole, the arcball), if one is.
  std::unique_ptr<DragGesture> drag_;
  /// The drag a press begins, if it begins one (a gesture refused is said by keyDragRefused).
  std::unique_ptr<DragGesture> startDrag(const QMouseEvent& mouse);
  /// An arrow key turns the selected key by a degree about the camera's axes.
  void nudgeKey(const QKeyEvent& key);
  /// The glyph under `at` (widget coordinates) that marks a key (S^3 view) or a handle (rbf view).
  const viz::PageGlyph* draggableAt(const QPointF& at) const;
  /// Where the button went down, to tell a click from a drag.
  std::optional<QPointF> clickAt_;
  /// Emits legendClicked or samplePicked for what is under `at`, if anything.
  void pick(const QPointF& at);
  /// Emits sampleHovered or sampleLeft for the pointer at `at`.
  void hover(const QPointF& at);
  std::string highlight_;
  bool hovering_ = false;
  viz::Figure figure_;
  /// The smoothing frame was due while the view was hidden: drawn when it shows again.
  bool smoothingDue_ = false;
  /// Pipelines built (`rebuild`) and the one the last frame drew, at what size, smooth or not.
  unsigned builds_ = 0, drawnBuild_ = 0;
  int drawnSize_[2] = {0, 0};
  bool drawnSmooth_ = false;
  /// The pipeline's size for the widget's size: device pixels, at least 64 a side.
  std::pair<int, int> pipelineSize() const;
  /// VTK observers that call back into this widget, removed with it.
  vtkSmartPointer<vtkObject> style_;
  unsigned long movedTag_ = 0, drawnTag_ = 0, turningTag_ = 0;
  /// The camera's modification time when the labels were last laid out.
  vtkMTimeType cameraStamp_ = 0;
  /// The student turned, zoomed or moved the camera: it is kept until Reset camera.
  bool userCamera_ = false;
  /// A drag (a key, the pole) holds the camera it began with until the scene changes otherwise.
  bool dragHoldsCamera_ = false, showingDrag_ = false;
  bool teaching_ = false;
  /// The caption last shown before a drag (held while the drag's edits are shown).
  struct HeldCaption {
    std::string caption;
    std::vector<app::StatedNumber> numbers;
  };
  std::optional<HeldCaption> heldCaption_;
  std::shared_ptr<const SampledScene> scene_;
  double time_ = 0;
  viz::Theme theme_ = viz::Theme::light();
};

}  // namespace quatviz::gui
