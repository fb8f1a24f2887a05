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
  // The test functions named on the command line run in the classes that have them, each class
  // given only its own (QTest refuses a name it does not know); other arguments go to every class.
  std::vector<std::unique_ptr<QObject>> tests;
  for (const auto& make : quatviz::gui_test::testClasses()) tests.push_back(make());
  auto functionsOf = [](const QObject& test) {
    QStringList names;
    const QMetaObject* meta = test.metaObject();
    for (int m = meta->methodOffset(); m < meta->methodCount(); ++m) names << QString::fromLatin1(meta->method(m).name());
    return names;
  };
  QStringList everyFunction;
  for (const auto& test : tests) everyFunction << functionsOf(*test);
  const auto named = [&](const char* arg) { return everyFunction.contains(QString(arg).section(':', 0, 0)); };
  bool anyNamed = false;
  for (int i = 1; i < argc; ++i) anyNamed = anyNamed || named(argv[i]);
  int failed = 0;
  for (const auto& test : tests) {
    const QStringList own = functionsOf(*test);
    std::vector<char*> args{argv[0]};
    bool mine = false;
    for (int i = 1; i < argc; ++i) {
      if (!named(argv[i])) args.push_back(argv[i]);
      else if (own.contains(QString(argv[i]).section(':', 0, 0))) args.push_back(argv[i]), mine = true;
    }
    if (anyNamed && !mine) continue;
    failed += QTest::qExec(test.get(), static_cast<int>(args.size()), args.data());
  }
  return failed;
}
