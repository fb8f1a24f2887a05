// Responsiveness of the window, with 8 methods x 256 samples in the default window: a time step
// (the slider moved) and a key edit, each until every visible view has drawn its frame; playback
// of the whole motion at 1x by the wall clock; and, with --startup, the wall-clock time (ns
// since the epoch) when the first frame of every visible view is drawn, for scripts/bench-gui.sh
// to subtract the time it started the process. Run under Xvfb (scripts/bench-gui.sh).
// With --samples, every measured time instead (ms), one a line after its measure's name ("step",
// "edit", "drag"), and the playback's seconds after "playback", for scripts/bench-gui.sh to pool
// over runs; --only step|edit|drag measures that alone and prints nothing (for a profiler).
//   gui_bench [--startup | --samples] [--only step|edit|drag]
#include <QApplication>
#include <QElapsedTimer>
#include <QTest>
#include <QWindow>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <vector>

#include "app/application.hpp"
#include "app/main_window.hpp"
#include "app/view_widget.hpp"
#include "quatviz/viz/views.hpp"

namespace {
constexpr const char* kScene = R"({"name": "eight methods", "keys": [
  {"rotation": "axis-angle:0,0,1,0"}, {"rotation": "axis-angle:1,2,2,150"}],
  "methods": ["lerp", "nlerp", "slerp", "slerp-power", "axis-angle", "euler:XYZ", "fixed:XYZ", "matrix"],
  "steps": 255})";

/// The value below which a fraction `q` of the sorted values lie.
double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * double(v.size())))];
}
}  // namespace

int main(int argc, char** argv) {
  bool startup = false, samples = false, viewSizes = false;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--startup") startup = true;
    else if (arg == "--samples") samples = true;
    else if (arg == "--view-sizes") viewSizes = true;
    else if (arg == "--only" && i + 1 < argc) only = argv[++i];
    else {
      std::cerr << "usage: gui_bench [--startup | --samples | --view-sizes] [--only step|edit|drag]\n";
      return 2;
    }
  }
  auto measured = [&only](const char* what) { return only.empty() || only == what; };
  quatviz::gui::prepareApplication();
  QCoreApplication::setApplicationName("quatviz-bench");
  quatviz::gui::Application app(argc, argv);
  quatviz::gui::MainWindow window;
  window.openDefaultScene();
  window.show();
  // The main view draws its first frame as the window is shown, the docked views right after;
  // a frame is on the screen once the view's own window is exposed.
  auto epochNs = [] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  };
  if (!QTest::qWaitForWindowExposed(&window)) return 1;
  QWindow* mainSurface = window.view(quatviz::ViewKind::S3)->embeddedOpenGLWindow();
  if (!QTest::qWaitFor([mainSurface] { return mainSurface->isExposed(); })) return 1;
  const long long firstFrame = epochNs();
  // The scene's second view, in front of the docks. (Made now if its turn has not come yet; a
  // visible view draws as it is made.)
  QWindow* bodySurface = window.view(window.document().scene().views.at(1))->embeddedOpenGLWindow();
  if (!QTest::qWaitFor([bodySurface] { return bodySurface->isExposed(); })) return 1;
  const long long everyView = epochNs();
  if (startup) {
    // The first frame, then every visible view drawn.
    std::cout << firstFrame << '\n' << everyView << '\n';
    window.document().undoStack()->setClean();
    return 0;
  }
  window.document().openText(kScene, "bench");
  // Timed from the views at rest at their sizes, their smooth frames drawn.
  auto* s3View = window.view(quatviz::ViewKind::S3);
  auto* bodyView = window.view(quatviz::ViewKind::Body);
  if (!QTest::qWaitFor([s3View, bodyView] { return s3View->isResting() && bodyView->isResting(); }, 10000)) return 1;
  if (viewSizes) {
    // The sizes the floor's bare window gives its two views.
    const int* a = s3View->renderWindow()->GetSize();
    const int* b = bodyView->renderWindow()->GetSize();
    std::cout << a[0] << 'x' << a[1] << ',' << b[0] << 'x' << b[1] << '\n';
    window.document().undoStack()->setClean();
    return 0;
  }
  // Count the frames VTK draws, to be sure each measured step includes its drawing.
  int frames = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&frames);
  counter->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  for (auto kind : {quatviz::ViewKind::S3, quatviz::ViewKind::Body}) {
    window.view(kind)->renderWindow()->AddObserver(vtkCommand::EndEvent, counter);
  }
  constexpr int kSteps = 200, kEdits = 60;
  std::vector<double> step, edit;
  QElapsedTimer timer;
  for (int i = 0; i < kSteps && measured("step"); ++i) {
    timer.start();
    window.setTime(0.0025 + 0.005 * i);
    QApplication::processEvents();
    step.push_back(timer.nsecsElapsed() / 1e6);
  }
  const int stepFrames = frames;
  for (int i = 0; i < kEdits && measured("edit"); ++i) {
    timer.start();
    window.document().apply(quatviz::app::SetKeyRotation::fromText(1, "axis-angle:1,2,2," + std::to_string(120 + i)));
    QApplication::processEvents();
    edit.push_back(timer.nsecsElapsed() / 1e6);
  }
  const int editFrames = frames - stepFrames;

  // A key dragged on the S^3 view: each pointer move, until every view has drawn the key there.
  std::vector<double> drag;
  int dragFrames = 0;
  {
    auto* view = window.view(quatviz::ViewKind::S3);
    const quatviz::viz::PageGlyph* key = nullptr;
    for (const auto& g : view->layout().glyphs) {
      if (g.key == 1) key = &g;
    }
    if (key && measured("drag")) {
      const double ratio = view->devicePixelRatioF();
      const QPoint start(int(key->x / ratio), int(key->y / ratio));
      QWindow* surface = view->embeddedOpenGLWindow();
      const int before = frames;
      QTest::mousePress(surface, Qt::LeftButton, Qt::NoModifier, start);
      for (int i = 1; i <= kEdits; ++i) {
        timer.start();
        QTest::mouseMove(surface, start + QPoint(i % 30, -(i % 20)));
        QApplication::processEvents();
        drag.push_back(timer.nsecsElapsed() / 1e6);
      }
      QTest::mouseRelease(surface, Qt::LeftButton, Qt::NoModifier, start);
      dragFrames = frames - before;
    }
  }

  if (!only.empty()) {
    window.document().undoStack()->setClean();
    return 0;
  }

  // Playback of the whole motion at 1x: stated as 4 s, timed by the wall clock.
  window.setTime(0);
  QElapsedTimer playback;
  playback.start();
  window.play();
  while (window.isPlaying()) QApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
  const double played = playback.nsecsElapsed() * 1e-9;
  if (samples) {
    for (const auto& [name, times] : {std::pair{"step", &step}, {"edit", &edit}, {"drag", &drag}}) {
      std::cout << name << '\n';
      for (double t : *times) std::cout << t << '\n';
    }
    std::cout << "playback\n" << played << '\n';
    window.document().undoStack()->setClean();
    return 0;
  }

  auto* s3 = window.view(quatviz::ViewKind::S3);
  auto* body = window.view(quatviz::ViewKind::Body);
  const int* s3Size = s3->renderWindow()->GetSize();
  const int* bodySize = body->renderWindow()->GetSize();
  std::cout << "8 methods x 256 samples, window " << window.width() << "x" << window.height() << ", S3 view " << s3Size[0]
            << "x" << s3Size[1] << " and body view " << bodySize[0] << "x" << bodySize[1] << " drawn\n"
            << "frames drawn: " << stepFrames << " for " << kSteps << " time steps, " << editFrames << " for " << kEdits
            << " edits (2 views each)\n"
            << "time step -> frame: median " << percentile(step, 0.5) << " ms, 95th percentile " << percentile(step, 0.95)
            << " ms\n"
            << "key edit  -> frame: median " << percentile(edit, 0.5) << " ms, 95th percentile " << percentile(edit, 0.95)
            << " ms\n"
            << "key drag on S3, a pointer move -> frame: median " << (drag.empty() ? 0.0 : percentile(drag, 0.5)) << " ms ("
            << (drag.empty() ? 0.0 : 1000 / percentile(drag, 0.5)) << " frames/s), 95th percentile " << (drag.empty() ? 0.0 : percentile(drag, 0.95))
            << " ms, " << dragFrames << " frames drawn\n"
            << "playback of the 4 s motion at 1x: " << played << " s\n";
  window.document().undoStack()->setClean();
  return 0;
}
