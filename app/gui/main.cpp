// semgrasp-app: the desktop application. A thin shell: parses the command line, builds the main
// window, opens the files given, and with --screenshot PNG saves the window once everything is
// loaded and drawn, then quits (so scripts and tests can look at it). --target picks a planning
// target (any object: a name, a folder, an object.json or a mesh; shown beside the source) and
// --plan TASK plans on it.
#include <QApplication>
#include <QCommandLineParser>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <cstdio>

#include "app/gui/main_window.h"
#include "core/common/error.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("SemGrasp");
  QApplication::setOrganizationName("SemGrasp");
  QCommandLineParser cli;
  cli.setApplicationDescription("SemGrasp: author, plan and review semantic grasps on a Barrett hand");
  cli.addHelpOption();
  cli.addPositionalArgument("files", "maps (.sgmap, with their source object), bundled object names or mesh files to open");
  QCommandLineOption screenshot("screenshot", "save the main window to PNG once loaded, then quit", "PNG");
  cli.addOption(screenshot);
  QCommandLineOption closeHand("close", "close the hand (auto-grasp) once the object is loaded");
  cli.addOption(closeHand);
  QCommandLineOption target("target", "a target to plan on, shown beside the source: a bundled or saved object's name, an object folder, an object.json or a mesh file", "TARGET");
  cli.addOption(target);
  QCommandLineOption plan("plan", "plan TASK on the target once loaded and show the best result", "TASK");
  cli.addOption(plan);
  cli.process(app);
  std::shared_ptr<const semgrasp::HandModel> hand;
  try {
    hand = semgrasp::HandModel::loadDefault();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "semgrasp-app: %s\n", e.what());
    return 1;
  }
  const bool headless = cli.isSet(screenshot);
  // A scripted run neither reads nor changes the person's settings: its picture is the same every time.
  QTemporaryDir scratch;
  if (headless) QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, scratch.path());
  semgrasp::app::MainWindow window(hand);
  for (const QString& f : cli.positionalArguments())
    if (f.endsWith(".sgmap") ? window.openMap(f, headless) : window.openObject(f, headless)) {
      if (!headless) window.noteRecent(f);
    } else {
      std::fprintf(stderr, "semgrasp-app: %s\n", window.lastError().toLocal8Bit().constData());
      if (headless) return 1;
    }
  if (cli.isSet(target) && !window.setPlanTarget(cli.value(target))) {
    std::fprintf(stderr, "semgrasp-app: --target: %s\n", window.lastError().toLocal8Bit().constData());
    if (headless) return 1;
  }
  window.show();
  if (cli.isSet(closeHand)) window.closeHand();
  if (cli.isSet(plan)) {
    if (!cli.isSet(target)) {
      std::fprintf(stderr, "semgrasp-app: --plan needs --target\n");
      return 2;
    }
    window.startPlanning(cli.value(target), cli.value(plan));
    // Headless runs wait for the result so the screenshot shows it; otherwise the window is live.
    if (headless && (!window.waitForPlanning(600000) || !window.showResult(0))) {
      std::fprintf(stderr, "semgrasp-app: planning: %s\n", window.lastError().toLocal8Bit().constData());
      return 1;
    }
  }
  if (headless) {
    // After the first frames are on screen.
    QTimer::singleShot(500, &window, [&] {
      const bool ok = window.saveScreenshot(cli.value(screenshot));
      if (!ok) std::fprintf(stderr, "semgrasp-app: %s\n", window.lastError().toLocal8Bit().constData());
      QApplication::exit(ok ? 0 : 1);
    });
  }
  return QApplication::exec();
}
