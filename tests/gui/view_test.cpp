// The views in the window: cameras that follow the scene, drags that follow the pointer, notes that follow the picture. Runs under Xvfb with the xcb platform.
#include <QAction>
#include <QDockWidget>
#include <QFontInfo>
#include <QSignalSpy>
#include <QTest>
#include <QWindow>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <cstdio>
#include <map>
#include <set>

#include "app/main_window.hpp"
#include "quatviz/app/scene_edit.hpp"
#include "quatviz/projection.hpp"
#include "window_support.hpp"

using namespace quatviz;
using namespace quatviz::gui_test;

namespace {

/// How many of the points the view's figure draws in 3D (its lines, glyphs and labels' anchors)
/// its camera puts outside its plot, and the first of them.
std::pair<int, std::string> outsideTheView(const gui::ViewWidget& view) {
  const viz::Figure& f = view.figure();
  const viz::Rect& plot = view.layout().plot;
  const viz::ScreenProjection project(view.camera(), plot);
  int outside = 0;
  std::string first;
  auto check = [&](const viz::Point& p, const std::string& what) {
    const auto s = project(p);
    if (s.x >= plot.x - 1 && s.x <= plot.right() + 1 && s.y >= plot.y - 1 && s.y <= plot.bottom() + 1) return;
    if (outside++ == 0) first = what + " at (" + std::to_string(s.x) + ", " + std::to_string(s.y) + ")";
  };
  for (const auto& l : f.lines)
    for (const auto& p : l.points) check(p, "a line");
  for (const auto& m : f.markers)
    for (const auto& p : m.centres) check(p, "a marker");
  for (const auto& g : f.glyphs) check(g.position, "a glyph");
  for (const auto& l : f.labels) check(l.position, "the label '" + l.text + "'");
  return {outside, first};
}

/// Counts VTK's warnings and errors (VTK prints them on stderr otherwise).
class CountingOutput : public vtkOutputWindow {
 public:
  static CountingOutput* New();
  vtkTypeMacro(CountingOutput, vtkOutputWindow)
  void DisplayText(const char* text) override { texts.emplace_back(text ? text : ""); }
  std::vector<std::string> texts;
};
vtkStandardNewMacro(CountingOutput);

}  // namespace

class ViewTest : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    window_ = shownWindow();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() { closeWindow(window_); }

  void theS3CameraFollowsTheProjectionAndTheArc() {
    QVERIFY(window_->openScene(lesson("lerp-vs-slerp")));
    gui::ViewWidget* s3 = s3View();
    QVERIFY(drawn({s3}));
    // A key dragged first: the drag holds the camera, the next change of the scene frames afresh.
    dragKey(*s3, 1, QPoint(15, -10));
    for (const char* projection : {"hopf", "log-ball", "hemisphere", "stereographic"}) {
      window_->document().apply(app::SetProjection{projectionNames().parse(projection)});
      QVERIFY(drawn({s3}));
      const auto [outside, first] = outsideTheView(*s3);
      QVERIFY2(outside == 0, qPrintable(QString("%1: %2 points off the view, first %3").arg(projection).arg(outside).arg(first.c_str())));
    }
    window_->document().apply(app::SetArc{Arc::Longest});
    QVERIFY(drawn({s3}));
    const auto [outside, first] = outsideTheView(*s3);
    QVERIFY2(outside == 0, qPrintable(QString("the long way: %1 points off the view, first %2").arg(outside).arg(first.c_str())));
  }

  void theStudentsCameraIsKeptAcrossAProjectionChangeUntilReset() {
    QVERIFY(window_->openScene(lesson("lerp-vs-slerp")));
    gui::ViewWidget* s3 = s3View();
    QVERIFY(drawn({s3}));
    const viz::CameraSpec framed = s3->camera();
    // An orbit: a drag from an empty corner of the plot.
    const double ratio = s3->devicePixelRatioF();
    const viz::Rect plot = s3->layout().plot;
    const QPoint corner(int((plot.x + 12) / ratio), int((plot.bottom() - 12) / ratio));
    QWindow* surface = s3->embeddedOpenGLWindow();
    QTest::mousePress(surface, Qt::LeftButton, Qt::NoModifier, corner);
    for (int step = 1; step <= 4; ++step) QTest::mouseMove(surface, corner + QPoint(15 * step, -8 * step));
    QTest::mouseRelease(surface, Qt::LeftButton, Qt::NoModifier, corner + QPoint(60, -32));
    QVERIFY(drawn({s3}));
    const viz::CameraSpec orbited = s3->camera();
    QVERIFY((orbited.direction - framed.direction).norm() > 1e-3);
    window_->document().apply(app::SetProjection{ProjectionKind::Hopf});
    QVERIFY(drawn({s3}));
    const viz::CameraSpec kept = s3->camera();
    QVERIFY((kept.direction - orbited.direction).norm() < 1e-9);
    QVERIFY((kept.focalPoint - orbited.focalPoint).norm() < 1e-9);
    QVERIFY(std::abs(kept.halfHeight - orbited.halfHeight) < 1e-9);
    // View > Reset cameras frames everything drawn.
    QAction* reset = nullptr;
    for (QAction* a : window_->findChildren<QAction*>()) {
      if (a->text() == "&Reset cameras") reset = a;
    }
    QVERIFY(reset);
    reset->trigger();
    QVERIFY(drawn({s3}));
    QVERIFY((s3->camera().direction - orbited.direction).norm() > 1e-3);
    const auto [outside, first] = outsideTheView(*s3);
    QVERIFY2(outside == 0, qPrintable(QString("after Reset: %1 points off the view, first %2").arg(outside).arg(first.c_str())));
  }

  void afterATurnIn4DTheArrowNamesWhatIsAtInfinity() {
    QVERIFY(window_->openScene(lesson("default")));
    gui::ViewWidget* s3 = s3View();
    QVERIFY(drawn({s3}));
    auto atInfinity = [&] {
      std::vector<std::string> names;
      for (const auto& l : s3->figure().labels) {
        if (l.text.find("∞") != std::string::npos) names.push_back(l.text);
      }
      return names;
    };
    QCOMPARE(atInfinity(), std::vector<std::string>{"−1 (at ∞)"});
    const QPoint centre(s3->width() / 2, s3->height() / 2 + 40);
    QWindow* surface = s3->embeddedOpenGLWindow();
    QTest::mousePress(surface, Qt::LeftButton, Qt::ShiftModifier, centre);
    QTest::mouseMove(surface, centre + QPoint(60, 0));
    QTest::mouseRelease(surface, Qt::LeftButton, Qt::ShiftModifier, centre + QPoint(60, 0));
    QVERIFY(drawn({s3}));
    const Quaternion<double> pole = window_->document().scene().projection.pole;
    const std::vector<std::string> names = atInfinity();
    QCOMPARE(names.size(), std::size_t(1));
    QVERIFY2(names[0] != "−1 (at ∞)", names[0].c_str());
    // The pole is what is at infinity now, named by its largest part (the real part, near −1).
    char w[16];
    std::snprintf(w, sizeof w, "%.2f", std::abs(pole.w()));
    QVERIFY2(names[0].find(std::string(pole.w() < 0 ? "−" : "") + w) == 0, names[0].c_str());
    for (const auto& note : s3->figure().notes) QVERIFY2(note.find("−1") == std::string::npos, note.c_str());
  }

  void aKeyDraggedInTheHopfViewStaysUnderThePointer() {
    QVERIFY(window_->openScene(lesson("lerp-vs-slerp")));
    window_->document().apply(app::SetProjection{ProjectionKind::Hopf});
    gui::ViewWidget* s3 = s3View();
    QVERIFY(drawn({s3}));
    const viz::PageGlyph grabbed = keyGlyph(*s3, 1);
    const double ratio = s3->devicePixelRatioF();
    const QPoint moved(40, -25);
    dragKey(*s3, 1, moved);
    QVERIFY(drawn({s3}));
    // The key's circle is where the pointer took it, within a pixel.
    const viz::PageGlyph now = keyGlyph(*s3, 1);
    const double missed = std::hypot(now.x - (grabbed.x + moved.x() * ratio), now.y - (grabbed.y + moved.y() * ratio));
    QVERIFY2(missed < 1 * ratio, qPrintable(QString("the key is %1 px from the pointer").arg(missed)));
    // Off the sphere's outline no rotation is there: the drag says so, and the key stays.
    const std::string before = window_->document().scene().keys[1].text;
    QSignalSpy refused(s3, &gui::ViewWidget::keyDragRefused);
    const viz::PageGlyph at = keyGlyph(*s3, 1);
    const QPoint start(int(std::lround(at.x / ratio)), int(std::lround(at.y / ratio)));
    QWindow* surface = s3->embeddedOpenGLWindow();
    const double sphere = s3->layout().plot.height / (2 * s3->camera().halfHeight) / ratio;  // points per unit
    const viz::ScreenProjection project(s3->camera(), s3->layout().plot);
    const auto centre = project(viz::Point::Zero());
    // Straight out from the sphere's centre through the key, past the outline.
    const QPointF away = QPointF(at.x - centre.x, at.y - centre.y) / std::max(1e-9, std::hypot(at.x - centre.x, at.y - centre.y));
    const QPoint outside = (QPointF(centre.x, centre.y) / ratio + away * 1.15 * sphere).toPoint();
    QVERIFY(s3->rect().contains(outside));
    QTest::mousePress(surface, Qt::LeftButton, Qt::NoModifier, start);
    QTest::mouseMove(surface, outside);
    QTest::mouseRelease(surface, Qt::LeftButton, Qt::NoModifier, outside);
    QVERIFY(refused.count() >= 1);
    QVERIFY(refused.first().at(0).toString().contains("sphere"));
    QCOMPARE(window_->document().scene().keys[1].text, before);
  }

  void aViewsTextIsTheWindowsTextAtAnySize() {
    QVERIFY(window_->openScene(lesson("lerp-vs-slerp")));
    std::map<std::pair<int, int>, std::vector<double>> sizes;
    for (const auto& [w, h] : {std::pair{500, 400}, {1500, 1200}}) {
      gui::ViewWidget view(ViewKind::S3);
      view.resize(w, h);
      view.QWidget::show();
      view.show(window_->document().sampled(), 0.25, viz::Theme::light());
      QVERIFY(QTest::qWaitForWindowExposed(&view));
      QVERIFY(drawn({&view}));
      QCOMPARE(view.layout().height, int(h * view.devicePixelRatioF()));
      std::set<double> distinct;
      for (const auto& t : view.layout().texts) distinct.insert(std::round(t.size * 100) / 100);
      sizes[{w, h}] = {distinct.begin(), distinct.end()};
      // The window's font, in device pixels: the body text is that size, the title larger.
      const double font = QFontInfo(view.font()).pixelSize() * view.devicePixelRatioF();
      QVERIFY2(std::any_of(distinct.begin(), distinct.end(), [&](double s) { return std::abs(s - font) < 0.6; }), qPrintable(QString::number(font)));
      QVERIFY(*distinct.rbegin() <= 1.5 * font);
    }
    const auto small = sizes[std::pair{500, 400}], large = sizes[std::pair{1500, 1200}];
    QCOMPARE(small, large);
  }

  void startingTheWindowPrintsNoVtkWarning() {
    vtkNew<CountingOutput> output;
    vtkOutputWindow::SetInstance(output);
    {
      gui::MainWindow window;
      window.resize(1200, 800);
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      QVERIFY(window.openScene(lesson("default")));
      gui::ViewWidget* s3 = window.view(ViewKind::S3);
      QVERIFY(drawn({s3}));
      // The pointer over the views, and a key VTK's style reads ('r' resets its camera).
      QWindow* surface = s3->embeddedOpenGLWindow();
      QTest::mouseMove(surface, QPoint(s3->width() / 2, s3->height() / 2));
      QTest::keyClick(surface, Qt::Key_R);
      QVERIFY(drawn({s3}));
      window.document().undoStack()->setClean();
    }
    vtkOutputWindow::SetInstance(nullptr);
    std::string all;
    for (const auto& t : output->texts) all += t + "\n";
    QVERIFY2(output->texts.empty(), all.c_str());
  }

 private:
  gui::ViewWidget* s3View() {
    window_->findChild<QDockWidget*>("view-s3")->raise();
    gui::ViewWidget* s3 = window_->view(ViewKind::S3);
    return s3;
  }
  static viz::PageGlyph keyGlyph(const gui::ViewWidget& view, int key) {
    for (const auto& g : view.layout().glyphs) {
      if (g.key == key) return g;
    }
    return {};
  }
  /// Drags key `key`'s circle by `by` points.
  static void dragKey(gui::ViewWidget& view, int key, const QPoint& by) {
    const viz::PageGlyph g = keyGlyph(view, key);
    const double ratio = view.devicePixelRatioF();
    const QPoint start(int(std::lround(g.x / ratio)), int(std::lround(g.y / ratio)));
    QWindow* surface = view.embeddedOpenGLWindow();
    QTest::mousePress(surface, Qt::LeftButton, Qt::NoModifier, start);
    QTest::mouseMove(surface, start + by / 2);
    QTest::mouseMove(surface, start + by);
    QTest::mouseRelease(surface, Qt::LeftButton, Qt::NoModifier, start + by);
  }
  std::unique_ptr<gui::MainWindow> window_;
};

QUATVIZ_GUI_TEST(ViewTest)

#include "view_test.moc"
