// Building a map in the main window: in the background with a progress bar (the hand still
// moves meanwhile), Cancel, a result that becomes the session's new unsaved map, Save map as,
// and a build whose object was replaced meanwhile (not kept, and said so).
#include <gtest/gtest.h>

#include <QFileInfo>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <QTest>

#include "app/gui/main_window.h"
#include "core/map/map_io.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/view_sphere_browser.h"

namespace semgrasp {
namespace {

using test::barrett;

MapBuildParams coarse(double stepDeg) { return test::coarseMapParams(stepDeg, 64); }

TEST(MapBuildGui, BuildsInTheBackgroundAndSavesAs) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  w.show();
  ASSERT_TRUE(w.openObject("ycb_025_mug", true)) << w.lastError().toStdString();
  w.startMapBuild(coarse(6.0));
  ASSERT_TRUE(w.document()->building());
  EXPECT_TRUE(w.findChild<QProgressBar*>("mapProgress")->isVisible());
  EXPECT_TRUE(w.findChild<QPushButton*>("cancelMapBuild")->isEnabled());
  // The session stays live: moving the hand re-evaluates it while the map builds.
  HandState s = w.session()->state();
  s.wrist.translation().z() += 0.01;
  w.session()->setState(s);
  EXPECT_NEAR(w.session()->state().wrist.translation().z(), s.wrist.translation().z(), 1e-12);
  ASSERT_TRUE(w.document()->waitForBuild(120000));
  EXPECT_FALSE(w.findChild<QProgressBar*>("mapProgress")->isVisible());
  ASSERT_NE(w.document()->map(), nullptr) << w.lastError().toStdString();
  ViewSphereParams sp;
  sp.stepDeg = 6.0;
  EXPECT_EQ(w.document()->map()->entries.size(), sampleViewSphere(sp).size());
  EXPECT_EQ(w.document()->map()->meta.objectName, "ycb_025_mug");
  EXPECT_FALSE(w.viewSphere()->entryPosition(static_cast<long>(w.document()->map()->entries.size()) - 1).isNull()) << "the browser shows the new map";
  EXPECT_TRUE(w.document()->modified()) << "a new map is not on disk yet";
  EXPECT_TRUE(w.windowTitle().contains("new map *")) << w.windowTitle().toStdString();
  QString why;
  EXPECT_FALSE(w.document()->save(&why)) << "no file to save over";
  EXPECT_TRUE(why.contains("Save map as")) << why.toStdString();
  const QString path = QString::fromStdString(test::tempDir("gui-mapbuild") + "/mug6.sgmap");
  QString saveError;
  ASSERT_TRUE(w.document()->saveAs(path, &saveError)) << saveError.toStdString();
  EXPECT_FALSE(w.document()->modified());
  EXPECT_EQ(w.document()->path(), path);
  EXPECT_EQ(loadMap(path.toStdString()).entries.size(), w.document()->map()->entries.size());
  app::MainWindow again(barrett());
  EXPECT_TRUE(again.openMap(path, true)) << again.lastError().toStdString();
}

TEST(MapBuildGui, CancelKeepsTheMapThatWasThere) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  w.show();
  ASSERT_TRUE(w.openObject("ycb_025_mug", true));
  w.startMapBuild(coarse(10.0));
  ASSERT_TRUE(w.document()->waitForBuild(120000));
  ASSERT_NE(w.document()->map(), nullptr);
  const size_t before = w.document()->map()->entries.size();
  w.startMapBuild(coarse(1.0));  // about 32000 views: long enough to be cancelled part way
  ASSERT_TRUE(w.document()->building());
  QTest::qWait(200);
  QTest::mouseClick(w.findChild<QPushButton*>("cancelMapBuild"), Qt::LeftButton);
  ASSERT_TRUE(w.document()->waitForBuild(60000));
  ASSERT_NE(w.document()->map(), nullptr);
  EXPECT_EQ(w.document()->map()->entries.size(), before);
  EXPECT_TRUE(w.statusBar()->currentMessage().contains("cancelled")) << w.statusBar()->currentMessage().toStdString();
}

TEST(MapBuildGui, AMapOfAnObjectNoLongerOpenIsNotKept) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  w.show();
  ASSERT_TRUE(w.openObject("ycb_025_mug", true));
  w.startMapBuild(coarse(8.0));
  ASSERT_TRUE(w.openObject("mujoco_mug", true));
  ASSERT_TRUE(w.document()->waitForBuild(120000));
  EXPECT_EQ(w.document()->map(), nullptr);
  EXPECT_TRUE(w.lastError().contains("ycb_025_mug")) << w.lastError().toStdString();
}

}  // namespace
}  // namespace semgrasp
