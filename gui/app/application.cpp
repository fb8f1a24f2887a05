#include "application.hpp"

#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QSurfaceFormat>
#include <QVTKOpenGLStereoWidget.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "cli/cli.hpp"
#include "main_window.hpp"
#include "x_display.hpp"

namespace quatviz::gui {

Application::Application(int& argc, char** argv) : QApplication(argc, argv) {}

namespace {
/// A value the wheel would change: a combo box, a spin box, a slider.
bool wheelChangesValue(const QObject* object) {
  return qobject_cast<const QComboBox*>(object) || qobject_cast<const QAbstractSpinBox*>(object) || qobject_cast<const QAbstractSlider*>(object);
}
}  // namespace

bool Application::notify(QObject* receiver, QEvent* event) {
  // The wheel scrolls the panel under it; it changes a value only in a control the student has
  // clicked or tabbed into (no projection switched by scrolling past it). Such controls take
  // focus by click or tab, never by the wheel.
  if (event->type() == QEvent::Polish && wheelChangesValue(receiver)) {
    auto* widget = static_cast<QWidget*>(receiver);
    if (widget->focusPolicy() == Qt::WheelFocus) widget->setFocusPolicy(Qt::StrongFocus);
  }
  if (event->type() == QEvent::Wheel && wheelChangesValue(receiver) && !static_cast<QWidget*>(receiver)->hasFocus()) {
    QWidget* parent = static_cast<QWidget*>(receiver)->parentWidget();
    return parent ? notify(parent, event) : true;
  }
  QString message;
  try {
    return QApplication::notify(receiver, event);
  } catch (const std::exception& e) {
    message = QString::fromStdString(e.what());
  } catch (...) {
    message = "unexpected error";
  }
  if (handler_) handler_(message);
  else std::cerr << "quatviz: " << message.toStdString() << '\n';
  return false;
}

void prepareApplication() {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLStereoWidget::defaultFormat());
  QCoreApplication::setOrganizationName("quatviz");
  QCoreApplication::setApplicationName("quatviz");
}

int runApplication(int argc, char** argv) {
  if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
    std::cerr << "quatviz: unknown command '" << argv[1] << "' (try quatviz --help)\n";
    return cli::kExitBadInput;
  }
  std::error_code missing;
  if (argc == 2 && !std::filesystem::exists(argv[1], missing)) {
    const std::string nearest = cli::nearestCommand(argv[1]);
    std::cerr << "quatviz: '" << argv[1] << "' is neither a command nor a scene file ("
              << (nearest.empty() ? "try quatviz --help" : "did you mean quatviz " + nearest + "?") << ")\n";
    return cli::kExitBadInput;
  }
  const char* display = std::getenv("DISPLAY");
  const bool wayland = std::getenv("WAYLAND_DISPLAY") != nullptr;
  if ((!display || !*display) && !wayland) {
    std::cerr << "quatviz: no display to open the window on (DISPLAY is not set); figures need none: "
                 "quatviz render SCENE -o FIGURE.svg, or xvfb-run -a quatviz render ... for PNG\n";
    return cli::kExitUnavailable;
  }
  // Qt aborts with a page of text when it cannot reach the X server: try it first.
  if (display && *display && !wayland) {
    if (!canOpenXDisplay()) {
      std::cerr << "quatviz: cannot open the X display '" << display
                << "' (is an X server running there?); figures need none: quatviz render SCENE -o FIGURE.svg\n";
      return cli::kExitUnavailable;
    }
  }
  prepareApplication();
  Application app(argc, argv);
  MainWindow window;
  if (argc == 2) {
    if (!window.openScene(QString::fromLocal8Bit(argv[1]))) {
      std::cerr << "quatviz: " << window.lastError().toStdString() << '\n';
      return cli::kExitBadInput;
    }
  } else {
    window.openDefaultScene();
  }
  window.show();
  return app.exec();
}

}  // namespace quatviz::gui
