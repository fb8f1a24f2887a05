// Runs every QTest class of the window's tests (QUATVIZ_GUI_TEST), one after another, in one
// application. Arguments are QTest's; a test function named on the command line runs in the
// class that has it.
#include <QStandardPaths>
#include <QTest>

#include "app/application.hpp"
#include "window_support.hpp"

int main(int argc, char** argv) {
  quatviz::gui::prepareApplication();
  QStandardPaths::setTestModeEnabled(true);  // settings of its own, never the user's
  QCoreApplication::setApplicationName("quatviz-test");
  quatviz::gui::Application app(argc, argv);
  // The test functions named on the command line (the arguments that are not options).
  QStringList wanted;
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') wanted << QString(argv[i]).section(':', 0, 0);
  }
  int failed = 0;
  for (const auto& make : quatviz::gui_test::testClasses()) {
    const std::unique_ptr<QObject> test = make();
    if (!wanted.isEmpty()) {
      const QMetaObject* meta = test->metaObject();
      bool has = false;
      for (int m = meta->methodOffset(); m < meta->methodCount(); ++m) {
        has = has || wanted.contains(QString::fromLatin1(meta->method(m).name()));
      }
      if (!has) continue;
    }
    failed += QTest::qExec(test.get(), argc, argv);
  }
  return failed;
}
