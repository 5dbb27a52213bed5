// The real main window, driven as a person would: open an object, close the hand with the
// button, see contacts, active tactile cells and epsilon; bad input leaves the session usable;
// the window saves a screenshot, and so does `semgrasp-app --screenshot`.
#include <gtest/gtest.h>

#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTest>
#include <cstdlib>
#include <filesystem>

#include "app/gui/main_window.h"
#include "tests/gui/gui_support.h"
#include "tests/gui/keep_dri_driver.h"
#include "tests/support/test_support.h"
#include "widgets/hand_panel.h"
#include "widgets/scene_view.h"
#include "widgets/tactile_panel.h"

namespace semgrasp {
namespace {

using test::barrett;

TEST(MainWindow, OpenCloseAndSeeTheGrasp) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(w.openObject("ycb_025_mug", true)) << w.lastError().toStdString();
  EXPECT_EQ(w.sceneView()->objectTriangles(), static_cast<int>(w.session()->object()->mesh.triangles.size()));
  const double before = w.session()->outcome().quality.epsilon;
  QTest::mouseClick(w.handPanel()->closeButton(), Qt::LeftButton);
  // The start pose (lat 20, lon 180, roll 90) closes to a stable wrap of the mug.
  EXPECT_GT(w.session()->outcome().quality.epsilon, 0.0);
  EXPECT_EQ(before, 0.0) << "open fingers hold nothing";
  EXPECT_GT(w.tactilePanel()->activeCells(), 0);
  EXPECT_EQ(w.sceneView()->contactCount(), w.session()->outcome().grasp.contacts.size());
  EXPECT_TRUE(w.handPanel()->qualityLabel()->text().contains("epsilon")) << w.handPanel()->qualityLabel()->text().toStdString();
  // Open returns to where the close started: nothing pressed any more.
  QTest::mouseClick(w.handPanel()->openButton(), Qt::LeftButton);
  EXPECT_EQ(w.session()->outcome().quality.epsilon, 0.0);
  // A finger slider moves the hand: its joint follows, and the view redraws.
  const int frames = w.sceneView()->framesRendered();
  QSlider* f1 = w.handPanel()->dofSlider(1);
  f1->setValue(f1->maximum() / 2);
  QTest::qWait(50);
  EXPECT_GT(w.session()->state().joints.maxCoeff(), 0.5);
  EXPECT_GT(w.sceneView()->framesRendered(), frames);
}

TEST(MainWindow, BadInputLeavesTheSessionUsable) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  w.show();
  ASSERT_TRUE(w.openObject("ycb_025_mug", true));
  const std::string broken = test::tempDir("gui-bad") + "/broken.obj";
  std::FILE* f = std::fopen(broken.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("v 0 0 0\nv 1 0\nf 1 2 9\n", f);
  std::fclose(f);
  EXPECT_FALSE(w.openObject(QString::fromStdString(broken), true));
  EXPECT_TRUE(w.lastError().contains("broken.obj")) << w.lastError().toStdString();
  EXPECT_FALSE(w.openObject("no_such_object", true));
  ASSERT_NE(w.session()->object(), nullptr);
  EXPECT_EQ(w.session()->object()->info.name, "ycb_025_mug") << "the mug is still loaded";
  QTest::mouseClick(w.handPanel()->closeButton(), Qt::LeftButton);
  EXPECT_GT(w.session()->outcome().quality.epsilon, 0.0) << "and still works";
}

TEST(MainWindow, ScreenshotsFromTheWindowAndTheCommandLine) {
  SEMGRASP_NEED_GL_PLATFORM();
  const std::string dir = test::outputDir();
  {
    app::MainWindow w(barrett());
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    ASSERT_TRUE(w.openObject("ycb_025_mug", true));
    QTest::mouseClick(w.handPanel()->closeButton(), Qt::LeftButton);
    QTest::qWait(100);
    const QString path = QString::fromStdString(dir + "/main_window.png");
    ASSERT_TRUE(w.saveScreenshot(path)) << w.lastError().toStdString();
    const QImage shot(path);
    EXPECT_EQ(shot.size(), w.size() * w.devicePixelRatio());
    EXPECT_GT(test::bluishFraction(shot), 0.01) << "the hand shows in the saved window";
    const QString view = QString::fromStdString(dir + "/view.png");
    ASSERT_TRUE(w.saveViewPicture(view)) << w.lastError().toStdString();
    const QImage viewShot(view);
    EXPECT_EQ(viewShot.size(), w.sceneView()->size() * w.sceneView()->devicePixelRatio()) << "the 3-D view alone";
    EXPECT_GT(test::bluishFraction(viewShot), 0.03) << "the hand fills more of the view than of the window";
    EXPECT_FALSE(w.saveViewPicture("/nonexistent/dir/view.png"));
    EXPECT_TRUE(w.lastError().contains("/nonexistent/dir/view.png")) << w.lastError().toStdString();
  }
  const std::string png = dir + "/app_screenshot.png";
  std::filesystem::remove(png);
  const std::string cmd = test::sanitizedAppCommand(SEMGRASP_APP_BIN) + " phone_handset --screenshot " + png + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const QImage shot(QString::fromStdString(png));
  ASSERT_FALSE(shot.isNull());
  EXPECT_GT(shot.width(), 800);
  EXPECT_EQ(std::system((test::sanitizedAppCommand(SEMGRASP_APP_BIN) + " no_such_object --screenshot " + dir + "/x.png 2>/dev/null").c_str()) == 0,
            false)
      << "a bad file on the command line fails the screenshot run";
  EXPECT_NE(std::system((test::sanitizedAppCommand(SEMGRASP_APP_BIN) + " ycb_025_mug --target no_such_target --screenshot " + dir + "/y.png 2>/dev/null").c_str()), 0)
      << "so does a target that does not exist";
}

}  // namespace
}  // namespace semgrasp
