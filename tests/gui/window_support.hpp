#pragma once
// What the window's tests share: the lessons, waiting for views to be drawn or to rest (events,
// not a time), what a figure draws, and the registry that runs every test class in one program.
#include <QApplication>
#include <QObject>
#include <QTest>

#include <algorithm>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include <QUndoStack>

#include "app/main_window.hpp"
#include "app/view_widget.hpp"
#include "quatviz/viz/figure.hpp"

namespace quatviz::gui_test {

inline QString lesson(const char* name) { return QString(QUATVIZ_SCENE_DIR) + "/" + name + ".json"; }

/// The points the S3 view drew in a method's colour (its path lines).
/// The points of a method's path lines (not its ticks) in an S3 figure.
/// Where the figure draws method m's samples (its pickable samples, looked up by method).
inline std::vector<viz::Point> drawnSamples(const viz::Figure& f, const Method& m) {
  std::vector<viz::Point> points;
  const auto index = std::find(f.methods.begin(), f.methods.end(), m.name()) - f.methods.begin();
  for (const auto& s : f.samples) {
    if (s.method == int(index)) points.push_back(s.position);
  }
  return points;
}

/// The distance from p to the nearest line the figure draws.
inline double distanceToLines(const viz::Figure& f, const viz::Point& p) {
  double best = 1e300;
  for (const auto& line : f.lines) {
    for (std::size_t i = 0; i + 1 < line.points.size(); ++i) {
      const viz::Point d = line.points[i + 1] - line.points[i];
      const double s = d.squaredNorm() > 0 ? std::clamp((p - line.points[i]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
      best = std::min(best, (line.points[i] + d * s - p).norm());
    }
  }
  return best;
}

/// Waits until each view is on the screen with its last frame showing what it shows now, at its
/// present size (the docks settled): events, not a time.
inline bool drawn(std::initializer_list<gui::ViewWidget*> views) {
  // Whatever the last change posted (a layout, a resize, a view's first show) is handled first.
  QCoreApplication::sendPostedEvents();
  return QTest::qWaitFor([&] { return std::all_of(views.begin(), views.end(), [](gui::ViewWidget* v) { return v->isDrawn(); }); }, 10000);
}

/// Waits until each view rests: drawn, its smooth frame too, nothing more to draw, and handling
/// every pending event draws nothing more.
inline bool resting(const std::vector<gui::ViewWidget*>& views) {
  auto all = [&] { return std::all_of(views.begin(), views.end(), [](gui::ViewWidget* v) { return v->isResting(); }); };
  for (int round = 0; round < 100; ++round) {
    QCoreApplication::sendPostedEvents();
    if (!QTest::qWaitFor(all, 10000)) return false;
    int frames = 0;
    std::vector<QMetaObject::Connection> counted;
    for (gui::ViewWidget* v : views) counted.push_back(QObject::connect(v, &gui::ViewWidget::frameDrawn, [&frames] { ++frames; }));
    QCoreApplication::sendPostedEvents();
    QApplication::processEvents(QEventLoop::AllEvents, 50);
    for (const auto& c : counted) QObject::disconnect(c);
    if (frames == 0 && all()) return true;
  }
  return false;
}

inline std::string readFile(const QString& path) {
  std::ifstream in(path.toStdString(), std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}


/// A window as each test opens it: 1400 x 900, shown (wait for it to be exposed).
inline std::unique_ptr<gui::MainWindow> shownWindow() {
  auto window = std::make_unique<gui::MainWindow>();
  window->resize(1400, 900);
  window->show();
  return window;
}

/// Closes a test's window without the unsaved-changes prompt: nothing to save in a test.
inline void closeWindow(std::unique_ptr<gui::MainWindow>& window) {
  window->document().undoStack()->setClean();
  window.reset();
}

/// The test classes of the program, run in turn by its main.
inline std::vector<std::function<std::unique_ptr<QObject>()>>& testClasses() {
  static std::vector<std::function<std::unique_ptr<QObject>()>> classes;
  return classes;
}

struct RegisterTest {
  explicit RegisterTest(std::function<std::unique_ptr<QObject>()> make) { testClasses().push_back(std::move(make)); }
};

}  // namespace quatviz::gui_test

/// Adds a QTest class to the window's test program.
#define QUATVIZ_GUI_TEST(Class) \
  static const quatviz::gui_test::RegisterTest registered##Class{[] { return std::unique_ptr<QObject>(new Class); }};
