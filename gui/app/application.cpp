#include "application.hpp"

#include <QApplication>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>

#include <cstdlib>
#include <iostream>

#include "main_window.hpp"

namespace quatviz::gui {

void prepareApplication() {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QCoreApplication::setOrganizationName("quatviz");
  QCoreApplication::setApplicationName("quatviz");
}

int runApplication(int argc, char** argv) {
  const char* display = std::getenv("DISPLAY");
  if ((!display || !*display) && !std::getenv("WAYLAND_DISPLAY")) {
    std::cerr << "quatviz: no display to open the window on (DISPLAY is not set); figures need none: "
                 "quatviz render SCENE -o FIGURE.svg, or xvfb-run -a quatviz render ... for PNG\n";
    return 2;
  }
  if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
    std::cerr << "quatviz: unknown command '" << argv[1] << "' (try quatviz --help)\n";
    return 2;
  }
  prepareApplication();
  QApplication app(argc, argv);
  MainWindow window;
  if (argc == 2) {
    if (!window.openScene(QString::fromLocal8Bit(argv[1]))) {
      std::cerr << "quatviz: " << window.lastError().toStdString() << '\n';
      return 2;
    }
  } else {
    window.openDefaultScene();
  }
  window.show();
  return app.exec();
}

}  // namespace quatviz::gui
