// The quaternion explorer: q dragged on S³ or by its w, x, y, z sliders, v dragged, and the point, the turned v and the body moving together, against core. Runs under Xvfb with the xcb platform.
#include <optional>
#include <QDockWidget>
#include <QSlider>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>
#include <QWindow>

#include <cmath>

#include "app/explorer_panel.hpp"
#include "app/main_window.hpp"
#include "app/vector_drag.hpp"
#include "quatviz/conversions.hpp"
#include "quatviz/projection.hpp"
#include "quatviz/shape.hpp"
#include "window_support.hpp"

using namespace quatviz;
using namespace quatviz::gui_test;

namespace {

/// The largest distance between the aircraft the figure draws (its hull and its marks, the
/// figure's two meshes of 24 vertices, in the order aircraftVertices gives) and the standard
/// aircraft turned by `m`, both taken from their first vertex and the figure's at the figure's
/// scale: zero when the body is turned by m exactly.
double bodyTurnError(const viz::Figure& f, const Matrix3<double>& m) {
  const Eigen::Matrix<double, 3, Eigen::Dynamic> body = aircraftVertices({});
  std::vector<Vector3<double>> drawn;
  int parts = 0;
  for (const auto& mesh : f.meshes) {
    if (mesh.vertices.size() != 24) continue;
    drawn.insert(drawn.end(), mesh.vertices.begin(), mesh.vertices.end());
    ++parts;
  }
  if (parts != 2 || long(drawn.size()) != body.cols()) return 1e300;
  const double scale = (drawn[6] - drawn[0]).norm() / (body.col(6) - body.col(0)).norm();
  double worst = 0;
  for (std::size_t i = 1; i < drawn.size(); ++i) {
    const Vector3<double> expected = m * (body.col(long(i)) - body.col(0)) * scale;
    worst = std::max(worst, (drawn[i] - drawn[0] - expected).norm());
  }
  return worst;
}

const viz::Label* labelOf(const viz::Figure& f, const std::string& text) {
  for (const auto& l : f.labels) {
    if (l.text == text) return &l;
  }
  return nullptr;
}

/// The point of the unit sphere under the widget point `at` of a view: the ray through it along
/// the camera's line of sight (a parallel projection), the hit nearer the camera, or where it
/// misses, the nearest point of the outline.
Vector3<double> sphereUnder(const viz::CameraSpec& camera, const viz::Rect& plot, const QPointF& at, double ratio) {
  const Vector3<double> back = camera.direction.normalized();
  const Vector3<double> right = camera.viewUp.cross(back).normalized(), up = back.cross(right);
  const double scale = 2 * camera.halfHeight / plot.height;  // world units a pixel
  const Vector3<double> onPlane = camera.focalPoint + right * ((at.x() * ratio - plot.x - plot.width / 2) * scale) +
                                  up * ((plot.y + plot.height / 2 - at.y() * ratio) * scale);
  // The centre is the origin: the point of the line nearest it, and how far it is.
  const Vector3<double> nearest = onPlane - onPlane.dot(back) * back;
  const double d2 = nearest.squaredNorm();
  if (d2 > 1) return nearest / std::sqrt(d2);
  return nearest + back * std::sqrt(1 - d2);
}

/// Where v is drawn on the rotate view (in widget points), with the view's camera, plot and
/// device pixel ratio at that moment; nothing when no glyph marks v.
struct GrabbedV {
  QPoint at;
  viz::CameraSpec camera;
  viz::Rect plot;
  double ratio = 1;
};

std::optional<GrabbedV> grabV(const gui::ViewWidget& view, const Vector3<double>& v) {
  for (const auto& g : view.layout().glyphs) {
    if ((g.anchor - v.normalized()).norm() < 1e-12) {
      const double ratio = view.devicePixelRatioF();
      return GrabbedV{QPoint(int(std::lround(g.x / ratio)), int(std::lround(g.y / ratio))), view.camera(), view.layout().plot, ratio};
    }
  }
  return std::nullopt;
}

}  // namespace

class ExplorerTest : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    window_ = shownWindow();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(window_->openScene(lesson("quaternion")));
    QCOMPARE(window_->mainView(), ViewKind::Rotate);
    window_->keyTable()->setCurrentCell(1, 0);
    panel_ = window_->findChild<gui::ExplorerPanel*>();
    QVERIFY(panel_);
    QVERIFY(panel_->isVisible());
    QCOMPARE(panel_->key(), 1);
  }
  void cleanup() { closeWindow(window_); }

  void aComponentMovedKeepsQUnitAndTheOthersInProportion() {
    const Quaternion<double> q(0.5, 0.1, -0.3, 0.8);
    const Quaternion<double> moved = gui::withComponent(q.normalized(), 2, 0.6);
    QCOMPARE(moved.y(), 0.6);
    QVERIFY(std::abs(moved.norm() - 1) < 1e-15);
    QVERIFY(std::abs(moved.w() / moved.z() - q.w() / q.z()) < 1e-14 && std::abs(moved.x() / moved.z() - q.x() / q.z()) < 1e-14);
    // At a pole the other three have no proportions: they share alike, and come back to the pole.
    const Quaternion<double> fromIdentity = gui::withComponent(Quaternion<double>(), 0, 0.5);
    QVERIFY(std::abs(fromIdentity.norm() - 1) < 1e-15);
    QVERIFY(fromIdentity.x() > 0 && fromIdentity.x() == fromIdentity.y() && fromIdentity.y() == fromIdentity.z());
    QCOMPARE(gui::withComponent(fromIdentity, 0, 1).coeffs(), Quaternion<double>().coeffs());
    QCOMPARE(gui::withComponent(q.normalized(), 3, -2).z(), -1.0);
  }

  void theWSliderTurnsTheKeyAndEveryViewFollowsLive() {
    window_->findChild<QDockWidget*>("view-s3")->raise();
    gui::ViewWidget* s3 = window_->view(ViewKind::S3);
    gui::ViewWidget* rotateView = window_->view(ViewKind::Rotate);
    QVERIFY(drawn({s3, rotateView}));
    const int undoBefore = window_->document().undoStack()->count();
    const Quaternion<double> grabbed = window_->document().scene().keys[1].rotation.quaternion();
    QSlider* w = panel_->sliders()[0];
    // A drag of w through 0 to the other hemisphere, step by step.
    w->setSliderDown(true);
    for (int value : {500, 100, -350}) {
      w->setValue(value);
      const Scene& scene = window_->document().scene();
      const Quaternion<double> q = scene.keys[1].rotation.quaternion();
      QVERIFY2(std::abs(q.norm() - 1) < 1e-12, qPrintable(QString::number(q.norm() - 1)));
      QVERIFY(std::abs(q.w() - value / 1000.0) < 1e-12);
      // x, y, z keep the proportions they had when w was grabbed.
      QVERIFY((q.v().normalized() - grabbed.v().normalized()).norm() < 1e-12);
      QVERIFY(drawn({s3, rotateView}));
      // S³: the key's point is core's projection of q (the view marks the key as given, and -q
      // too where the path takes the key's other sign).
      const Vector3<double> point = project(std::vector<Quaternion<double>>{q}, scene.projection).points[0];
      double nearest = 1e300;
      for (const auto& g : s3->figure().glyphs) {
        if (g.key == 1) nearest = std::min(nearest, (g.position - point).norm());
      }
      QVERIFY2(nearest < 1e-9, qPrintable(QString::number(nearest)));
      // The rotate view: q v q⁻¹ where core turns v, and the aircraft turned by q.
      const viz::Figure& f = rotateView->figure();
      const viz::Label* turned = labelOf(f, "q₁ v q₁⁻¹");
      QVERIFY(turned);
      QVERIFY((turned->position - rotate(q, Vector3<double>(scene.vector.normalized()))).norm() < 1e-9);
      QVERIFY2(bodyTurnError(f, matrixFromQuaternion(q)) < 1e-9, qPrintable(QString::number(bodyTurnError(f, matrixFromQuaternion(q)))));
      // The explorer reads the same q.
      QCOMPARE(panel_->sliders()[1]->value(), int(std::lround(q.x() * gui::ExplorerPanel::kComponentSteps)));
    }
    w->setSliderDown(false);
    QCOMPARE(window_->document().undoStack()->count(), undoBefore + 1);
    window_->document().undoStack()->undo();
    QVERIFY((window_->document().scene().keys[1].rotation.quaternion().coeffs() - grabbed.coeffs()).norm() < 1e-15);
  }

  void draggingVMovesItOnTheSphereUnderThePointer() {
    gui::ViewWidget* rotateView = window_->view(ViewKind::Rotate);
    QVERIFY(drawn({rotateView}));
    const Vector3<double> before = window_->document().scene().vector;
    const auto grab = grabV(*rotateView, before);
    QVERIFY(grab);
    const auto& [start, camera, plot, ratio] = *grab;
    // Toward the middle of the sphere: the front of the sphere is under the pointer.
    const auto centre = viz::ScreenProjection(camera, plot)(Vector3<double>::Zero());
    const QPoint end(int(std::lround(0.6 * start.x() + 0.4 * centre.x / ratio)), int(std::lround(0.6 * start.y() + 0.4 * centre.y / ratio)));
    const int undoBefore = window_->document().undoStack()->count();
    QWindow* surface = rotateView->embeddedOpenGLWindow();
    QTest::mousePress(surface, Qt::LeftButton, Qt::NoModifier, start);
    QTest::mouseMove(surface, (start + end) / 2);
    // Live: v has moved before the button is released.
    QVERIFY((window_->document().scene().vector - before).norm() > 1e-3);
    QTest::mouseMove(surface, end);
    QTest::mouseRelease(surface, Qt::LeftButton, Qt::NoModifier, end);
    const Vector3<double> expected = sphereUnder(camera, plot, end, ratio);
    const Vector3<double> moved = window_->document().scene().vector;
    QVERIFY2((moved - expected).norm() < 1e-9, qPrintable(QString::number((moved - expected).norm())));
    QVERIFY(expected.dot(camera.direction) > 0.1);  // on the side toward the viewer
    // The pure geometry the drag uses agrees.
    QVERIFY((gui::spherePointUnder(gui::pointerRay(camera, plot, end.x() * ratio, end.y() * ratio)) - expected).norm() < 1e-12);
    // The camera held still, and the drag is one step of undo.
    QVERIFY((rotateView->camera().direction - camera.direction).norm() < 1e-12 && std::abs(rotateView->camera().halfHeight - camera.halfHeight) < 1e-12);
    QCOMPARE(window_->document().undoStack()->count(), undoBefore + 1);
    window_->document().undoStack()->undo();
    QCOMPARE(window_->document().scene().vector, before);
  }

  void vDraggedPastTheEdgeGoesToTheOutline() {
    gui::ViewWidget* rotateView = window_->view(ViewKind::Rotate);
    QVERIFY(drawn({rotateView}));
    const Vector3<double> before = window_->document().scene().vector;
    const auto grab = grabV(*rotateView, before);
    QVERIFY(grab);
    const auto& [start, camera, plot, ratio] = *grab;
    // Straight up, past the top of the sphere's outline.
    const auto centre = viz::ScreenProjection(camera, plot)(Vector3<double>::Zero());
    const double radius = plot.height / (2 * camera.halfHeight) / ratio;
    const QPoint end(int(std::lround(centre.x / ratio)), int(std::lround(centre.y / ratio - 1.3 * radius)));
    QWindow* surface = rotateView->embeddedOpenGLWindow();
    QTest::mousePress(surface, Qt::LeftButton, Qt::NoModifier, start);
    QTest::mouseMove(surface, end);
    QTest::mouseRelease(surface, Qt::LeftButton, Qt::NoModifier, end);
    const Vector3<double> moved = window_->document().scene().vector;
    QVERIFY((moved - sphereUnder(camera, plot, end, ratio)).norm() < 1e-9);
    QVERIFY(std::abs(moved.dot(camera.direction.normalized())) < 1e-9);
    QVERIFY(moved.dot(camera.viewUp) > 0.9);
  }

  void aDragAwayFromVStillTurnsTheView() {
    gui::ViewWidget* rotateView = window_->view(ViewKind::Rotate);
    QVERIFY(drawn({rotateView}));
    const Vector3<double> before = window_->document().scene().vector;
    const viz::CameraSpec camera = rotateView->camera();
    const viz::Rect plot = rotateView->layout().plot;
    const double ratio = rotateView->devicePixelRatioF();
    // Low in the plot area, left of the sphere: nothing to grab there.
    const QPoint start(int(std::lround((plot.x + 0.05 * plot.width) / ratio)), int(std::lround((plot.y + 0.9 * plot.height) / ratio)));
    QWindow* surface = rotateView->embeddedOpenGLWindow();
    QTest::mousePress(surface, Qt::LeftButton, Qt::NoModifier, start);
    for (int dx = 10; dx <= 60; dx += 10) QTest::mouseMove(surface, start + QPoint(dx, 0));
    QTest::mouseRelease(surface, Qt::LeftButton, Qt::NoModifier, start + QPoint(60, 0));
    QCOMPARE(window_->document().scene().vector, before);
    QVERIFY((rotateView->camera().direction - camera.direction).norm() > 1e-3);
  }

  void theWheelLeavesAnUnfocusedSliderAlone() {
    QSlider* x = panel_->sliders()[1];
    QVERIFY(x->focusPolicy() == Qt::StrongFocus);
    window_->activateWindow();
    window_->keyTable()->setFocus();
    QVERIFY(!x->hasFocus());
    const int value = x->value(), undoBefore = window_->document().undoStack()->count();
    const std::string text = window_->document().scene().keys[1].text;
    auto wheel = [&] {
      const QPointF at(x->width() / 2.0, x->height() / 2.0);
      QWheelEvent event(at, QPointF(x->mapToGlobal(at.toPoint())), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
      QApplication::sendEvent(x, &event);
    };
    wheel();
    QCOMPARE(x->value(), value);
    QCOMPARE(window_->document().undoStack()->count(), undoBefore);
    QCOMPARE(window_->document().scene().keys[1].text, text);
    // Chosen (focused), the same wheel moves it: the event reached the slider.
    QApplication::setActiveWindow(window_.get());
    x->setFocus();
    QVERIFY(QTest::qWaitFor([&] { return x->hasFocus(); }, 2000));
    wheel();
    QVERIFY(x->value() != value);
    QCOMPARE(window_->document().undoStack()->count(), undoBefore + 1);
  }

 private:
  std::unique_ptr<gui::MainWindow> window_;
  gui::ExplorerPanel* panel_ = nullptr;
};

QUATVIZ_GUI_TEST(ExplorerTest)

#include "explorer_test.moc"
