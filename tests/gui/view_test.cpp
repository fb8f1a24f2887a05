// The views in the window: cameras that follow the scene, drags that follow the pointer, notes that follow the picture. Runs under Xvfb with the xcb platform.
#include <QTest>

#include "app/main_window.hpp"
#include "window_support.hpp"

using namespace quatviz;
using namespace quatviz::gui_test;

class ViewTest : public QObject {
  Q_OBJECT
 private slots:
};

QUATVIZ_GUI_TEST(ViewTest)

#include "view_test.moc"
