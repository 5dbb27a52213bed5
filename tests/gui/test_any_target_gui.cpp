// Planning on a target a person brings, end to end in the real window: an object folder and a
// bare mesh, opened with the planning panel's "Open target…" (its file dialogs answered as a
// person would) or given with --target, are planned on, shown beside the exemplar, accepted into
// the database and previewed from it, without ever being looked up by name.
#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QFileDialog>
#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <filesystem>

#include "app/gui/main_window.h"
#include "core/common/atomic_file.h"
#include "core/database/grasp_database.h"
#include "core/planning/plan_report.h"
#include "tests/gui/gui_support.h"
#include "tests/gui/keep_dri_driver.h"
#include "tests/support/test_support.h"
#include "widgets/database_panel.h"
#include "widgets/planning_panel.h"

namespace semgrasp {
namespace {

using test::barrett;

// Answers the next file dialog with `path` once it is open (a person typing it and pressing Open).
void answerFileDialog(const QString& path) {
  QTimer::singleShot(0, [path] {
    for (int tries = 0; tries < 200; ++tries) {
      if (auto* d = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
        d->selectFile(path);
        QMetaObject::invokeMethod(d, "accept", Qt::QueuedConnection);  // a protected slot, as the Open button calls it
        return;
      }
      QTest::qWait(25);
    }
    ADD_FAILURE() << "no file dialog opened";
  });
}

// Plans pour-water on the panel's current target, then checks what a person sees and accepts #1.
void planShowAndAccept(app::MainWindow& w, const std::string& targetName, const std::string& db) {
  widgets::PlanningPanel* panel = w.planningPanel();
  EXPECT_EQ(panel->targetBox()->currentText().toStdString(), targetName);
  EXPECT_TRUE(w.compareCaption().startsWith(QString::fromStdString("Target " + targetName))) << w.compareCaption().toStdString();
  QTest::mouseClick(panel->planButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->running()) << panel->summary()->text().toStdString();
  ASSERT_TRUE(w.planSession()->waitForJob(300000));
  ASSERT_NE(w.planSession()->report(), nullptr) << panel->summary()->text().toStdString();
  ASSERT_GE(panel->results()->rowCount(), 1) << panel->summary()->text().toStdString();
  EXPECT_EQ(panel->progressBar()->value(), 0) << "the bar empties when the work has ended";
  // Result #1 on the planned object itself, its exemplar on the source beside it.
  ASSERT_NE(w.session()->object(), nullptr);
  EXPECT_EQ(w.session()->object()->info.name, targetName);
  EXPECT_GT(w.session()->outcome().grasp.contacts.size(), 0u);
  EXPECT_TRUE(w.compareCaption().startsWith("Exemplar on the source ycb_025_mug")) << w.compareCaption().toStdString();
  w.setDatabasePath(QString::fromStdString(db));
  ASSERT_EQ(panel->selectedResult(), 0);
  QTest::mouseClick(panel->acceptButton(), Qt::LeftButton);
  const auto rows = GraspDatabase(db).find(targetName, "pour-water");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].epsilon, w.planSession()->report()->result.grasps[0].outcome.quality.epsilon);
  // Preview from the database finds the object the session planned on, not by its name.
  const Eigen::Vector3d planned = w.planSession()->report()->result.grasps[0].outcome.grasp.state.wrist.translation();
  ASSERT_TRUE(w.openObject("ycb_025_mug", true));
  widgets::DatabasePanel* dbPanel = w.databasePanel();
  dbPanel->objectBox()->setCurrentText(QString::fromStdString(targetName));
  dbPanel->labelBox()->setCurrentText("pour-water");
  ASSERT_EQ(dbPanel->shown().size(), 1u);
  dbPanel->selectRow(0);
  QTest::mouseClick(dbPanel->previewButton(), Qt::LeftButton);
  EXPECT_EQ(w.session()->object()->info.name, targetName) << w.lastError().toStdString();
  EXPECT_LT((w.session()->state().wrist.translation() - planned).norm(), 1e-9);
}

TEST(AnyTargetGui, AnObjectFolderOpenedFromThePanelIsPlannedAndAccepted) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  test::openMugMapToPlan(w, "folder-target");
  const std::string dir = test::tempDir("gui-folder-target");
  const QString folder = QString::fromStdString(test::folderMugTarget(dir));
  answerFileDialog(folder);
  w.planningPanel()->openTargetFolderAction()->trigger();
  EXPECT_EQ(w.planningPanel()->target(), folder) << "the panel hands back the folder, not a name";
  planShowAndAccept(w, "my_mug", dir + "/grasps.db");
}

TEST(AnyTargetGui, ABareMeshOpenedFromThePanelIsPlannedAndAccepted) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  test::openMugMapToPlan(w, "scan-target");
  const std::string dir = test::tempDir("gui-scan-target");
  answerFileDialog(QString::fromStdString(test::bareMugScan(dir)));
  QTest::mouseClick(w.planningPanel()->openTargetButton(), Qt::LeftButton);
  ASSERT_NE(w.planSession()->target(), nullptr);
  EXPECT_EQ(w.planSession()->target()->info.objectClass, "mug") << "a bare scan takes the map's class";
  planShowAndAccept(w, "my_scan", dir + "/grasps.db");
  // A scan has no part regions: its task fit is not checkable, never "FAILS" (as the CLI says).
  const QTableWidget* results = w.planningPanel()->results();
  ASSERT_GT(results->rowCount(), 0);
  for (int r = 0; r < results->rowCount(); ++r)
    EXPECT_EQ(results->item(r, results->columnCount() - 1)->text().toStdString(), "not checkable") << "row " << r;
  // A file that is no mesh is refused in the panel, naming it; the target stays.
  const std::string junk = dir + "/junk.obj";
  std::filesystem::copy_file(dir + "/grasps.db", junk);
  answerFileDialog(QString::fromStdString(junk));
  QTest::mouseClick(w.planningPanel()->openTargetButton(), Qt::LeftButton);
  EXPECT_TRUE(w.planningPanel()->summary()->text().contains("junk.obj")) << w.planningPanel()->summary()->text().toStdString();
  EXPECT_EQ(w.planSession()->target()->info.name, "my_scan");
}

// A scan in millimetres (as scanners write them) is opened as a target in millimetres, said so
// in the status bar, and planned and accepted like any other.
TEST(AnyTargetGui, ABareMeshInMillimetresOpenedFromThePanelIsPlannedAndAccepted) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  test::openMugMapToPlan(w, "mm-target");
  const std::string dir = test::tempDir("gui-mm-target");
  answerFileDialog(QString::fromStdString(test::bareMugScanInMillimetres(dir)));
  QTest::mouseClick(w.planningPanel()->openTargetButton(), Qt::LeftButton);
  ASSERT_NE(w.planSession()->target(), nullptr) << w.planningPanel()->summary()->text().toStdString();
  EXPECT_EQ(w.planSession()->target()->info.scale, 0.001);
  EXPECT_TRUE(w.statusBar()->currentMessage().contains("opened as millimetres")) << w.statusBar()->currentMessage().toStdString();
  planShowAndAccept(w, "my_scan_mm", dir + "/grasps.db");
}

// semgrasp-app MAP --target PATH --plan TASK --screenshot: result #1 is shown on the folder or
// the scan (the run fails, and says why, when it cannot be).
TEST(AnyTargetGui, AFolderAndABareMeshGivenWithTargetArePlannedFromTheCommandLine) {
  SEMGRASP_NEED_GL_PLATFORM();
  const std::string map = test::savedMugMapWithExemplar("cli-target");
  const std::string dir = test::tempDir("gui-cli-target");
  for (const std::string& target : {test::folderMugTarget(dir), test::bareMugScan(dir)}) {
    const std::string png = target + ".png", log = target + ".log";
    const std::string cmd = test::sanitizedAppCommand(SEMGRASP_APP_BIN) + " " + map + " --target " + target +
                            " --plan pour-water --screenshot " + png + " 2>" + log;
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << readFileBytes(log);
    EXPECT_FALSE(QImage(QString::fromStdString(png)).isNull()) << png;
  }
}

}  // namespace
}  // namespace semgrasp
