// The pictures of the app in docs/app.md (and on the README's front page), taken as a person
// would see each main view: authoring on the source (hand closed, tactile cells lit), the view
// sphere with an entry's depth view and feature, that feature opened at a readable size, a plan's
// best result beside its exemplar (Fig. 14), its step 2 (the live feature beside the entry's), the grasp database, a person's own mesh set up as an object with a part region, and step 2 from the
// sensor frame shipped in resources/frames.
// They are written to test-output/readme/; scripts/update-readme-shots.sh copies them into
// resources/readme/, where docs/app.md and the README show them.
#include <gtest/gtest.h>

#include <QDir>
#include <QDockWidget>
#include <QSettings>
#include <QTest>

#include "core/planning/plan_report.h"
#include "app/gui/main_window.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/database_panel.h"
#include "widgets/feature_charts.h"
#include "widgets/feature_pages.h"
#include "widgets/frame_estimate_window.h"
#include "widgets/frame_inputs.h"
#include "widgets/object_panel.h"
#include "widgets/parts_editor.h"
#include "widgets/planning_panel.h"
#include "widgets/scene_view.h"
#include "widgets/tactile_panel.h"
#include "widgets/view_detail.h"
#include "widgets/view_sphere_browser.h"

namespace semgrasp {
namespace {

using test::barrett;

QString shotDir() {
  const QString dir = QString(SEMGRASP_TEST_OUTPUT_DIR) + "/readme";
  QDir().mkpath(dir);
  return dir;
}

// Saves `widget` as a person sees it (after its views have drawn) and returns the picture.
QImage shoot(QWidget* widget, const QString& name) {
  QTest::qWait(300);
  const QImage image = widget->grab().toImage();
  EXPECT_TRUE(image.save(shotDir() + "/" + name)) << name.toStdString();
  return image;
}

void raiseDock(QMainWindow& w, const char* name) {
  auto* dock = w.findChild<QDockWidget*>(name);
  ASSERT_NE(dock, nullptr) << name;
  dock->raise();
}

TEST(ReadmeShots, EachMainView) {
  SEMGRASP_NEED_GL_PLATFORM();
  QSettings().clear();
  app::MainWindow w(barrett());
  ASSERT_NO_FATAL_FAILURE(test::showAtDefaultSize(w));
  // The full 8100-view map a person would use, with the bundled pour-water exemplar authored.
  test::mugMapWithExemplar(w, "readme", 2.0, 128);
  ASSERT_NE(w.document()->map(), nullptr);
  ASSERT_EQ(w.document()->map()->entries.size(), 8100u);
  EXPECT_GT(w.tactilePanel()->activeCells(), 0);

  raiseDock(w, "hand");
  const QImage authoring = shoot(&w, "app_authoring.png");
  EXPECT_GT(test::bluishFraction(w.sceneView()->grab().toImage()), 0.02) << "the hand is in the view";

  raiseDock(w, "viewSphere");  // a tab behind the hand's panel
  const QImage sphere = shoot(w.findChild<QDockWidget*>("viewSphere"), "app_view_sphere.png");
  EXPECT_GT(sphere.width(), 200);
  EXPECT_EQ(w.viewSphere()->entriesWithGrasps(), 1);
  // The selected entry's feature at a readable size, its bins labelled.
  ASSERT_TRUE(w.viewDetail()->openFeatureWindow());
  EXPECT_GE(shoot(w.viewDetail()->featureWindow(), "app_feature.png").width(), 600);
  w.viewDetail()->featureWindow()->close();

  w.setPlanTarget("mujoco_mug");
  w.startPlanning("mujoco_mug", "pour-water");
  ASSERT_TRUE(w.planSession()->waitForJob(180000));
  ASSERT_NE(w.planSession()->report(), nullptr) << w.lastError().toStdString();
  ASSERT_FALSE(w.planSession()->report()->result.grasps.empty());
  raiseDock(w, "planning");
  const QImage planning = shoot(&w, "app_planning.png");
  EXPECT_GE(static_cast<double>(w.centralWidget()->width()) / w.width(), 0.60) << "the 3-D views have the room";
  EXPECT_TRUE(w.compareCaption().startsWith("Exemplar on the source")) << w.compareCaption().toStdString();
  EXPECT_GT(test::bluishFraction(w.compareView()->grab().toImage()), 0.02) << "the exemplar's hand beside the result";
  EXPECT_GT(test::changedFraction(authoring, planning), 0.05) << "planning changed what the window shows";
  // Step 2 of that plan: the target's live feature beside the chosen entry's.
  ASSERT_TRUE(w.showApproach()) << w.lastError().toStdString();
  EXPECT_GE(shoot(w.approachWindow(), "app_step2.png").width(), 1200);
  w.approachWindow()->close();

  w.setDatabasePath(QString::fromStdString(test::tempDir("gui-readme-db") + "/grasps.db"));
  ASSERT_TRUE(w.acceptResult(0)) << w.lastError().toStdString();
  raiseDock(w, "database");
  w.databasePanel()->selectRow(0);
  ASSERT_EQ(w.databasePanel()->shown().size(), 1u);
  shoot(&w, "app_database.png");

  // A person's own mesh, set up as an upright mug with its opening drawn as a part.
  ASSERT_TRUE(w.openObject(QString::fromStdString(test::lyingBoxObj(test::tempDir("gui-readme-object"))), true));
  ObjectSetup setup = w.objectPanel()->setup();
  setup.name = "my_box_mug";
  setup.objectClass = "mug";
  setup.rpyDeg = Eigen::Vector3d(0.0, 90.0, 0.0);
  ASSERT_TRUE(w.applyObjectSetup(setup)) << w.lastError().toStdString();
  w.partsEditor()->addPart("opening", Eigen::AlignedBox3d(Eigen::Vector3d(-0.02, -0.02, 0.11), Eigen::Vector3d(0.02, 0.02, 0.14)));
  raiseDock(w, "object");
  shoot(&w, "app_object.png");

  // Step 2 from the shipped sensor frame, cut by the README's box around the mug. Named from the
  // repository's root, as the README's commands name it, so the picture shows no one's checkout.
  w.showFrameWindow();
  ASSERT_NE(w.frameWindow(), nullptr);
  const QString workingDir = QDir::currentPath();
  ASSERT_TRUE(QDir::setCurrent(QDir(QString(SEMGRASP_FRAMES_DIR) + "/../..").absolutePath()));
  w.frameWindow()->inputs()->setDepthFile("resources/frames/mug_on_table.png");
  w.frameWindow()->inputs()->setCut(widgets::FrameInputs::Cut::Box);
  const bool estimated = w.estimateFromFrame();
  QDir::setCurrent(workingDir);
  ASSERT_TRUE(estimated) << w.lastError().toStdString();
  w.frameWindow()->resize(w.frameWindow()->sizeHint().expandedTo(QSize(1100, 0)));
  EXPECT_GE(shoot(w.frameWindow(), "app_frame.png").width(), 1000);
  EXPECT_GT(test::orangePixels(w.frameWindow()->picture()), 500) << "the cut-out mug is in the picture";
  EXPECT_NEAR(w.frameWindow()->planYawDeg(), 94.0, 1.0) << "the heading docs/app.md and the README give, offered as the plan's yaw";
  w.frameWindow()->close();
  raiseDock(w, "hand");
}

}  // namespace
}  // namespace semgrasp
