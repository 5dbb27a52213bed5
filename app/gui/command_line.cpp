#include "app/gui/command_line.h"

#include <QCommandLineParser>
#include <cmath>
#include <cstdio>

#include "app/gui/main_window.h"
#include "widgets/planning_panel.h"

namespace semgrasp::app {

namespace {

void complain(const QString& message) { std::fprintf(stderr, "semgrasp-app: %s\n", message.toLocal8Bit().constData()); }

}  // namespace

void describeCommandLine(QCommandLineParser& cli) {
  cli.setApplicationDescription("SemGrasp: author, plan and review semantic grasps on a Barrett hand");
  cli.addHelpOption();
  cli.addPositionalArgument("files", "maps (.sgmap, with their source object), bundled object names or mesh files to open");
  cli.addOption({"screenshot", "save the main window to PNG once loaded, then quit", "PNG"});
  cli.addOption({"close", "close the hand (auto-grasp) once the object is loaded"});
  cli.addOption({"target",
                 "a target to plan on, shown beside the source: a bundled or saved object's name, an object folder, an object.json or a mesh file",
                 "TARGET"});
  cli.addOption({"yaw", "turn the target about +z by DEG degrees before planning, as semgrasp plan --yaw (the planning panel's yaw)",
                 "DEG"});
  cli.addOption({"plan", "plan TASK on the target once loaded and show the best result", "TASK"});
}

double panelYawDeg(double yawDeg) {
  const double folded = std::fmod(yawDeg, 360.0);
  const double tenth = std::round(10.0 * (folded < 0.0 ? folded + 360.0 : folded)) / 10.0;
  return tenth >= 360.0 ? 0.0 : tenth;  // 359.96 rounds up to a whole turn
}

bool readCommandLine(const QCommandLineParser& cli, CommandLine* out, QString* error) {
  CommandLine line;
  line.files = cli.positionalArguments();
  line.target = cli.value("target");
  line.task = cli.value("plan");
  line.closeHand = cli.isSet("close");
  line.screenshot = cli.value("screenshot");
  if (cli.isSet("yaw")) {
    bool ok = false;
    const double yaw = cli.value("yaw").toDouble(&ok);
    if (!ok || !std::isfinite(yaw)) {
      *error = "--yaw: not a number of degrees: " + cli.value("yaw");
      return false;
    }
    line.yawDeg = panelYawDeg(yaw);
  }
  if (cli.isSet("plan") && !cli.isSet("target")) {
    *error = "--plan needs --target";
    return false;
  }
  *out = line;
  return true;
}

int startFromCommandLine(MainWindow& window, const CommandLine& line) {
  for (const QString& f : line.files)
    if (f.endsWith(".sgmap") ? window.openMap(f, line.headless()) : window.openObject(f, line.headless())) {
      if (!line.headless()) window.noteRecent(f);
    } else {
      complain(window.lastError());
      if (line.headless()) return 1;
    }
  if (!line.target.isEmpty() && !window.setPlanTarget(line.target)) {
    complain("--target: " + window.lastError());
    if (line.headless()) return 1;
  }
  // The box a person would turn: it turns the target beside the source and the plan's target.
  if (line.yawDeg) window.planningPanel()->setYawDeg(*line.yawDeg);
  window.show();
  if (line.closeHand) window.session()->close();  // the window says what closed in the status bar
  if (!line.task.isEmpty()) window.startPlanning(line.target, line.task);
  return 0;
}

}  // namespace semgrasp::app
