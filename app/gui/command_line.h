#pragma once
// semgrasp-app's command line, apart from the shell (main.cpp) so a test can run it on a real
// window: the options as --help prints them, what they hold once parsed, and what they ask of the
// window, in the order a person would do it by hand (open the files, pick the target, turn it by
// the yaw, close the hand, plan).
#include <QString>
#include <QStringList>
#include <optional>

class QCommandLineParser;

namespace semgrasp::app {

class MainWindow;

struct CommandLine {
  QStringList files;     // maps (.sgmap), object names or mesh files, opened in turn
  QString target;        // --target: any key MainWindow::setPlanTarget takes; empty when not given
  std::optional<double> yawDeg;  // --yaw: the planning panel's yaw, folded into [0, 360)
  QString task;          // --plan: the task planned once everything is loaded; empty when not given
  bool closeHand = false;  // --close
  QString screenshot;    // --screenshot: the PNG the window is saved to before quitting; empty when not given
  bool headless() const { return !screenshot.isEmpty(); }  // a scripted run: it stops at the first failure
};

// The app's description, positional files and options on `cli`, as --help prints them.
void describeCommandLine(QCommandLineParser& cli);
// The options `cli` has parsed (process or parse). False with `error` set on a value that cannot
// be used: a --yaw that is not a finite number of degrees, --plan without --target.
bool readCommandLine(const QCommandLineParser& cli, CommandLine* out, QString* error);
// What the command line asks of the window (shown meanwhile), the plan only started. Returns 0 to
// go on, else the exit code: a headless run stops at the first file or target that fails (1); a
// person's run says so on stderr and goes on. Errors go to stderr, prefixed "semgrasp-app: ".
int startFromCommandLine(MainWindow& window, const CommandLine& line);

// A yaw as the planning panel holds it: folded into [0, 360) and rounded to its tenth of a degree.
double panelYawDeg(double yawDeg);

}  // namespace semgrasp::app
