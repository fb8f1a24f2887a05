// Writes a screenshot of the main window on a scene (the README's pictures):
//   gui_screenshot SCENE OUT.png [WIDTHxHEIGHT]
#include <QApplication>
#include <QTest>

#include <iostream>

#include "app/application.hpp"
#include "app/main_window.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: gui_screenshot SCENE OUT.png [WIDTHxHEIGHT]\n";
    return 2;
  }
  quatviz::gui::prepareApplication();
  QCoreApplication::setApplicationName("quatviz-screenshot");  // its own settings, not the user's
  QApplication app(argc, argv);
  quatviz::gui::MainWindow window;
  int width = 1600, height = 1000;
  if (argc > 3) std::sscanf(argv[3], "%dx%d", &width, &height);
  window.resize(width, height);
  if (!window.openScene(argv[1])) {
    std::cerr << window.lastError().toStdString() << '\n';
    return 2;
  }
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) return 1;
  QTest::qWait(300);
  if (!window.capture().save(argv[2])) {
    std::cerr << "cannot write " << argv[2] << '\n';
    return 1;
  }
  std::cout << argv[2] << '\n';
  return 0;
}
