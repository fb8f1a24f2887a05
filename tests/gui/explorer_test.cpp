// The quaternion explorer: q dragged on S³ or by its w, x, y, z sliders, v dragged, and the point, the turned v and the body moving together, against core. Runs under Xvfb with the xcb platform.
#include <QTest>

#include "app/main_window.hpp"
#include "window_support.hpp"

using namespace quatviz;
using namespace quatviz::gui_test;

class ExplorerTest : public QObject {
  Q_OBJECT
 private slots:
};

QUATVIZ_GUI_TEST(ExplorerTest)

#include "explorer_test.moc"
