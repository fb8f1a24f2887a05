// The frame-cost benchmark's floor: the least a Qt + VTK window can do to draw the default
// window's two views -- two native VTK views made as the window makes them (QVTKOpenGLStereoWidget
// with a vtkGenericOpenGLRenderWindow, QVTKOpenGLStereoWidget::defaultFormat(), no multisampling),
// of the sizes of the window's two views (--sizes, from gui_bench --view-sizes; by default the
// 538x711 and 520x663 of an earlier layout), one sphere each. A frame is timed as gui_bench times a time step: both views rendered, then the events
// handled, until both have drawn. Prints the views' sizes and the median and 95th percentile;
// with --samples, every frame's time (ms), one a line, for scripts/bench-gui.sh.
//   bare_qt_window [--samples] [--sizes W1xH1,W2xH2] [FRAMES]     (default 300 frames)
#include "sphere_renderer.hpp"
#include <cstdio>
#include <QApplication>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QSurfaceFormat>
#include <QTest>
#include <QVTKOpenGLStereoWidget.h>
#include <QWidget>
#include <QWindow>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

/// The value below which a fraction `q` of the sorted values lie.
double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * double(v.size())))];
}

struct View {
  QVTKOpenGLStereoWidget* widget;
  vtkGenericOpenGLRenderWindow* window;
  vtkRenderer* renderer;
};

/// A view as the window's views are made, of `width` x `height` pixels, with one sphere.
View makeView(QWidget* parent, int width, int height) {
  auto* widget = new QVTKOpenGLStereoWidget(parent);
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  widget->setRenderWindow(window);
  window->SetMultiSamples(0);
  vtkSmartPointer<vtkRenderer> renderer = sphereRenderer(32);
  window->AddRenderer(renderer);
  widget->setFixedSize(width, height);
  return {widget, window, renderer};
}

}  // namespace

int main(int argc, char** argv) {
  bool samples = false;
  int frames = 300;
  int sizes[2][2] = {{538, 711}, {520, 663}};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--samples") samples = true;
    else if (arg == "--sizes" && i + 1 < argc) {
      // The window's two views as gui_bench --view-sizes measures them: W1xH1,W2xH2.
      if (std::sscanf(argv[++i], "%dx%d,%dx%d", &sizes[0][0], &sizes[0][1], &sizes[1][0], &sizes[1][1]) != 4) return 2;
    } else frames = std::max(1, std::atoi(argv[i]));
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLStereoWidget::defaultFormat());
  QApplication app(argc, argv);
  QWidget top;
  auto* layout = new QHBoxLayout(&top);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  const View views[2] = {makeView(&top, sizes[0][0], sizes[0][1]), makeView(&top, sizes[1][0], sizes[1][1])};
  for (const View& v : views) layout->addWidget(v.widget, 0, Qt::AlignTop);
  top.show();
  if (!QTest::qWaitForWindowExposed(&top)) return 1;
  for (const View& v : views) {
    QWindow* surface = v.widget->embeddedOpenGLWindow();
    if (!QTest::qWaitFor([surface] { return surface->isExposed(); })) return 1;
  }
  // Count the frames VTK draws, to be sure each measured frame includes both views' drawing.
  int drawn = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&drawn);
  counter->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  for (const View& v : views) v.window->AddObserver(vtkCommand::EndEvent, counter);
  auto frame = [&views] {
    for (const View& v : views) {
      // Something new to draw, as a time step has.
      v.renderer->GetActiveCamera()->Azimuth(1);
      v.window->Render();
    }
    QApplication::processEvents();
  };
  for (int i = 0; i < 20; ++i) frame();  // settled: shaders compiled, buffers made
  const int before = drawn;
  std::vector<double> times;
  QElapsedTimer timer;
  for (int i = 0; i < frames; ++i) {
    timer.start();
    frame();
    times.push_back(timer.nsecsElapsed() / 1e6);
  }
  if (samples) {
    for (double t : times) std::cout << t << '\n';
    return 0;
  }
  std::cout << "bare Qt + VTK window: views " << views[0].window->GetSize()[0] << "x" << views[0].window->GetSize()[1] << " and "
            << views[1].window->GetSize()[0] << "x" << views[1].window->GetSize()[1] << " drawn, " << drawn - before << " frames for "
            << frames << " (2 views each)\n"
            << "frame (both views drawn): median " << percentile(times, 0.5) << " ms, 95th percentile " << percentile(times, 0.95)
            << " ms\n";
  return 0;
}
