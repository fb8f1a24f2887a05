// The window, driven as a student would drive it, checked against core's numbers. Runs under
// Xvfb with the xcb platform.
#include <nlohmann/json.hpp>

#include "../support/degenerate_keys.hpp"
#include <QAction>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStyleOptionButton>
#include <QWheelEvent>
#include <QComboBox>
#include <QApplication>
#include <QDir>
#include <QMenu>
#include <QDockWidget>
#include <QMenuBar>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <QSlider>
#include <QStatusBar>
#include <QStyle>
#include <QStyledItemDelegate>
#include <QStyleOptionSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QWindow>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkImageDifference.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/animation_dialog.hpp"
#include "app/application.hpp"
#include "app/main_window.hpp"
#include "window_support.hpp"
#include "quatviz/metrics.hpp"
#include "quatviz/rotation_set.hpp"
#include "quatviz/viz/plots.hpp"
#include "quatviz/viz/render.hpp"

using namespace quatviz;
using namespace quatviz::gui_test;

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    window_ = shownWindow();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() { closeWindow(window_); }

  void opensALessonWithItsNameInTheTitle() {
    QVERIFY(window_->openScene(lesson("gimbal-lock")));
    // A lesson is a template: named as one, and never written by Save.
    QCOMPARE(window_->windowTitle(), QString("quatviz - Fixed angles and gimbal lock (lesson)[*]"));
    QVERIFY(window_->document().path().isEmpty());
    QVERIFY(!window_->isWindowModified());
    QCOMPARE(window_->keyTable()->rowCount(), 2);
  }

  void editingAKeyRedrawsThePathsAndPlotsAsCoreComputesThem() {
    QVERIFY(window_->openScene(lesson("default")));
    // Column 3 is axis-angle: a bare list of numbers is read in that column's form.
    QVERIFY(window_->editKeyCell(1, 3, "0,0,1,90"));
    QVERIFY(window_->isWindowModified());
    QCOMPARE(window_->document().scene().keys[1].text, std::string("axis-angle:0,0,1,90"));
    // Independently: the same scene from its file with the key changed.
    Scene expected = loadScene(lesson("default").toStdString());
    expected.keys[1] = window_->document().scene().keys[1];
    expected.keys[1].rotation = parseRotation("axis-angle:0,0,1,90").key;
    const Method slerp = Method::parse("slerp");
    std::vector<Quaternion<double>> q;
    for (const auto& s : sampleScene(expected, slerp)) q.push_back(s.q);
    const ProjectedPath<double> projected = project(q, expected.projection);
    const viz::Figure& s3 = window_->view(ViewKind::S3)->figure();
    const auto drawn = drawnSamples(s3, slerp);
    QCOMPARE(drawn.size(), projected.points.size());
    for (std::size_t i = 0; i < drawn.size(); ++i) {
      QVERIFY((drawn[i] - projected.points[i]).norm() < 1e-14);
      // On a drawn line: slerp's own, or the band of the paths it shares.
      QVERIFY(distanceToLines(s3, drawn[i]) < 1e-9);
    }
    // The plots: slerp now turns at 90 deg per unit time.
    viz::ViewOptions options = viz::ViewOptions::of(window_->document().scene(), 1);
    const auto charts = viz::buildCharts(*window_->document().sampled(), options);
    const auto speed = std::find_if(charts.begin(), charts.end(), [](const viz::Chart& c) { return c.title.rfind("Angular speed", 0) == 0; });
    QVERIFY(speed != charts.end());
    const auto slerpSeries = std::find_if(speed->series.begin(), speed->series.end(), [](const viz::Series& s) { return s.name == "slerp"; });
    QVERIFY(slerpSeries != speed->series.end() && !slerpSeries->y.empty());
    for (double v : slerpSeries->y) QVERIFY(std::abs(v - 90) < 1e-9);
  }

  void anInvalidEntryIsRefusedWithItsReasonAndChangesNothing() {
    QVERIFY(window_->openScene(lesson("default")));
    const std::string before = window_->document().text();
    QVERIFY(!window_->editKeyCell(0, 2, "1,2,x,0"));
    QVERIFY(window_->lastError().contains("'x' is not a number"));
    QVERIFY(!window_->editKeyCell(1, 0, "-3"));  // before key 0
    QVERIFY(window_->lastError().contains("must be greater than the time of the key before it"));
    QVERIFY(!window_->editKeyCell(0, 6, "1,0,0,0,1,0,0,0,2"));  // not a rotation
    QCOMPARE(window_->document().text(), before);
    QVERIFY(!window_->isWindowModified());
  }

  void scrubbingTheTimeTurnsTheBody() {
    QVERIFY(window_->openScene(lesson("matrix-collapse")));
    for (double t : {0.0, 0.25, 0.5}) {
      window_->setTime(t);
      const viz::Figure& body = window_->view(ViewKind::Body)->figure();
      const int matrix = int(std::find(body.methods.begin(), body.methods.end(), "matrix") - body.methods.begin());
      // The body "now" is the raw matrix M(t) applied to the model, at the place the view shows it.
      const auto sample = sampleSceneAt(window_->document().scene(), Method::parse("matrix"), {t})[0];
      const auto now = std::find_if(body.samples.begin(), body.samples.end(),
                                    [&](const viz::PickableSample& p) { return p.method == matrix && std::abs(p.t - t) < 1e-12; });
      QVERIFY(now != body.samples.end());
      const viz::Point nose = now->position + *sample.matrix * viz::Point(-0.9, -0.13, -0.13);
      const viz::Point tail = now->position + *sample.matrix * viz::Point(0.8, -0.13, -0.13);
      QVERIFY(std::any_of(body.meshes.begin(), body.meshes.end(), [&](const viz::Mesh& m) {
        return m.method == matrix && m.vertices.size() > 1 && (m.vertices[0] - nose).norm() < 1e-12 && (m.vertices[1] - tail).norm() < 1e-12;
      }));
    }
  }

  void ctrlDragOnTheBodyTurnsTheSelectedKeyByTheArcball() {
    QVERIFY(window_->openScene(lesson("default")));
    window_->keyTable()->setCurrentCell(1, 0);
    const Quaternion<double> before = window_->document().scene().keys[1].rotation.quaternion();
    window_->findChild<QDockWidget*>("view-body")->raise();
    gui::ViewWidget* body = window_->view(ViewKind::Body);
    // The view is made on demand: the docks settle to their size before it is dragged on.
    QVERIFY(drawn({body}));
    const QPoint centre(body->width() / 2, body->height() / 2);
    const int half = std::min(body->width(), body->height()) / 4;  // half the ball's radius
    // The view draws into a native window of its own: the mouse events go there.
    QWindow* surface = body->embeddedOpenGLWindow();
    QTest::mousePress(surface, Qt::LeftButton, Qt::ControlModifier, centre);
    QTest::mouseMove(surface, centre + QPoint(half, 0));
    QTest::mouseRelease(surface, Qt::LeftButton, Qt::ControlModifier, centre + QPoint(half, 0));
    const Quaternion<double> after = window_->document().scene().keys[1].rotation.quaternion();
    // Half the radius from the centre is a 30 degree arc: the key turns by 60 degrees.
    QVERIFY2(std::abs(rotationDistance(before, after).degrees() - 60) < 1.0,
             qPrintable(QString::number(rotationDistance(before, after).degrees())));
    window_->document().undoStack()->undo();
    QVERIFY(rotationDistance(before, window_->document().scene().keys[1].rotation.quaternion()).degrees() < 1e-6);
  }

  void draggingAKeyOnS3MovesItThroughTheInverseProjectionLive_data() {
    QTest::addColumn<QString>("projection");
    // The Hopf view maps the pointer through the sphere it draws: ViewTest's
    // aKeyDraggedInTheHopfViewStaysUnderThePointer.
    for (const char* p : {"stereographic", "log-ball", "hemisphere"}) QTest::newRow(p) << p;
  }

  void draggingAKeyOnS3MovesItThroughTheInverseProjectionLive() {
    QFETCH(QString, projection);
    QVERIFY(window_->openScene(lesson("lerp-vs-slerp")));
    window_->document().apply(app::SetProjection{projectionNames().parse(projection.toStdString())});
    const std::string given = window_->document().scene().keys[1].text;
    window_->findChild<QDockWidget*>("view-s3")->raise();
    gui::ViewWidget* s3 = window_->view(ViewKind::S3);
    QVERIFY(drawn({s3}));
    QCOMPARE(s3->view(), ViewKind::S3);
    const viz::PageGlyph* key = nullptr;
    for (const auto& g : s3->layout().glyphs) {
      if (g.key == 1) key = &g;
    }
    QVERIFY(key);
    const double ratio = s3->devicePixelRatioF();
    const QPoint start(int(std::lround(key->x / ratio)), int(std::lround(key->y / ratio)));
    const viz::PageGlyph grabbed = *key;
    const viz::CameraSpec camera = s3->camera();
    const viz::Rect plot = s3->layout().plot;
    const int undoBefore = window_->document().undoStack()->count();
    // Each move of the drag is a typed edit of the scene: no scene text is read.
    const std::size_t parsedBefore = scenesParsed();
    QWindow* surface = s3->embeddedOpenGLWindow();
    QTest::mousePress(surface, Qt::LeftButton, Qt::NoModifier, start);
    QTest::mouseMove(surface, start + QPoint(20, -10));
    // Live: the key has moved before the button is released.
    const std::string during = window_->document().scene().keys[1].text;
    QTest::mouseMove(surface, start + QPoint(40, -25));
    QTest::mouseRelease(surface, Qt::LeftButton, Qt::NoModifier, start + QPoint(40, -25));
    QVERIFY(during != given);
    QCOMPARE(scenesParsed(), parsedBefore);
    // Where the key must be: the grabbed point moved in the screen plane, mapped back to S^3.
    const double pixelsPerUnit = plot.height / (2 * camera.halfHeight);
    const Vector3<double> right = camera.viewUp.cross(camera.direction).normalized();
    const Vector3<double> up = camera.direction.cross(right).normalized();
    const Vector3<double> point = grabbed.anchor + right * (40 * ratio / pixelsPerUnit) + up * (25 * ratio / pixelsPerUnit);
    const Quaternion<double> expected = inverseProject(point, window_->document().scene().projection);
    const Quaternion<double> moved = window_->document().scene().keys[1].rotation.quaternion();
    QVERIFY2(std::min((moved - expected).norm(), (moved + expected).norm()) < 1e-9, qPrintable(QString::fromStdString(window_->document().scene().keys[1].text)));
    // The camera did not move, and the whole drag is one step of undo.
    const viz::CameraSpec after = s3->camera();
    QVERIFY((after.direction - camera.direction).norm() < 1e-12 && std::abs(after.halfHeight - camera.halfHeight) < 1e-12);
    QCOMPARE(window_->document().undoStack()->count(), undoBefore + 1);
    window_->document().undoStack()->undo();
    QCOMPARE(window_->document().scene().keys[1].text, given);
  }

  void draggingAnRbfHandleMovesItLiveAndEveryKernelFollows() {
    QVERIFY(window_->openScene(lesson("rbf-editing")));
    gui::ViewWidget* rbf = window_->view(ViewKind::Rbf);
    QVERIFY(drawn({rbf}));
    QCOMPARE(rbf->view(), ViewKind::Rbf);
    const viz::PageGlyph* handle = nullptr;
    for (const auto& g : rbf->layout().glyphs) {
      if (!handle && g.handle == 1) handle = &g;
    }
    QVERIFY(handle);
    const Vector3<double> before = window_->document().scene().rbf->to[1];
    const double ratio = rbf->devicePixelRatioF();
    const QPoint start(int(std::lround(handle->x / ratio)), int(std::lround(handle->y / ratio)));
    const viz::CameraSpec camera = rbf->camera();
    const viz::Rect plot = rbf->layout().plot;
    const int undoBefore = window_->document().undoStack()->count();
    QWindow* surface = rbf->embeddedOpenGLWindow();
    QTest::mousePress(surface, Qt::LeftButton, Qt::NoModifier, start);
    QTest::mouseMove(surface, start + QPoint(10, 15));
    // Live: the handle and the deformations have moved before the button is released.
    QVERIFY((window_->document().scene().rbf->to[1] - before).norm() > 1e-3);
    QTest::mouseMove(surface, start + QPoint(30, 20));
    QTest::mouseRelease(surface, Qt::LeftButton, Qt::NoModifier, start + QPoint(30, 20));
    // In the screen plane: 30 points right and 20 down, at the scale the handle was grabbed at.
    const double pixelsPerUnit = plot.height / (2 * camera.halfHeight);
    const Vector3<double> right = camera.viewUp.cross(camera.direction).normalized();
    const Vector3<double> up = camera.direction.cross(right).normalized();
    const Vector3<double> expected = before + right * (30 * ratio / pixelsPerUnit) - up * (20 * ratio / pixelsPerUnit);
    const auto& edit = *window_->document().scene().rbf;
    QVERIFY2((edit.to[1] - expected).norm() < 1e-6, qPrintable(QString::fromStdString(window_->document().text())));
    for (const auto& deformation : window_->document().sampled()->rbfDeformations()) QVERIFY((deformation.apply(edit.at[1]) - edit.to[1]).norm() < 1e-10);
    // The camera stayed, the drag is one step of undo, and undo puts the handle back.
    QVERIFY((rbf->camera().direction - camera.direction).norm() < 1e-12);
    QCOMPARE(window_->document().undoStack()->count(), undoBefore + 1);
    window_->document().undoStack()->undo();
    QVERIFY((window_->document().scene().rbf->to[1] - before).norm() < 1e-12);
  }

  void shiftDragOnS3TurnsTheWholePictureIn4D() {
    QVERIFY(window_->openScene(lesson("default")));
    gui::ViewWidget* s3 = window_->view(ViewKind::S3);
    QVERIFY(drawn({s3}));
    const Quaternion<double> pole = window_->document().scene().projection.pole;
    const QPoint centre(s3->width() / 2, s3->height() / 2 + 40);
    QWindow* surface = s3->embeddedOpenGLWindow();
    QTest::mousePress(surface, Qt::LeftButton, Qt::ShiftModifier, centre);
    QTest::mouseMove(surface, centre + QPoint(60, 0));
    QTest::mouseRelease(surface, Qt::LeftButton, Qt::ShiftModifier, centre + QPoint(60, 0));
    const Quaternion<double> moved = window_->document().scene().projection.pole;
    QVERIFY(std::abs(moved.norm() - 1) < 1e-12);
    // A drag of 60 px turns S^3 by 90 degrees per half view: the pole moved by that angle on S^3.
    const double expected = 60.0 / (std::min(s3->width(), s3->height()) / 2.0) * (M_PI / 2) / 2;
    QVERIFY2(std::abs(sphereAngle(pole, moved).radians() - expected) < 1e-9, qPrintable(QString::number(sphereAngle(pole, moved).radians())));
    // The landmark 1 went where the new pole's projection puts it.
    bool found = false;
    for (const auto& label : s3->figure().labels) {
      if (label.text == "1") found = (label.position - stereographic(Quaternion<double>(1, 0, 0, 0), moved)).norm() < 1e-12;
    }
    QVERIFY(found);
    window_->document().undoStack()->undo();
    QVERIFY((window_->document().scene().projection.pole - pole).norm() < 1e-15);
  }

  void aViewBehindATabShowsTheTimelinesTimeWhenShown() {
    QVERIFY(window_->openScene(lesson("default")));
    window_->findChild<QDockWidget*>("view-body")->raise();
    gui::ViewWidget* body = window_->view(ViewKind::Body);
    QVERIFY(drawn({body}));
    window_->findChild<QDockWidget*>("view-plots")->raise();
    window_->setTime(0.542);
    window_->findChild<QDockWidget*>("view-body")->raise();
    QVERIFY(drawn({body}));
    // The body view's "now" pose is at the timeline's time.
    const auto& samples = body->figure().samples;
    QVERIFY(std::any_of(samples.begin(), samples.end(), [](const viz::PickableSample& p) { return std::abs(p.t - 0.542) < 1e-12; }));
  }

  void clickingASampleMovesTheTimelineThereAndArrowsNudgeTheKey() {
    QVERIFY(window_->openScene(lesson("default")));
    gui::ViewWidget* s3 = window_->view(ViewKind::S3);
    QVERIFY(drawn({s3}));
    const SampledScene& sampled = *window_->document().sampled();
    // slerp's 10th sample, where the view shows it.
    const std::size_t slerp = 2, sample = 10;
    const viz::ScreenProjection project(s3->camera(), s3->layout().plot);
    const auto at = project(sampled.projected(slerp, sampled.scene().projection).points[sample]);
    const double ratio = s3->devicePixelRatioF();
    QWindow* surface = s3->embeddedOpenGLWindow();
    QTest::mouseClick(surface, Qt::LeftButton, Qt::NoModifier, QPoint(int(std::lround(at.x / ratio)), int(std::lround(at.y / ratio))));
    // The nearest sample of any method: on the shared path lerp, nlerp and matrix lie close by,
    // so the time is one of theirs near slerp's.
    QVERIFY2(std::abs(window_->time() - sampled.paths()[slerp].times[sample]) < 0.1, qPrintable(QString::number(window_->time())));
    QVERIFY(window_->statusBar()->currentMessage().contains("at t ="));

    // Right arrow: the selected key turns by 1 degree about the camera's up axis, one undo step.
    window_->keyTable()->setCurrentCell(1, 0);
    const Quaternion<double> before = window_->document().scene().keys[1].rotation.quaternion();
    const int undo = window_->document().undoStack()->count();
    QTest::keyClick(surface, Qt::Key_Right);
    const Quaternion<double> after = window_->document().scene().keys[1].rotation.quaternion();
    QVERIFY2(std::abs(rotationDistance(before, after).degrees() - 1) < 1e-9, qPrintable(QString::number(rotationDistance(before, after).degrees())));
    QTest::keyClick(surface, Qt::Key_Right, Qt::ShiftModifier);
    QVERIFY(std::abs(rotationDistance(after, window_->document().scene().keys[1].rotation.quaternion()).degrees() - 5) < 1e-9);
    QCOMPARE(window_->document().undoStack()->count(), undo + 2);
    window_->document().undoStack()->undo();
    window_->document().undoStack()->undo();
    QVERIFY(rotationDistance(before, window_->document().scene().keys[1].rotation.quaternion()).degrees() < 1e-9);
  }

  void aClickOnALegendEntryHighlightsThatMethodInEveryView() {
    QVERIFY(window_->openScene(lesson("default")));
    gui::ViewWidget* s3 = window_->view(ViewKind::S3);
    window_->findChild<QDockWidget*>("view-body")->raise();
    gui::ViewWidget* body = window_->view(ViewKind::Body);
    QVERIFY(drawn({s3, body}));
    const double ratio = s3->devicePixelRatioF();
    // Where the layout put the legend entry "nlerp".
    const auto& texts = s3->layout().texts;
    const auto entry = std::find_if(texts.begin(), texts.end(), [](const viz::PageText& t) { return t.text == "nlerp" && t.method >= 0; });
    QVERIFY(entry != texts.end());
    const QPoint at(int((entry->box.x + entry->box.width / 2) / ratio), int((entry->box.y + entry->box.height / 2) / ratio));
    QTest::mouseClick(s3->embeddedOpenGLWindow(), Qt::LeftButton, Qt::NoModifier, at);
    QCOMPARE(window_->highlight(), QString("nlerp"));
    // Every view draws nlerp forward and the others faded, as highlightMethod does it.
    for (gui::ViewWidget* view : {s3, body}) {
      const viz::Figure& f = view->figure();
      const int nlerp = int(std::find(f.methods.begin(), f.methods.end(), "nlerp") - f.methods.begin());
      // The same figure without the highlight, built as the view builds it.
      viz::Figure plain = viz::buildFigure(*window_->document().sampled(), view->view(), [&] {
        viz::ViewOptions o = view->figureOptions();
        o.highlight.clear();
        return o;
      }());
      QVERIFY2(f.lines.size() == plain.lines.size(), qPrintable(QString::fromStdString(viewName(view->view()) + ": " + (f.notes.empty() ? "" : f.notes[0]))));
      bool faded = false, wider = false;
      for (std::size_t i = 0; i < f.lines.size(); ++i) {
        if (f.lines[i].method == nlerp) wider |= f.lines[i].width > plain.lines[i].width;
        else if (f.lines[i].method >= 0) faded |= !(f.lines[i].colour == plain.lines[i].colour);
      }
      for (std::size_t i = 0; i < f.meshes.size(); ++i) {
        if (f.meshes[i].method >= 0 && f.meshes[i].method != nlerp) faded |= !(f.meshes[i].colour == plain.meshes[i].colour);
      }
      QVERIFY2(faded, qPrintable(QString::fromStdString(viewName(view->view()))));
      if (view == s3) QVERIFY(wider);
    }
    // A second click on the entry (where the highlighted figure's layout puts it) shows all alike again.
    const auto& again = s3->layout().texts;
    const auto second = std::find_if(again.begin(), again.end(), [](const viz::PageText& t) { return t.text == "nlerp" && t.method >= 0; });
    QVERIFY(second != again.end());
    QTest::mouseClick(s3->embeddedOpenGLWindow(), Qt::LeftButton, Qt::NoModifier,
                      QPoint(int((second->box.x + second->box.width / 2) / ratio), int((second->box.y + second->box.height / 2) / ratio)));
    QVERIFY(window_->highlight().isEmpty());
  }

  void aClickInAChartOverTimeMovesTheTimelineThere() {
    QVERIFY(window_->openScene(lesson("default")));
    window_->findChild<QDockWidget*>("view-plots")->raise();
    gui::ViewWidget* plots = window_->view(ViewKind::Plots);
    QVERIFY(drawn({plots}));
    QVERIFY(!plots->layout().charts.empty());
    const viz::ChartArea speed = plots->layout().charts.front();  // a copy: the click lays the page out again
    QVERIFY(speed.time.has_value());
    // Where t = 0.7 is on the angular speed chart's x axis.
    const double x = speed.data.x + (0.7 - speed.xLo) / (speed.xHi - speed.xLo) * speed.data.width;
    const double ratio = plots->devicePixelRatioF();
    QTest::mouseClick(plots->embeddedOpenGLWindow(), Qt::LeftButton, Qt::NoModifier,
                      QPoint(int(std::lround(x / ratio)), int(std::lround((speed.data.y + speed.data.height / 2) / ratio))));
    QVERIFY2(std::abs(window_->time() - 0.7) < 2.0 / speed.data.width + 1e-3, qPrintable(QString("%1, width %2, x %3..%4").arg(window_->time()).arg(speed.data.width).arg(speed.xLo).arg(speed.xHi)));
  }

  void hoveringASampleSaysWhatItIs() {
    QVERIFY(window_->openScene(lesson("lerp-vs-slerp")));
    gui::ViewWidget* main = window_->view(window_->mainView());
    QVERIFY(drawn({main}));
    QVERIFY(!main->figure().samples.empty());
    // Each method's sample 3 on the main view (the circle), where the view shows it.
    const viz::ScreenProjection project(main->camera(), main->layout().plot);
    const double ratio = main->devicePixelRatioF();
    QString said;
    connect(main, &gui::ViewWidget::sampleHovered, this, [&](const QString& method, double t, const QPoint&) { said = window_->describeSample(method, t); });
    for (const auto& s : main->figure().samples) {
      const auto p = project(s.position);
      said.clear();
      // Said (or not) as the move is handled.
      QTest::mouseMove(main->embeddedOpenGLWindow(), QPoint(int(std::lround(p.x / ratio)), int(std::lround(p.y / ratio))));
      QApplication::processEvents();
      if (said.isEmpty()) continue;
      // The description is core's: the method's quaternion at that time and its angle from q0.
      QVERIFY2(said.contains(" at t = ") && said.contains("from q₀") && said.contains("step"), qPrintable(said));
      break;
    }
    QVERIFY(!said.isEmpty());
  }

  void theSlidersTurnTheSelectedKeyByAxisAngleAndEulerAngles() {
    QVERIFY(window_->openScene(lesson("default")));
    window_->keyTable()->setCurrentCell(1, 0);
    const auto& sliders = window_->keySliders();
    QCOMPARE(int(sliders.size()), 6);
    auto key = [&] { return window_->document().scene().keys[1].rotation.quaternion(); };
    auto degrees = [&](int i) { return sliders[std::size_t(i)]->value() / 10.0; };
    // The sliders show the key: its angle and axis.
    const AxisAngle<double> shown = axisAngleFromQuaternion(key());
    QVERIFY(std::abs(degrees(0) - shown.angle.degrees()) <= 0.05);
    // Right arrow on the angle slider: 1 degree more, one step of undo, the key as axis-angle.
    const int undo = window_->document().undoStack()->count();
    sliders[0]->setFocus();
    QTest::keyClick(sliders[0], Qt::Key_Right);
    QCOMPARE(window_->document().undoStack()->count(), undo + 1);
    const double az = degrees(1) * M_PI / 180, el = degrees(2) * M_PI / 180;
    const Quaternion<double> expected =
        quaternionFromAxisAngle<double>(Vector3<double>(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)),
                                        Angle<double>::degrees(degrees(0)));
    QVERIFY(std::abs(expected.coeffs().dot(key().coeffs())) > 1 - 1e-12);
    QVERIFY(QString::fromStdString(window_->document().scene().keys[1].text).startsWith("axis-angle:"));

    // A mouse drag of the first Euler slider's handle: live at every step, one undo step in all.
    QSlider* euler = sliders[3];
    QStyleOptionSlider option;
    option.initFrom(euler);
    option.orientation = euler->orientation();
    option.minimum = euler->minimum(), option.maximum = euler->maximum();
    option.sliderPosition = option.sliderValue = euler->value();
    const QRect handle = euler->style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, euler);
    const int undoBefore = window_->document().undoStack()->count();
    QTest::mousePress(euler, Qt::LeftButton, Qt::NoModifier, handle.center());
    std::vector<Quaternion<double>> seen;
    for (int dx = 10; dx <= 40; dx += 10) {
      QMouseEvent move(QEvent::MouseMove, handle.center() + QPoint(dx, 0), euler->mapToGlobal(handle.center() + QPoint(dx, 0)), Qt::NoButton,
                       Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(euler, &move);
      seen.push_back(key());
      // Live: the key is the Euler angles the sliders show.
      EulerAngles<double> e;
      e.order = AxisOrder::parse("XYZ");
      for (int i = 0; i < 3; ++i) e.angles[std::size_t(i)] = Angle<double>::degrees(degrees(3 + i));
      QVERIFY(std::abs(quaternionFromEuler(e).coeffs().dot(key().coeffs())) > 1 - 1e-12);
    }
    QTest::mouseRelease(euler, Qt::LeftButton, Qt::NoModifier, handle.center() + QPoint(40, 0));
    QVERIFY(rotationDistance(seen.front(), seen.back()).degrees() > 1);
    QCOMPARE(window_->document().undoStack()->count(), undoBefore + 1);
    QVERIFY(QString::fromStdString(window_->document().scene().keys[1].text).startsWith("euler:XYZ:"));
  }

  void theQuaternionExplorerFollowsTheSlidersLive() {
    QVERIFY(window_->openScene(lesson("quaternion")));
    QCOMPARE(window_->mainView(), ViewKind::Rotate);
    window_->keyTable()->setCurrentCell(1, 0);
    QSlider* angle = window_->keySliders()[0];
    // Drag the angle of q1 from 90 to 150 degrees: every step shows at once.
    angle->setSliderDown(true);
    for (int tenths : {1000, 1200, 1500}) {
      angle->setValue(tenths);
      const Quaternion<double> q0 = window_->document().scene().keys[0].rotation.quaternion();
      const Quaternion<double> q1 = window_->document().scene().keys[1].rotation.quaternion();
      QVERIFY(std::abs(axisAngleFromQuaternion(q1).angle.degrees() - tenths / 10.0) < 1e-9);
      const viz::Figure& f = window_->view(ViewKind::Rotate)->figure();
      const Vector3<double> v = window_->document().scene().vector.normalized();
      int checked = 0;
      for (const auto& l : f.labels) {
        if (l.text == "q₁ v q₁⁻¹") {
          QVERIFY((l.position - rotate(q1, v)).norm() < 1e-12);
          ++checked;
        }
        if (l.text == "q₀q₁ v (q₀q₁)⁻¹") {
          QVERIFY((l.position - rotate(Quaternion<double>(q0 * q1), v)).norm() < 1e-12);
          ++checked;
        }
      }
      QCOMPARE(checked, 2);
    }
    angle->setSliderDown(false);
    QVERIFY(window_->isWindowModified());
    window_->document().undoStack()->undo();
    QVERIFY(std::abs(axisAngleFromQuaternion(window_->document().scene().keys[1].rotation.quaternion()).angle.degrees() - 90) < 1e-9);
  }

  // Soak: a scene at the step limit and curves from 1e-300 to 1e300 open, draw and answer (the
  // test's watchdog is ctest's timeout; the time they take is the benchmark's business).
  void scenesAtTheLimitsOpenDrawAndAnswer() {
    for (const char* name : {"million-steps", "huge-curve", "tiny-curve", "large-curve"}) {
      const QString path = QString(QUATVIZ_TEST_DATA_DIR) + "/" + name + ".json";
      QVERIFY2(window_->openScene(path), qPrintable(window_->lastError()));
      QVERIFY2(drawn({window_->view(window_->mainView())}), name);
      const viz::Figure& main = window_->view(window_->mainView())->figure();
      QVERIFY2(!main.lines.empty() || !main.charts.empty(), name);
      window_->setTime(0.25);
      QCOMPARE(window_->time(), 0.25);
    }
    // The million steps: the views draw 4096 of them, the steps box and the file keep them all.
    QVERIFY(window_->openScene(QString(QUATVIZ_TEST_DATA_DIR) + "/million-steps.json"));
    QCOMPARE(window_->document().sampled()->scene().steps, kFigureSteps);
    QCOMPARE(window_->document().scene().steps, 1000000);
    QVERIFY(window_->document().text().find("\"steps\": 1000000") != std::string::npos);
  }

  void switchingToTheDarkThemeDarkensEveryViewEndToEnd() {
    QVERIFY(window_->openScene(lesson("default")));
    QComboBox* theme = nullptr;
    for (QComboBox* box : window_->findChildren<QComboBox*>()) {
      if (box->findText("dark") >= 0) theme = box;
    }
    QVERIFY(theme);
    theme->setCurrentText("dark");
    gui::ViewWidget* shown[2] = {window_->view(window_->mainView()), window_->view(window_->document().scene().views[1])};
    QVERIFY(drawn({shown[0], shown[1]}));
    const QImage shot = window_->capture();
    // Every visible view is dark at its margins and behind its text, not only in its 3D area.
    for (ViewKind kind : {window_->mainView(), window_->document().scene().views[1]}) {
      gui::ViewWidget* view = window_->view(kind);
      const QPoint corner = view->mapTo(window_.get(), QPoint(4, 4));
      const QPoint middleRight = view->mapTo(window_.get(), QPoint(view->width() - 4, view->height() / 2));
      for (const QPoint& at : {corner, middleRight}) {
        QVERIFY2(qGray(shot.pixel(at)) < 80, qPrintable(QString("%1 at %2,%3: grey %4").arg(QString::fromStdString(viewName(kind))).arg(at.x()).arg(at.y()).arg(qGray(shot.pixel(at)))));
      }
    }
    theme->setCurrentText("light");
    QVERIFY(drawn({shown[0], shown[1]}));
    const QImage light = window_->capture();
    gui::ViewWidget* main = window_->view(window_->mainView());
    QVERIFY(qGray(light.pixel(main->mapTo(window_.get(), QPoint(4, 4)))) > 200);
  }

  void theSlidersShowAKeyAsItWasGiven() {
    // A key given as fixed angles gets fixed-angle sliders at its own angles.
    QVERIFY(window_->openScene(lesson("gimbal-lock")));
    window_->keyTable()->setCurrentCell(1, 0);
    const auto& sliders = window_->keySliders();
    QCOMPARE(window_->document().scene().keys[1].text, std::string("fixed:XYZ:90,120,-45"));
    QCOMPARE(sliders[3]->value(), 900);
    QCOMPARE(sliders[4]->value(), 1200);
    QCOMPARE(sliders[5]->value(), -450);
    // Past 90 degrees in the middle, the slider stays where it was put (the key keeps its form).
    sliders[4]->setValue(1350);
    QCOMPARE(window_->document().scene().keys[1].text.rfind("fixed:XYZ:", 0), 0u);
    QCOMPARE(sliders[4]->value(), 1350);
    QCOMPARE(sliders[3]->value(), 900);
  }

  void aCancelledAnimationLeavesNothing() {
    const QString dir = QDir::tempPath() + "/quatviz-cancelled-frames";
    QDir(dir).removeRecursively();
    viz::RenderRequest request;
    request.width = 200, request.height = 150;
    int seen = 0;
    const bool done = viz::renderAnimation(*window_->document().sampled(), request, 10, dir.toStdString(), [&](int k, int total) {
      seen = k;
      return k < 3 && total == 10;
    });
    QVERIFY(!done);
    QCOMPARE(seen, 3);
    QVERIFY(QDir(dir).entryList({"*.png"}, QDir::Files).isEmpty());
  }

  void theWindowFitsA1024x640Screen() {
    QVERIFY(window_->openScene(lesson("default")));
    const QSize before = window_->size();
    window_->resize(1024, 640);
    QTRY_VERIFY(window_->width() <= 1024 && window_->height() <= 640);
    // The main view keeps a usable size.
    QVERIFY(window_->view(window_->mainView())->width() >= 240 && window_->view(window_->mainView())->height() >= 180);
    window_->resize(before);
    QTRY_COMPARE(window_->size(), before);
  }

  // The scene's first view in the centre with the largest area, its other views docked beside it
  // and no others, at every window size a student meets.
  void theTeachingViewHasTheLargestAreaAndOnlyTheScenesViewsAreDocked_data() {
    QTest::addColumn<QString>("path");
    QTest::addColumn<QSize>("size");
    for (const char* name : {"quaternion", "matrix-collapse", "rbf-editing", "keyframed-tracks", "default"}) {
      for (QSize size : {QSize(1024, 640), QSize(1600, 1000), QSize(3840, 2160)}) {
        QTest::newRow(qPrintable(QString("%1 %2x%3").arg(name).arg(size.width()).arg(size.height()))) << lesson(name) << size;
      }
    }
  }
  void theTeachingViewHasTheLargestAreaAndOnlyTheScenesViewsAreDocked() {
    QFETCH(QString, path);
    QFETCH(QSize, size);
    window_->resize(size);
    QVERIFY(window_->openScene(path));
    QCoreApplication::sendPostedEvents();
    QApplication::processEvents();
    const auto& views = window_->document().scene().views;
    QCOMPARE(window_->mainView(), views.front());
    QStringList docked, expected;
    for (QDockWidget* dock : window_->findChildren<QDockWidget*>()) {
      if (dock->objectName().startsWith("view-") && dock->isVisibleTo(window_.get())) docked << dock->objectName();
    }
    for (std::size_t i = 1; i < views.size(); ++i) expected << QString::fromStdString("view-" + viewName(views[i]));
    docked.sort();
    expected.sort();
    QCOMPARE(docked, expected);
    gui::ViewWidget* main = window_->view(views.front());
    const int mainArea = main->width() * main->height();
    for (std::size_t i = 1; i < views.size(); ++i) {
      QWidget* holder = window_->findChild<QDockWidget*>(QString::fromStdString("view-" + viewName(views[i])))->widget();
      QVERIFY2(holder->width() * holder->height() < mainArea, qPrintable(QString::fromStdString(viewName(views[i]))));
      QVERIFY(holder->width() < main->width());
    }
    for (const char* panel : {"keys", "methods"}) QVERIFY(window_->findChild<QDockWidget*>(panel)->width() < main->width());
    // The teaching view's caption, the lesson's point, whole at every size.
    QVERIFY(drawn({main}));
    if (main->figure().meshes.empty()) {
      std::string onPage;
      for (const auto& t : main->layout().texts) onPage += " " + t.text;
      std::istringstream words(main->figure().caption);
      for (std::string w; words >> w;) QVERIFY2(onPage.find(w) != std::string::npos, w.c_str());
    }
    // The readouts as tall as their rows, under a quarter of the window.
    QTableWidget* readouts = window_->findChild<QTableWidget*>("readouts-table");
    QVERIFY(readouts->height() < window_->height() / 4);
    const int most = std::max(2, (window_->height() / 4 - readouts->horizontalHeader()->height() - 30) / readouts->verticalHeader()->defaultSectionSize());
    const int rows = std::min<int>(most, static_cast<int>(window_->document().scene().methods.size()));
    QVERIFY(readouts->height() <= readouts->horizontalHeader()->height() + (rows + 1) * readouts->verticalHeader()->defaultSectionSize() + 12);
    QVERIFY(readouts->height() >= readouts->horizontalHeader()->height() + rows * readouts->verticalHeader()->defaultSectionSize());
  }

  // A method looks the same in every view, the Methods panel and the readouts, also where two
  // methods would share a colour and the views set one apart.
  void eachMethodHasOneStyleInTheViewsThePanelAndTheReadouts() {
    QVERIFY(window_->openScene(lesson("euler-vs-fixed")));
    window_->document().apply(app::ShowMethod{Method::parse("euler:ZXZ"), true});
    gui::ViewWidget* s3 = window_->view(ViewKind::S3);
    QVERIFY(drawn({s3}));
    const viz::Figure& figure = s3->figure();
    auto pixelAtMarker = [](const QIcon& icon) { return icon.pixmap(QSize(40, 14)).toImage().pixelColor(20, 7); };
    QTableWidget* readouts = window_->findChild<QTableWidget*>("readouts-table");
    int compared = 0;
    for (const viz::LegendEntry& entry : figure.legend) {
      if (entry.method < 0) continue;
      const QString method = QString::fromStdString(figure.methods[static_cast<std::size_t>(entry.method)]);
      const QColor drawnColour = QColor::fromRgbF(entry.colour.r, entry.colour.g, entry.colour.b);
      QCheckBox* box = nullptr;
      for (QCheckBox* b : window_->findChildren<QCheckBox*>()) {
        if (b->text() == method) box = b;
      }
      QVERIFY2(box, qPrintable(method));
      QCOMPARE(pixelAtMarker(box->icon()).name(), drawnColour.name());
      const auto row = readouts->findItems(method, Qt::MatchExactly);
      QCOMPARE(row.size(), 1);
      QCOMPARE(pixelAtMarker(row.front()->icon()).name(), drawnColour.name());
      ++compared;
    }
    QCOMPARE(compared, 4);
  }

  // Scrolling past a control does not change it: the wheel changes a combo box, spin box or
  // slider only once the student has clicked or tabbed into it.
  void theWheelChangesOnlyAFocusedControl() {
    QVERIFY(window_->openScene(lesson("projections")));
    auto* projection = window_->findChild<QComboBox*>("projection");
    auto* steps = window_->findChild<QSpinBox*>("steps");
    QVERIFY(projection && steps);
    window_->activateWindow();
    auto wheel = [](QWidget* w) {
      const QPointF at(w->width() / 2.0, w->height() / 2.0);
      QWheelEvent event(at, w->mapToGlobal(at.toPoint()), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
      QApplication::sendEvent(w, &event);
    };
    const QString before = projection->currentText();
    const int stepsBefore = steps->value(), undoBefore = window_->document().undoStack()->count();
    window_->keyTable()->setFocus();
    wheel(projection);
    wheel(steps);
    QCOMPARE(projection->currentText(), before);
    QCOMPARE(steps->value(), stepsBefore);
    QCOMPARE(window_->document().undoStack()->count(), undoBefore);
    QVERIFY(projection->focusPolicy() != Qt::WheelFocus);
    // Focused, the wheel turns it as usual.
    projection->setFocus();
    QTRY_VERIFY(projection->hasFocus());
    wheel(projection);
    QVERIFY(projection->currentText() != before);
  }

  // Times and numbers in the fewest digits that are exact, never cut to "0.…".
  void keyNumbersAreShortExactAndNeverCut() {
    QVERIFY(window_->openScene(lesson("default")));
    QVERIFY(window_->editKeyCell(1, 0, "0.7"));
    QCOMPARE(window_->keyTable()->item(1, 0)->text(), QString("0.7"));
    QVERIFY(window_->editKeyCell(1, 1, "quat:0.123456789,-0.987654321,0.555555555,-0.333333333"));
    QTableWidget* table = window_->keyTable();
    // As typed, the key shows as typed; as a drag wrote it (17 digits), rounded for reading.
    auto* asGiven = static_cast<QStyledItemDelegate*>(table->itemDelegateForColumn(1));
    QCOMPARE(asGiven->displayText(table->item(1, 1)->text(), QLocale()), QString("quat:0.123456789,-0.987654321,0.555555555,-0.333333333"));
    window_->document().apply(app::SetKeyRotation::fromQuaternion(1, Quaternion<double>(0.3728005020323569, 0.1, 0.2, 0.3)));
    QVERIFY(table->item(1, 1)->text().size() > 40);
    QCOMPARE(asGiven->displayText(table->item(1, 1)->text(), QLocale()), QString("quat:0.705813,0.189327,0.378655,0.567982"));
    for (QTableWidget* t : {table, window_->findChild<QTableWidget*>("readouts-table")}) {
      for (int c = 0; c + 1 < t->columnCount(); ++c) {
        QVERIFY2(t->columnWidth(c) >= static_cast<QAbstractItemView*>(t)->sizeHintForColumn(c), qPrintable(QString("column %1").arg(c)));
      }
    }
  }

  // A key time past the limit is refused as the file reader refuses it; the next valid edit
  // takes the message away.
  void aHugeKeyTimeIsRefusedAndAValidEditClearsTheMessage() {
    QVERIFY(window_->openScene(lesson("gimbal-lock")));
    QVERIFY(!window_->editKeyCell(1, 0, "1e308"));
    QVERIFY(window_->lastError().contains("q₁"));
    QCOMPARE(window_->document().undoStack()->count(), 0);
    auto* error = window_->findChild<QLabel*>("key-error");
    QVERIFY(error && !error->text().isEmpty());
    QVERIFY(window_->editKeyCell(1, 0, "2"));
    QVERIFY(error->text().isEmpty());
    QVERIFY(!window_->statusBar()->currentMessage().startsWith("Refused"));
  }

  void upAndDownKeepTheMovedKeySelected() {
    QVERIFY(window_->openScene(lesson("keyframes")));
    QTableWidget* table = window_->keyTable();
    table->setCurrentCell(1, 1);
    const std::string moved = window_->document().scene().keys[1].text;
    QToolButton* down = nullptr;
    for (QToolButton* b : window_->findChildren<QToolButton*>()) {
      if (b->text() == "Down") down = b;
    }
    QVERIFY(down);
    down->click();
    QCOMPARE(window_->document().scene().keys[2].text, moved);
    QCOMPARE(table->currentRow(), 2);
  }

  // The status bar is there from the start: the first message moves nothing.
  void theFirstMessageMovesNothing() {
    QVERIFY(window_->openScene(lesson("default")));
    QVERIFY(window_->statusBar()->isVisible());
    gui::ViewWidget* main = window_->view(window_->mainView());
    QVERIFY(drawn({main}));
    const QRect before = main->geometry();
    window_->statusBar()->showMessage("a message");
    QApplication::processEvents();
    QCOMPARE(main->geometry(), before);
  }

  // Save, Open and the exports start in the folder used last.
  void dialogsStartInTheFolderUsedLast() {
    QVERIFY(window_->openScene(lesson("default")));
    QTemporaryDir scenes, figures;
    QVERIFY(window_->saveScene(scenes.filePath("mine.json")));
    QCOMPARE(QDir(window_->saveFolder()).canonicalPath(), QDir(scenes.path()).canonicalPath());
    QVERIFY(window_->exportFigure(ViewKind::S3, figures.filePath("s3.svg"), {400, 300}));
    QCOMPARE(QDir(window_->exportFolder()).canonicalPath(), QDir(figures.path()).canonicalPath());
    QVERIFY(window_->exportSamples(scenes.filePath("samples.csv")));
    QCOMPARE(QDir(window_->exportFolder()).canonicalPath(), QDir(scenes.path()).canonicalPath());
  }

  // In the dark theme an unchecked box stands out from the panel behind it.
  void anUncheckedBoxIsVisibleInTheDarkTheme() {
    QVERIFY(window_->openScene(lesson("default")));
    QComboBox* theme = nullptr;
    for (QComboBox* c : window_->findChildren<QComboBox*>()) {
      if (c->findText("dark") >= 0) theme = c;
    }
    QVERIFY(theme);
    theme->setCurrentText("dark");
    QCheckBox* box = nullptr;
    for (QCheckBox* b : window_->findChildren<QCheckBox*>()) {
      if (!b->isChecked() && b->isVisible()) box = b;
    }
    QVERIFY(box);
    const QImage image = box->grab().toImage();
    QStyleOptionButton option;
    option.initFrom(box);
    const QRect indicator = box->style()->subElementRect(QStyle::SE_CheckBoxIndicator, &option, box);
    const QColor behind = image.pixelColor(image.width() - 2, image.height() / 2);
    double most = 0;
    for (int x = indicator.left(); x <= indicator.right(); ++x) {
      for (int y = indicator.top(); y <= indicator.bottom(); ++y) {
        const QColor c = image.pixelColor(x, y);
        most = std::max(most, std::abs(c.lightnessF() - behind.lightnessF()));
      }
    }
    theme->setCurrentText("light");
    QVERIFY2(most > 0.3, qPrintable(QString("the box differs from the panel by %1 in lightness").arg(most)));
  }

  // At det M = 0 the interpolated matrix is no rotation, and the readouts do not call it one.
  void theReadoutsDoNotCallAFlattenedMatrixARotation() {
    QVERIFY(window_->openScene(lesson("matrix-collapse")));
    window_->setTime(0.5);
    QTableWidget* readouts = window_->findChild<QTableWidget*>("readouts-table");
    QTRY_VERIFY(!readouts->findItems("matrix", Qt::MatchExactly).isEmpty());
    const int row = readouts->findItems("matrix", Qt::MatchExactly).front()->row();
    QTRY_VERIFY(readouts->item(row, 1)->text().contains("not a rotation"));
    QVERIFY(!readouts->item(row, 1)->text().contains("1.0000, 0.0000"));
    QCOMPARE(readouts->item(row, 3)->text(), QString("—"));
    // A quarter of the way the matrix is squashed but not flat: its nearest rotation, said so.
    window_->setTime(0.25);
    QTRY_VERIFY(readouts->item(row, 1)->text().contains("nearest rotation"));
  }

  // One dialog asks everything, shows the progress and cancels in place; a cancelled export
  // leaves nothing and a finished one writes every frame.
  void oneDialogExportsAnAnimationAndCancelsInPlace() {
    QVERIFY(window_->openScene(lesson("default")));
    QTemporaryDir out;
    gui::AnimationDialog* dialog = window_->askAnimation();
    QVERIFY(dialog->isVisible());
    dialog->framesBox()->setValue(6);
    dialog->sizeEdit()->setText("160x120");
    dialog->formatBox()->setCurrentIndex(0);
    dialog->destinationEdit()->setText(out.filePath("frames"));
    // Cancel pressed while the third frame is written.
    QMetaObject::Connection cancel = connect(dialog->progressBar(), &QProgressBar::valueChanged, dialog, [dialog](int v) {
      if (v == 2) dialog->buttons()->button(QDialogButtonBox::Cancel)->click();
    });
    dialog->start();
    QVERIFY(dialog->isVisible());
    QVERIFY(!dialog->isExporting());
    QVERIFY(QDir(out.filePath("frames")).entryList({"*.png"}, QDir::Files).isEmpty());
    disconnect(cancel);
    dialog->sizeEdit()->setText("160 by 120");
    dialog->start();
    QVERIFY(dialog->isVisible());  // said why, nothing written
    dialog->sizeEdit()->setText("160x120");
    QPointer<gui::AnimationDialog> open(dialog);
    dialog->start();
    QCOMPARE(QDir(out.filePath("frames")).entryList({"*.png"}, QDir::Files).size(), 6);
    QTRY_VERIFY(!open || !open->isVisible());
  }

  // The caption under a view is the scene's while the scene is as written; edited, the views
  // describe the scene as it now is, with its numbers computed; undone, the caption is back.
  void theCaptionFollowsEdits() {
    QVERIFY(window_->openScene(lesson("long-way")));
    gui::ViewWidget* main = window_->view(window_->mainView());
    QVERIFY(drawn({main}));
    const std::string written = main->figure().caption;
    // The projection is not what the caption speaks of: it stays.
    window_->document().apply(app::SetProjection{ProjectionKind::Hopf});
    QVERIFY(drawn({main}));
    QCOMPARE(main->figure().caption, written);
    window_->document().undoStack()->undo();
    window_->document().apply(app::SetKeyRotation::fromText(0, "quat:1,0,0,0"));
    window_->document().apply(app::SetKeyRotation::fromText(1, "axis-angle:0,0,1,40"));
    QVERIFY(drawn({main}));
    QVERIFY(main->figure().caption != written);
    QVERIFY2(main->figure().caption.find("40° apart. slerp, nlerp and lerp take the long way round (−q), 320°.") != std::string::npos, main->figure().caption.c_str());
    window_->document().undoStack()->undo();
    window_->document().undoStack()->undo();
    QVERIFY(drawn({main}));
    QCOMPARE(main->figure().caption, written);
  }

  void eachLessonOpensOnTheViewThatTeachesIt() {
    for (const auto& [name, kind] : {std::pair{"matrix-collapse", ViewKind::Body}, {"gimbal-lock", ViewKind::Gimbal},
                                     {"lerp-vs-slerp", ViewKind::Circle}, {"arc-length", ViewKind::Curve}, {"default", ViewKind::S3}}) {
      QVERIFY(window_->openScene(lesson(name)));
      QCOMPARE(window_->mainView(), kind);
      QCOMPARE(window_->view(kind)->view(), kind);
      // Its dock is not shown as well.
      QVERIFY(!window_->findChild<QDockWidget*>(QString::fromStdString("view-" + viewName(kind)))->isVisible());
    }
    // A lesson is never saved over: Save starts in the user's folder.
    QVERIFY(QDir(window_->saveFolder()).canonicalPath() != QDir(QUATVIZ_SCENE_DIR).canonicalPath());
  }

  void undoBringsTheSceneBackByteForByte() {
    QVERIFY(window_->openScene(lesson("keyframes")));
    const std::string before = window_->document().text();
    auto& doc = window_->document();
    doc.apply(app::SetKeyRotation::fromText(2, "euler:ZYX:10,20,30"));
    doc.apply(app::SetKeyTime{1, 0.8});
    doc.apply(app::DuplicateKey{0});
    doc.apply(app::RemoveKey{3});
    doc.apply(app::MoveKey{0, 1});
    doc.apply(app::ShowMethod{Method::parse("squad"), true});
    doc.apply(app::SetSteps{17});
    doc.apply(app::SetArc{Arc::Shortest});
    // Duplicated keys the long way are exact antipodes: nlerp cannot cross them, so it is refused.
    doc.apply(app::DuplicateKey{0});
    QVERIFY_EXCEPTION_THROWN(doc.apply(app::SetArc{Arc::Longest}), InvalidInput);
    QVERIFY(doc.text() != before);
    while (doc.undoStack()->canUndo()) doc.undoStack()->undo();
    QCOMPARE(doc.text(), before);
    QVERIFY(!window_->isWindowModified());
    doc.undoStack()->redo();
    QCOMPARE(doc.scene().keys[2].text, std::string("euler:ZYX:10,20,30"));
  }

  void exportsFiguresAndSamplesAndSurvivesAnUnwritablePath() {
    QVERIFY(window_->openScene(lesson("default")));
    QTemporaryDir dir;
    for (const char* ext : {"png", "svg", "pdf"}) {
      const QString path = dir.filePath(QString("s3.") + ext);
      QVERIFY2(window_->exportFigure(ViewKind::S3, path, {640, 480}), qPrintable(window_->lastError()));
      const std::string content = readFile(path);
      if (std::string(ext) == "png") QVERIFY(content.compare(1, 3, "PNG") == 0);
      if (std::string(ext) == "svg") QVERIFY(content.find("<svg") != std::string::npos);
      if (std::string(ext) == "pdf") QVERIFY(content.compare(0, 5, "%PDF-") == 0);
    }
    QVERIFY(window_->exportSamples(dir.filePath("samples.csv")));
    QVERIFY(readFile(dir.filePath("samples.csv")).rfind("method,t,w,x,y,z\nlerp,0,", 0) == 0);
    QVERIFY(window_->exportAnimation(ViewKind::Body, dir.filePath("frames"), 3));
    QVERIFY(QFile::exists(dir.filePath("frames/frame-0002.png")));
    QVERIFY(window_->exportAnimation(ViewKind::S3, dir.filePath("turn.ogv"), 4));
    QVERIFY(readFile(dir.filePath("turn.ogv")).rfind("OggS", 0) == 0);
    QVERIFY(!QFile::exists(dir.filePath("turn.ogv.part")));
    QVERIFY(!window_->exportFigure(ViewKind::S3, "/nonexistent-dir/figure.png"));
    QVERIFY(window_->lastError().contains("cannot write"));
    // The session goes on.
    QVERIFY(window_->editKeyCell(1, 3, "0,1,0,45"));
  }

  void savingWritesTheSceneWholeAndClearsTheAsterisk() {
    QVERIFY(window_->openScene(lesson("default")));
    QVERIFY(window_->editKeyCell(1, 3, "0,1,0,45"));
    QVERIFY(window_->windowTitle().endsWith("[*]") && window_->isWindowModified());
    QTemporaryDir dir;
    const QString path = dir.filePath("mine.json");
    QVERIFY(window_->saveScene(path));
    QVERIFY(!window_->isWindowModified());
    QCOMPARE(readFile(path), window_->document().text());
    // What was saved opens again as the same scene.
    QVERIFY(window_->openScene(path));
    QCOMPARE(window_->document().scene().keys[1].text, std::string("axis-angle:0,1,0,45"));
    QVERIFY(!window_->saveScene("/nonexistent-dir/x.json"));
  }

  void aMalformedSceneOpensNothingAndSaysWhy() {
    QVERIFY(window_->openScene(lesson("default")));
    QTemporaryDir dir;
    const QString bad = dir.filePath("broken.json");
    std::ofstream(bad.toStdString()) << R"({"keys": [{"rotation": "quat:1,0,0"}, {"rotation": "quat:1,0,0,0"}]})";
    QVERIFY(!window_->openScene(bad));
    QVERIFY(window_->lastError().contains("keys[0].rotation"));
    QCOMPARE(window_->document().scene().name, std::string("Lerp, slerp and friends"));
    QVERIFY(!window_->openScene(dir.filePath("missing.json")));
  }

  void anEditSamplesEachMethodOnceAndATimeStepSamplesNothing() {
    QVERIFY(window_->openScene(lesson("default")));
    (void)window_->view(ViewKind::Body);  // the docked view is there before the edit
    QVERIFY(window_->editKeyCell(1, 3, "0,1,0,120"));
    const auto sampled = window_->document().sampled();
    QCOMPARE(sampled->work().pathSamplings, sampled->scene().methods.size());
    const std::size_t afterEdit = sampled->work().sampled();
    const std::size_t queries = sampled->work().pointQueries;
    for (int i = 0; i <= 20; ++i) {
      window_->setTime(i / 20.0);
      QApplication::processEvents();
    }
    QCOMPARE(window_->document().sampled(), sampled);
    QCOMPARE(sampled->work().sampled(), afterEdit);
    QVERIFY2(sampled->work().pointQueries > queries, "the views asked where each method is now");
  }

  void aRestingViewDrawsNothing() {
    QVERIFY(window_->openScene(lesson("default")));
    // The lesson's two views on the screen: the main view and the tab in front.
    gui::ViewWidget* views[2] = {window_->view(window_->mainView()), window_->view(window_->document().scene().views[1])};
    // The window just shown settles its layout, both views drawn and smoothed.
    QVERIFY(resting({views[0], views[1]}));
    QVERIFY(window_->editKeyCell(1, 3, "0,0,1,100"));
    int frames[2] = {0, 0};
    for (int k = 0; k < 2; ++k) connect(views[k], &gui::ViewWidget::frameDrawn, this, [&frames, k] { ++frames[k]; });
    // Once smooth (anti-aliased) after the edit, then nothing for as long as nothing changes:
    // nothing is left to draw, and handling every pending event draws nothing more.
    QVERIFY(resting({views[0], views[1]}));
    const int smoothed[2] = {frames[0], frames[1]};
    for (int round = 0; round < 5; ++round) {
      QCoreApplication::sendPostedEvents();
      QApplication::processEvents();
    }
    for (int k = 0; k < 2; ++k) {
      disconnect(views[k], &gui::ViewWidget::frameDrawn, this, nullptr);
      QVERIFY2(smoothed[k] == 1, qPrintable(QString("view %1 drew %2 frames to rest after the edit").arg(k).arg(smoothed[k])));
      QVERIFY2(frames[k] == smoothed[k], qPrintable(QString("view %1 drew %2 frames at rest").arg(k).arg(frames[k] - smoothed[k])));
      QVERIFY(views[k]->isResting());
    }
  }

  void addMakesADistinctKeyAndEqualKeysLeaveTheWindowAnswering() {
    QVERIFY(window_->openScene(lesson("lerp-vs-slerp")));
    QToolButton* add = nullptr;
    QToolButton* remove = nullptr;
    for (auto* b : window_->findChildren<QToolButton*>()) {
      if (b->text() == "Add") add = b;
      if (b->text() == "Delete") remove = b;
    }
    QVERIFY(add && remove);
    // Add: a key turned on from the last, never the last again.
    QTest::mouseClick(add, Qt::LeftButton);
    const auto& keys = window_->document().scene().keys;
    QCOMPARE(keys.size(), std::size_t(3));
    const double apart = geodesicDistance(keys[2].rotation.quaternion(), keys[1].rotation.quaternion());
    QVERIFY2(apart > 0.5, qPrintable(QString::number(apart)));
    QVERIFY(keys[2].time > keys[1].time);
    // The three clicks that froze the window: Add, select q1, Delete. Then the student types q0's
    // rotation into the last key: two equal keys.
    window_->keyTable()->setCurrentCell(1, 0);
    QTest::mouseClick(remove, Qt::LeftButton);
    QCOMPARE(window_->document().scene().keys.size(), std::size_t(2));
    QVERIFY2(window_->editKeyCell(1, 1, QString::fromStdString(window_->document().scene().keys[0].text)), qPrintable(window_->lastError()));
    for (ViewKind kind : window_->document().scene().views) {
      window_->findChild<QDockWidget*>(QString::fromStdString("view-" + viewName(kind)))->raise();
      QApplication::processEvents();
    }
    for (double t : {0.0, 0.3, 0.7, 1.0}) {
      window_->setTime(t);
      QApplication::processEvents();
      QCOMPARE(window_->time(), t);
    }
    // The window goes on: the next edit works, and a key time past the limit is refused by name.
    QVERIFY(window_->editKeyCell(1, 3, "0,1,0,45"));
    QVERIFY(!window_->editKeyCell(1, 0, "1e308"));
    QVERIFY2(window_->lastError().contains("1e9"), qPrintable(window_->lastError()));
  }

  void degenerateKeysOpenDrawAndStepTheTimeline() {
    QTemporaryDir dir;
    const auto& keySets = test::degenerateKeySets();
    for (const char* name : {"default", "lerp-vs-slerp", "gimbal-lock", "projections"}) {
      for (std::size_t k = 0; k < keySets.size(); ++k) {
        nlohmann::json scene = nlohmann::json::parse(readFile(lesson(name)));
        scene["keys"] = nlohmann::json::array();
        const auto& keys = keySets[k].keys;
        for (std::size_t i = 0; i < keys.size(); ++i) scene["keys"].push_back({{"rotation", keys[i]}, {"time", double(i)}});
        scene.erase("time");
        const QString path = dir.filePath(QString("%1-%2.json").arg(name).arg(k));
        std::ofstream(path.toStdString()) << scene.dump();
        // Opened, or refused with a reason: never a hang.
        if (!window_->openScene(path)) {
          QVERIFY2(!window_->lastError().isEmpty(), qPrintable(path));
          continue;
        }
        for (ViewKind kind : window_->document().scene().views) {
          if (kind == window_->mainView()) continue;
          window_->findChild<QDockWidget*>(QString::fromStdString("view-" + viewName(kind)))->raise();
          QApplication::processEvents();
        }
        const double end = window_->document().scene().keys.back().time;
        for (double t : {0.0, 0.25 * end, 0.5 * end, end}) {
          window_->setTime(t);
          QApplication::processEvents();
          QCOMPARE(window_->time(), t);
        }
      }
    }
  }

  void anExceptionInAnActionIsShownAndTheWindowGoesOn() {
    QVERIFY(window_->openScene(lesson("default")));
    auto* action = new QAction("fail", window_.get());
    action->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F12));
    window_->addAction(action);
    QObject::connect(action, &QAction::triggered, [] { throw std::runtime_error("the action broke"); });
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    // Through the event loop, as a keyboard shortcut, like any action a student triggers.
    QTest::keyClick(window_.get(), Qt::Key_F12, Qt::ControlModifier | Qt::ShiftModifier);
    QApplication::processEvents();
    QCOMPARE(window_->lastError(), QString("the action broke"));
    // The window goes on: the next edit works.
    QVERIFY(window_->editKeyCell(1, 3, "0,1,0,45"));
  }

  // How long playback takes by the wall clock is gui_bench's business (4.02-4.05 s for the 4 s
  // motion; the first version took 8 s): here, that it plays to the end and goes on from a time
  // set by hand.
  void playbackGoesOnFromATimeSetByHandToTheEnd() {
    QVERIFY(window_->openScene(lesson("default")));
    window_->setTime(0);
    window_->play();
    QVERIFY(window_->isPlaying());
    // Some way through the motion the student moves the slider back to the start.
    QTRY_VERIFY_WITH_TIMEOUT(window_->time() > 0.3, 15000);
    const double reached = window_->time();
    window_->setTime(0);
    QCOMPARE(window_->time(), 0.0);
    QVERIFY(window_->isPlaying());
    // The next frames go on from there, not from where playback was.
    QTRY_VERIFY(window_->time() > 0);
    QVERIFY2(window_->time() < reached, qPrintable(QString("went on at t = %1 after %2").arg(window_->time()).arg(reached)));
    QTRY_VERIFY_WITH_TIMEOUT(!window_->isPlaying(), 30000);
    QCOMPARE(window_->time(), 1.0);
  }

  void theLessonsMenuListsEveryLessonByName() {
    QMenu* file = nullptr;
    for (QAction* a : window_->menuBar()->actions()) {
      if (a->text() == "&File") file = a->menu();
    }
    QVERIFY(file);
    emit file->aboutToShow();
    QMenu* lessons = nullptr;
    for (QAction* a : file->actions()) {
      if (a->text() == "&Lessons") lessons = a->menu();
    }
    QVERIFY(lessons);
    const auto scenes = QDir(QUATVIZ_SCENE_DIR).entryList({"*.json"}, QDir::Files);
    QCOMPARE(lessons->actions().size(), scenes.size());
    QStringList titles;
    for (QAction* a : lessons->actions()) titles << a->text();
    QVERIFY(titles.contains("Fixed angles and gimbal lock"));
    // In the lecture's order: the overview, then keyframing, then the representations.
    QCOMPARE(titles.value(0), QString("Lerp, slerp and friends"));
    QCOMPARE(titles.value(1), QString("Keyframing colour, light and camera zoom"));
    QVERIFY(titles.indexOf("Interpolating rotation matrices") < titles.indexOf("Fixed angles and gimbal lock"));
    emit file->aboutToShow();  // listed once
    QCOMPARE(lessons->actions().size(), scenes.size());
  }

  void eachLessonsWindowLooksAsItDid_data() {
    QTest::addColumn<QString>("path");
    QTest::addColumn<QSize>("size");
    for (const QString& path : gui::lessonFiles()) {
      // A laptop's window and the smallest screen the window is made for.
      for (QSize size : {QSize(1600, 1000), QSize(1024, 640)}) {
        QTest::newRow(qPrintable(QString("%1-%2x%3").arg(QFileInfo(path).completeBaseName()).arg(size.width()).arg(size.height()))) << path << size;
      }
    }
  }

  // The whole window on every lesson: its teaching view in the centre, the panels set from the
  // scene, as a student first sees it.
  void eachLessonsWindowLooksAsItDid() {
    QFETCH(QString, path);
    QFETCH(QSize, size);
    const QString stem = QString("%1-%2x%3").arg(QFileInfo(path).completeBaseName()).arg(size.width()).arg(size.height());
    window_->resize(size);
    QTRY_COMPARE(window_->size(), size);
    QVERIFY(window_->openScene(path));
    // Until every view in the window rests: drawn at its size, its last (anti-aliased) frame too.
    const auto& views = window_->document().scene().views;
    (void)window_->view(views.front());
    if (views.size() > 1) (void)window_->view(views[1]);
    std::vector<gui::ViewWidget*> shown;
    for (gui::ViewWidget* v : window_->findChildren<gui::ViewWidget*>()) {
      if (v->isOnScreen()) shown.push_back(v);
    }
    QVERIFY(resting(shown));
    const QImage shot = window_->capture().convertToFormat(QImage::Format_RGB888);
    vtkNew<vtkImageData> actual;
    actual->SetDimensions(shot.width(), shot.height(), 1);
    actual->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    for (int y = 0; y < shot.height(); ++y) {
      memcpy(static_cast<unsigned char*>(actual->GetScalarPointer(0, shot.height() - 1 - y, 0)), shot.constScanLine(y),
             static_cast<std::size_t>(shot.width()) * 3);
    }
    const std::string baseline = std::string(QUATVIZ_BASELINE_DIR) + "/gui-window-" + stem.toStdString() + ".png";
    const char* update = std::getenv("QUATVIZ_UPDATE_BASELINES");
    if ((update && std::string(update) == "1") || !std::filesystem::exists(baseline)) {
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputData(actual);
      writer->SetFileName(baseline.c_str());
      writer->Write();
      if (!(update && std::string(update) == "1")) QFAIL("no baseline: wrote one, look at it and commit it");
      return;
    }
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(baseline.c_str());
    reader->Update();
    int dims[3];
    reader->GetOutput()->GetDimensions(dims);
    QCOMPARE(dims[0], shot.width());
    QCOMPARE(dims[1], shot.height());
    vtkNew<vtkImageDifference> difference;
    difference->SetInputData(actual);
    difference->SetImageData(reader->GetOutput());
    difference->AllowShiftOff();
    difference->AveragingOff();
    difference->SetThreshold(16);
    difference->Update();
    if (difference->GetThresholdedError() > 1.0) {
      const std::string out = std::string(QUATVIZ_RENDER_OUT) + "/gui-window-" + stem.toStdString() + ".actual.png";
      std::filesystem::create_directories(QUATVIZ_RENDER_OUT);
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputData(actual);
      writer->SetFileName(out.c_str());
      writer->Write();
      QFAIL(qPrintable(QString("the window on %3 differs from its baseline by %1; actual image: %2")
                           .arg(difference->GetThresholdedError())
                           .arg(QString::fromStdString(out))
                           .arg(stem)));
    }
  }

 private:
  std::unique_ptr<gui::MainWindow> window_;
};

QUATVIZ_GUI_TEST(MainWindowTest)

#include "main_window_test.moc"
