// Planning on a turned target in the main window, as a person does it: the planning panel's yaw,
// the target turned beside the source, Plan, the best result shown on the turned target, Accept.
// The stored grasp is the one `semgrasp plan --yaw --db` stores for it, on the unturned target, and
// Preview puts it back there.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>

#include "app/gui/main_window.h"
#include "core/database/grasp_database.h"
#include "core/planning/plan_report.h"
#include "tests/gui/gui_support.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_support.h"
#include "widgets/database_panel.h"
#include "widgets/planning_panel.h"

namespace semgrasp {
namespace {

using test::barrett;

TEST(TargetYawGui, PlansOnTheTurnedTargetAndStoresWhatPlanYawDbStores) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  const std::string mapPath = test::openMugMapToPlan(w, "yaw-db");
  widgets::PlanningPanel* panel = w.planningPanel();
  ASSERT_TRUE(w.setPlanTarget("mujoco_mug")) << w.lastError().toStdString();
  EXPECT_EQ(panel->yawDeg(), 0.0) << "unturned by default";
  EXPECT_TRUE(w.compareCaption().startsWith("Target mujoco_mug (plan")) << w.compareCaption().toStdString();
  // The yaw typed in as a person types it; the target beside the source turns at once.
  panel->yawBox()->setFocus();
  panel->yawBox()->selectAll();
  QTest::keyClicks(panel->yawBox(), "90");
  QTest::keyClick(panel->yawBox(), Qt::Key_Return);
  ASSERT_EQ(panel->yawDeg(), 90.0);
  EXPECT_EQ(w.planSession()->targetYawDeg(), 90.0);
  EXPECT_TRUE(w.compareCaption().startsWith("Target mujoco_mug turned 90.0° (plan")) << w.compareCaption().toStdString();

  QTest::mouseClick(panel->planButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->running());
  EXPECT_FALSE(panel->yawBox()->isEnabled()) << "the running plan's target stays as it was turned";
  ASSERT_TRUE(w.planSession()->waitForJob(300000));
  ASSERT_NE(w.planSession()->report(), nullptr) << panel->summary()->text().toStdString();
  ASSERT_FALSE(w.planSession()->report()->result.grasps.empty()) << panel->summary()->text().toStdString();
  EXPECT_TRUE(panel->yawBox()->isEnabled());
  EXPECT_TRUE(panel->summary()->text().contains("on the target turned 90.0°")) << panel->summary()->text().toStdString();
  // The best result, shown on the target turned as the planner posed it, its hand as planned.
  const ObjectModel own = loadObject("mujoco_mug", test::modelsDir());
  ASSERT_NE(w.session()->object(), nullptr);
  EXPECT_EQ(w.session()->object()->info.name, "mujoco_mug");
  EXPECT_EQ(w.session()->object()->contentHash(), yawedMesh(own.mesh, 90.0).contentHash()) << "the turned target, not the mug as it stands";
  const GraspOutcome& best = w.planSession()->report()->result.grasps[0].outcome;
  EXPECT_TRUE(w.session()->state().wrist.isApprox(best.grasp.state.wrist, 1e-12));
  EXPECT_GT(w.session()->outcome().grasp.contacts.size(), 0u) << "the hand touches the turned mug";
  EXPECT_TRUE(w.compareCaption().startsWith("Exemplar on the source ycb_025_mug: pour-water")) << w.compareCaption().toStdString();
  ASSERT_TRUE(w.showAuthoredGrasp(0));  // back on the source: the turned target and its result beside it
  EXPECT_TRUE(w.compareCaption().startsWith("Target mujoco_mug turned 90.0°: result #1")) << w.compareCaption().toStdString();
  ASSERT_TRUE(w.showResult(0));  // shown again, on the turned target
  EXPECT_EQ(w.session()->object()->contentHash(), yawedMesh(own.mesh, 90.0).contentHash());
  // Not an object of its own to save: the turned mug is a picture of the plan.
  EXPECT_FALSE(w.saveObjectTo(QString::fromStdString(test::tempDir("gui-yaw-save"))));
  EXPECT_TRUE(w.lastError().contains("turned 90.0° as it was planned")) << w.lastError().toStdString();

  // Accept, clicked; then the same plan on the command line, into its own database.
  const std::string db = test::tempDir("gui-yaw-db") + "/grasps.db";
  w.setDatabasePath(QString::fromStdString(db));
  QTest::mouseClick(panel->acceptButton(), Qt::LeftButton);
  const auto rows = GraspDatabase(db).find("mujoco_mug", "pour-water");
  ASSERT_EQ(rows.size(), 1u);
  const std::string cliDb = test::tempDir("gui-yaw-cli-db") + "/grasps.db";
  const test::CliRun run = test::runCli({"plan", "--map", mapPath, "--target", "mujoco_mug", "--task", "pour-water", "--yaw", "90",
                                         "--samples", "800", "--iterations", "800", "--robust-candidates", "2", "--db", cliDb});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto cliRows = GraspDatabase(cliDb).find("mujoco_mug", "pour-water");
  ASSERT_EQ(cliRows.size(), w.planSession()->report()->rows.size()) << "plan --db stores every reported grasp";
  const DbGrasp* same = nullptr;  // the database lists best first, so the rank is found by content
  for (const DbGrasp& c : cliRows)
    if (test::untimedRecord(c.grasp) == test::untimedRecord(rows[0].grasp)) same = &c;
  ASSERT_NE(same, nullptr) << "the accepted grasp is one plan --yaw 90 --db stored, record for record but its timings:\n" << rows[0].grasp;
  EXPECT_EQ(same->objectHash, own.contentHash()) << "stored on the unturned target";
  EXPECT_EQ(same->epsilon, rows[0].epsilon);
  EXPECT_EQ(same->distance, rows[0].distance);
  EXPECT_EQ(same->robustness, rows[0].robustness);
  EXPECT_EQ(same->params, rows[0].params) << "planned with the same parameters, the yaw among them";
  EXPECT_EQ(same->source, rows[0].source);

  // Preview puts the stored grasp back on the mug as it stands: the planned wrist turned back.
  widgets::DatabasePanel* dbPanel = w.databasePanel();
  dbPanel->objectBox()->setCurrentText("mujoco_mug");
  dbPanel->labelBox()->setCurrentText("pour-water");
  ASSERT_EQ(dbPanel->shown().size(), 1u);
  dbPanel->selectRow(0);
  QTest::mouseClick(dbPanel->previewButton(), Qt::LeftButton);
  EXPECT_EQ(w.session()->object()->contentHash(), own.contentHash()) << "the unturned mug, though the turned one was in the view";
  const Eigen::Isometry3d back(Eigen::AngleAxisd(-M_PI / 2.0, Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(w.session()->state().wrist.isApprox(back * best.grasp.state.wrist, 1e-9));
}

}  // namespace
}  // namespace semgrasp
