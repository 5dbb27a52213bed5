// The view sphere and planning in the main window: pick an entry (depth view and feature shown,
// checked against the map), put the hand on it, plan on a target in the background, cancel,
// show a result on the target, and accept it into the grasp database.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>

#include "core/planning/plan_report.h"
#include "app/gui/main_window.h"
#include "core/contact/grasp_placement.h"
#include "core/database/grasp_database.h"
#include "core/map/map_builder.h"
#include "core/map/map_io.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "core/common/atomic_file.h"
#include "widgets/database_panel.h"
#include "widgets/planning_panel.h"
#include "widgets/scene_view.h"
#include "widgets/view_detail.h"
#include "widgets/view_sphere_browser.h"

namespace semgrasp {
namespace {

using test::barrett;

using test::mugMapWithExemplar;

TEST(PlanningGui, ViewSphereEntryShowsItsViewAndTakesTheHand) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  w.show();
  mugMapWithExemplar(w, "sphere");
  EXPECT_EQ(w.viewSphere()->entriesWithGrasps(), 1);
  long entry = -1;
  for (size_t e = 0; e < w.document()->map()->entries.size(); ++e)
    if (!w.document()->map()->entries[e].grasps.empty()) entry = static_cast<long>(e);
  ASSERT_GE(entry, 0);
  QTest::mouseClick(w.viewSphere(), Qt::LeftButton, {}, w.viewSphere()->entryPosition(entry).toPoint());
  EXPECT_EQ(w.viewSphere()->selected(), entry);
  EXPECT_EQ(w.viewDetail()->entry(), entry);
  EXPECT_TRUE(w.viewDetail()->featureMatches()) << w.viewDetail()->caption().toStdString();
  const Eigen::Vector3d before = w.session()->state().wrist.translation();
  w.snapHandToEntry(entry);
  EXPECT_GT((w.session()->state().wrist.translation() - before).norm(), 0.01) << "the hand moved to the entry's direction";
}

TEST(PlanningGui, PlanShowAcceptAndCancel) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  w.show();
  mugMapWithExemplar(w, "plan");
  widgets::PlanningPanel* panel = w.planningPanel();
  ASSERT_GE(panel->targetBox()->findText("mujoco_mug"), 0) << "the class's targets are offered";
  ASSERT_EQ(panel->taskBox()->findText("pour-water"), 0) << "and the map's labels";
  // A chosen target is shown beside the source before any plan.
  EXPECT_EQ(w.compareCaption(), QString());
  w.setPlanTarget("mujoco_mug");
  EXPECT_TRUE(w.compareCaption().startsWith("Target mujoco_mug")) << w.compareCaption().toStdString();
  // Cancel stops a run and leaves no result: both buttons clicked, as a person does.
  panel->targetBox()->setCurrentText("mujoco_mug");
  QTest::mouseClick(panel->planButton(), Qt::LeftButton);
  EXPECT_TRUE(w.planSession()->running());
  EXPECT_FALSE(panel->planButton()->isEnabled());
  ASSERT_TRUE(panel->cancelButton()->isEnabled());
  QTest::mouseClick(panel->cancelButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->waitForJob(60000));
  EXPECT_EQ(w.planSession()->report(), nullptr);
  EXPECT_EQ(panel->summary()->text(), "cancelled");
  // A whole run: ranked results in the table, each stable.
  panel->targetBox()->setCurrentText("mujoco_mug");
  QTest::mouseClick(panel->planButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->waitForJob(120000));
  ASSERT_NE(w.planSession()->report(), nullptr) << panel->summary()->text().toStdString();
  const size_t n = w.planSession()->report()->result.grasps.size();
  ASSERT_GE(n, 1u) << panel->summary()->text().toStdString();
  EXPECT_EQ(panel->results()->rowCount(), static_cast<int>(n));
  for (const auto& g : w.planSession()->report()->result.grasps) EXPECT_GT(g.outcome.quality.epsilon, 0.0);
  // The best result is shown on the target, with its exemplar on the source beside it, on the left
  // (the paper's Fig. 14).
  panel->selectResult(0);
  ASSERT_NE(w.session()->object(), nullptr);
  EXPECT_EQ(w.session()->object()->info.name, "mujoco_mug");
  EXPECT_GT(w.session()->outcome().grasp.contacts.size(), 0u);
  EXPECT_TRUE(w.compareCaption().startsWith("Exemplar on the source ycb_025_mug: pour-water")) << w.compareCaption().toStdString();
  EXPECT_GT(w.compareView()->contactCount(), 0u) << "the exemplar's contacts on the source";
  EXPECT_LT(w.compareView()->mapTo(&w, QPoint(0, 0)).x(), w.sceneView()->mapTo(&w, QPoint(0, 0)).x());
  // Back on the source (an authored grasp from the list), the target and its result sit on the right.
  ASSERT_TRUE(w.showAuthoredGrasp(0));
  EXPECT_EQ(w.session()->object()->info.name, "ycb_025_mug");
  EXPECT_TRUE(w.compareCaption().startsWith("Target mujoco_mug: result #1")) << w.compareCaption().toStdString();
  EXPECT_GT(w.compareView()->mapTo(&w, QPoint(0, 0)).x(), w.sceneView()->mapTo(&w, QPoint(0, 0)).x());
  panel->selectResult(0);
  w.showResult(0);
  // Accept stores it in the database, in the target's frame, found by object and label.
  const std::string db = test::tempDir("gui-plan-db") + "/grasps.db";
  w.setDatabasePath(QString::fromStdString(db));
  QTest::mouseClick(panel->acceptButton(), Qt::LeftButton);
  const GraspDatabase d(db);
  const auto rows = d.find("mujoco_mug", "pour-water");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].epsilon, w.planSession()->report()->result.grasps[0].outcome.quality.epsilon);
  // The database panel finds it; preview puts it back on its object; export writes MoveIt JSON.
  widgets::DatabasePanel* dbPanel = w.databasePanel();
  dbPanel->objectBox()->setCurrentText("mujoco_mug");
  dbPanel->labelBox()->setCurrentText("pour-water");
  ASSERT_EQ(dbPanel->shown().size(), 1u);
  const Eigen::Isometry3d planned = w.planSession()->report()->result.grasps[0].outcome.grasp.state.wrist;
  w.openObject("ycb_025_mug", true);  // somewhere else first
  dbPanel->selectRow(0);
  QTest::mouseClick(dbPanel->previewButton(), Qt::LeftButton);
  EXPECT_EQ(w.session()->object()->info.name, "mujoco_mug");
  EXPECT_LT((w.session()->state().wrist.translation() - planned.translation()).norm(), 1e-9) << "yaw 0: the target's own frame";
  const std::string json = test::tempDir("gui-plan-export") + "/grasp.json";
  ASSERT_TRUE(dbPanel->exportSelected(QString::fromStdString(json))) << dbPanel->errorText().toStdString();
  EXPECT_NE(readFileBytes(json).find("grasp_pose"), std::string::npos);
  // A file that is not a database is refused with its name, and the panel stays usable.
  const std::string junk = test::tempDir("gui-plan-junk") + "/junk.db";
  writeFileAtomically(junk, "this is not sqlite");
  EXPECT_FALSE(dbPanel->setDatabase(QString::fromStdString(junk)));
  EXPECT_TRUE(dbPanel->errorText().contains("junk.db")) << dbPanel->errorText().toStdString();
  EXPECT_TRUE(dbPanel->setDatabase(QString::fromStdString(db)));
  EXPECT_EQ(dbPanel->shown().size(), 1u);
}

// Search beside Plan: the ceiling on the target, with progress and Cancel; its fitting grasps are
// listed, shown on the target and accepted into the database like planned ones.
TEST(PlanningGui, SearchFindsFittingGraspsThatAreReviewedAndAcceptedLikePlannedOnes) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  w.show();
  mugMapWithExemplar(w, "search");
  widgets::PlanningPanel* panel = w.planningPanel();
  w.planSession()->setSearchParams(test::sideSearch());  // a few side approaches, as the search CLI test uses
  panel->targetBox()->setCurrentText("mug_wide");
  ASSERT_TRUE(panel->searchButton()->isEnabled());
  // Cancel stops it and leaves no result.
  QTest::mouseClick(panel->searchButton(), Qt::LeftButton);
  EXPECT_TRUE(w.planSession()->running());
  EXPECT_FALSE(panel->searchButton()->isEnabled());
  QTest::mouseClick(panel->cancelButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->waitForJob(60000));
  EXPECT_EQ(panel->summary()->text(), "cancelled");
  QTest::mouseClick(panel->searchButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->waitForJob(120000));
  ASSERT_NE(w.planSession()->report(), nullptr) << panel->summary()->text().toStdString();
  const size_t n = w.planSession()->report()->result.grasps.size();
  ASSERT_GE(n, 1u) << panel->summary()->text().toStdString();
  EXPECT_EQ(panel->results()->rowCount(), static_cast<int>(n));
  EXPECT_TRUE(panel->summary()->text().startsWith("search:")) << panel->summary()->text().toStdString();
  for (size_t i = 0; i < n; ++i) EXPECT_TRUE(w.planSession()->report()->checks[i].ok) << i;
  panel->selectResult(0);
  ASSERT_NE(w.session()->object(), nullptr);
  EXPECT_EQ(w.session()->object()->info.name, "mug_wide");
  EXPECT_GT(w.session()->outcome().quality.epsilon, 0.0);
  const std::string db = test::tempDir("gui-search-db") + "/grasps.db";
  w.setDatabasePath(QString::fromStdString(db));
  QTest::mouseClick(panel->acceptButton(), Qt::LeftButton);
  const auto rows = GraspDatabase(db).find("mug_wide", "pour-water");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].epsilon, w.planSession()->report()->result.grasps[0].outcome.quality.epsilon);
}

}  // namespace
}  // namespace semgrasp
