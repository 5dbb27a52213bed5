// semgrasp-app's command line (app/gui/command_line.h) on a real window: --yaw DEG turns the
// planning panel's yaw before --plan plans, so the plan is made on the target turned so, as
// `semgrasp plan --yaw` is; a folder or a bare mesh given with --target is planned and accepted;
// a --yaw that is no number, or --plan without --target, is refused before any window opens; and
// --help lists --yaw.
#include <gtest/gtest.h>

#include <QCommandLineParser>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QTest>
#include <sys/wait.h>

#include <cstdlib>
#include <utility>
#include <vector>

#include "app/gui/command_line.h"
#include "app/gui/main_window.h"
#include "core/common/atomic_file.h"
#include "core/database/grasp_database.h"
#include "core/planning/plan_report.h"
#include "tests/gui/gui_support.h"
#include "tests/gui/keep_dri_driver.h"
#include "tests/support/test_support.h"
#include "widgets/planning_panel.h"

namespace semgrasp {
namespace {

using test::barrett;

// The command line as main.cpp reads it; false (and the reason) when it is refused.
bool parse(const QStringList& arguments, app::CommandLine* line, QString* error) {
  QCommandLineParser cli;
  app::describeCommandLine(cli);
  if (!cli.parse(QStringList{"semgrasp-app"} + arguments)) {
    *error = cli.errorText();
    return false;
  }
  return app::readCommandLine(cli, line, error);
}

TEST(CommandLineGui, YawTurnsThePanelsTargetBeforeThePlan) {
  SEMGRASP_NEED_GL_PLATFORM();
  QSettings().clear();
  const std::string map = test::savedMugMapWithExemplar("cli-yaw");
  app::CommandLine line;
  QString error;
  ASSERT_TRUE(parse({QString::fromStdString(map), "--target", "mujoco_mug", "--yaw", "90", "--plan", "pour-water"}, &line, &error))
      << error.toStdString();
  ASSERT_TRUE(line.yawDeg.has_value());
  EXPECT_EQ(*line.yawDeg, 90.0);
  app::MainWindow w(barrett());
  w.planSession()->setPlannerParams(test::quickPlan());  // the GUI tests' budget; the yaw is what is checked
  ASSERT_EQ(app::startFromCommandLine(w, line), 0) << w.lastError().toStdString();
  widgets::PlanningPanel* panel = w.planningPanel();
  EXPECT_EQ(panel->yawBox()->value(), 90.0) << "the box a person would turn";
  EXPECT_EQ(w.planSession()->targetYawDeg(), 90.0);
  ASSERT_TRUE(w.planSession()->running()) << "--plan started it: " << panel->summary()->text().toStdString();
  EXPECT_TRUE(panel->summary()->text().contains("turned 90.0°")) << panel->summary()->text().toStdString();
  ASSERT_TRUE(w.planSession()->waitForJob(300000));
  ASSERT_NE(w.planSession()->report(), nullptr) << panel->summary()->text().toStdString();
  EXPECT_EQ(w.planSession()->resultYawDeg(), 90.0) << "planned on the turned target";
  EXPECT_TRUE(panel->summary()->text().contains("on the target turned 90.0°")) << panel->summary()->text().toStdString();
}

// semgrasp-app MAP --target PATH --plan pour-water, then Accept clicked: a folder and a bare mesh
// given on the command line are planned, result #1 is shown on the very object, and it goes into
// the database under the target's own name.
TEST(CommandLineGui, AFolderAndABareMeshGivenWithTargetArePlannedAndAccepted) {
  SEMGRASP_NEED_GL_PLATFORM();
  QSettings().clear();
  const std::string map = test::savedMugMapWithExemplar("cli-accept");
  const std::string dir = test::tempDir("gui-cli-accept");
  const std::vector<std::pair<std::string, std::string>> targets = {{test::folderMugTarget(dir), "my_mug"},
                                                                    {test::bareMugScan(dir), "my_scan"}};
  for (const auto& [path, name] : targets) {
    SCOPED_TRACE(path);
    app::CommandLine line;
    QString error;
    ASSERT_TRUE(parse({QString::fromStdString(map), "--target", QString::fromStdString(path), "--plan", "pour-water"}, &line, &error))
        << error.toStdString();
    app::MainWindow w(barrett());
    w.planSession()->setPlannerParams(test::quickPlan());
    const std::string db = dir + "/" + name + ".db";
    w.setDatabasePath(QString::fromStdString(db));
    ASSERT_EQ(app::startFromCommandLine(w, line), 0) << w.lastError().toStdString();
    ASSERT_TRUE(w.planSession()->running()) << "--plan started it";
    ASSERT_TRUE(w.planSession()->waitForJob(300000));
    widgets::PlanningPanel* panel = w.planningPanel();
    ASSERT_NE(w.planSession()->report(), nullptr) << panel->summary()->text().toStdString();
    ASSERT_EQ(panel->selectedResult(), 0) << "the best result is shown: " << panel->summary()->text().toStdString();
    ASSERT_NE(w.session()->object(), nullptr);
    EXPECT_EQ(w.session()->object()->info.name, name) << "shown on the target itself";
    QTest::mouseClick(panel->acceptButton(), Qt::LeftButton);
    const auto rows = GraspDatabase(db).find(name, "pour-water");
    ASSERT_EQ(rows.size(), 1u) << w.lastError().toStdString();
    EXPECT_DOUBLE_EQ(rows[0].epsilon, w.planSession()->report()->result.grasps[0].outcome.quality.epsilon);
  }
}

TEST(CommandLineGui, AYawIsFoldedAsThePanelHoldsItAndANonNumberIsRefused) {
  app::CommandLine line;
  QString error;
  ASSERT_TRUE(parse({"mujoco_mug", "--yaw", "-90"}, &line, &error)) << error.toStdString();
  EXPECT_EQ(*line.yawDeg, 270.0) << "a quarter-turn back is three forward";
  ASSERT_TRUE(parse({"mujoco_mug", "--yaw", "725.04"}, &line, &error));
  EXPECT_EQ(*line.yawDeg, 5.0) << "two whole turns off, to the box's tenth";
  ASSERT_TRUE(parse({"mujoco_mug"}, &line, &error));
  EXPECT_FALSE(line.yawDeg.has_value()) << "no --yaw leaves the panel as it opens";
  EXPECT_FALSE(parse({"mujoco_mug", "--yaw", "ninety"}, &line, &error));
  EXPECT_EQ(error, "--yaw: not a number of degrees: ninety");
  EXPECT_FALSE(parse({"mujoco_mug", "--yaw", "nan"}, &line, &error));
  EXPECT_FALSE(parse({"mujoco_mug", "--plan", "pour-water"}, &line, &error));
  EXPECT_EQ(error, "--plan needs --target");
}

TEST(CommandLineGui, TheAppListsYawAndRefusesABadOne) {
  const std::string dir = test::tempDir("gui-cli-yaw");
  const std::string help = dir + "/help.txt", log = dir + "/bad.log";
  ASSERT_EQ(std::system((test::sanitizedAppCommand(SEMGRASP_APP_BIN) + " --help >" + help + " 2>&1").c_str()), 0);
  const std::string usage = readFileBytes(help);
  EXPECT_NE(usage.find("--yaw <DEG>"), std::string::npos) << usage;
  // Refused before a window opens: exit code 2, the reason on stderr.
  const int status = std::system((test::sanitizedAppCommand(SEMGRASP_APP_BIN) + " mujoco_mug --yaw ninety --screenshot " + dir +
                                  "/x.png 2>" + log).c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(readFileBytes(log).find("--yaw: not a number of degrees: ninety"), std::string::npos) << readFileBytes(log);
}

}  // namespace
}  // namespace semgrasp
