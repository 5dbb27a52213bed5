// semgrasp-app: the desktop application. A thin shell: parses the command line
// (app/gui/command_line.h), builds the main window and hands it what the command line asks, and
// with --screenshot PNG saves the window once everything is loaded and drawn, then quits (so
// scripts and tests can look at it).
#include <QApplication>
#include <QCommandLineParser>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <cstdio>

#include "app/gui/command_line.h"
#include "app/gui/main_window.h"
#include "core/common/error.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("SemGrasp");
  QApplication::setOrganizationName("SemGrasp");
  QCommandLineParser cli;
  semgrasp::app::describeCommandLine(cli);
  cli.process(app);
  semgrasp::app::CommandLine line;
  QString error;
  if (!semgrasp::app::readCommandLine(cli, &line, &error)) {
    std::fprintf(stderr, "semgrasp-app: %s\n", error.toLocal8Bit().constData());
    return 2;
  }
  std::shared_ptr<const semgrasp::HandModel> hand;
  try {
    hand = semgrasp::HandModel::loadDefault();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "semgrasp-app: %s\n", e.what());
    return 1;
  }
  // A scripted run neither reads nor changes the person's settings: its picture is the same every time.
  QTemporaryDir scratch;
  if (line.headless()) QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, scratch.path());
  semgrasp::app::MainWindow window(hand);
  if (const int code = semgrasp::app::startFromCommandLine(window, line)) return code;
  // Headless runs wait for the result so the screenshot shows it; otherwise the window is live.
  if (line.headless() && !line.task.isEmpty() && (!window.planSession()->waitForJob(600000) || !window.showResult(0))) {
    std::fprintf(stderr, "semgrasp-app: planning: %s\n", window.lastError().toLocal8Bit().constData());
    return 1;
  }
  if (line.headless()) {
    // After the first frames are on screen.
    QTimer::singleShot(500, &window, [&] {
      const bool ok = window.saveScreenshot(line.screenshot);
      if (!ok) std::fprintf(stderr, "semgrasp-app: %s\n", window.lastError().toLocal8Bit().constData());
      QApplication::exit(ok ? 0 : 1);
    });
  }
  return QApplication::exec();
}
