// The 3-D view at the centre of the window: its share of the width at 1600 x 1000 with the
// default layout, the two views side by side when comparing, the docks collapsed and brought back
// from the View menu, the default layout restored, the layout remembered, and Fit view (F, and
// by itself on a plan result) keeping the whole hand in the picture.
#include <gtest/gtest.h>

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QSettings>
#include <QTest>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "app/gui/main_window.h"
#include "core/planning/plan_report.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/planning_panel.h"
#include "widgets/scene_view.h"

namespace semgrasp {
namespace {

QAction* action(QWidget& w, const char* name) {
  auto* a = w.findChild<QAction*>(name);
  EXPECT_NE(a, nullptr) << name;
  return a;
}

double widthShare(QMainWindow& w) { return static_cast<double>(w.centralWidget()->width()) / w.width(); }

// The hand as projected lies inside its view, with a pixel of slack for rounding.
::testing::AssertionResult handInView(const widgets::SceneView& v) {
  const QRectF hand = v.handScreenBounds();
  const QRectF view = QRectF(0, 0, v.width(), v.height()).adjusted(-1, -1, 1, 1);
  if (hand.isEmpty()) return ::testing::AssertionFailure() << "no hand is shown";
  if (view.contains(hand)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "hand " << hand.left() << "," << hand.top() << " to " << hand.right() << ","
                                       << hand.bottom() << " in a view of " << v.width() << " x " << v.height();
}

TEST(LayoutGui, TheThreeDViewsTakeMostOfTheWidthAndComparingSplitsThem) {
  SEMGRASP_NEED_GL_PLATFORM();
  QSettings().clear();
  app::MainWindow w(test::barrett());
  ASSERT_NO_FATAL_FAILURE(test::showAtDefaultSize(w));
  test::mugMapWithExemplar(w, "layout");  // every panel filled, as a person works
  QTest::qWait(50);
  ASSERT_EQ(w.width(), 1600);
  EXPECT_GE(widthShare(w), 0.60) << "3-D area " << w.centralWidget()->width() << " px of " << w.width();
  // Comparing: the source and the target side by side, each at least 40 % of the 3-D area.
  ASSERT_TRUE(w.setPlanTarget("mujoco_mug"));
  QTest::qWait(50);
  const int area = w.centralWidget()->width();
  ASSERT_FALSE(w.compareCaption().isEmpty());
  EXPECT_GE(w.sceneView()->width(), 0.4 * area);
  EXPECT_GE(w.compareView()->width(), 0.4 * area);
}

TEST(LayoutGui, PanelsCollapseComeBackAndTheDefaultLayoutIsRestoredAndRemembered) {
  SEMGRASP_NEED_GL_PLATFORM();
  QSettings().clear();
  {
    app::MainWindow w(test::barrett());
    ASSERT_NO_FATAL_FAILURE(test::showAtDefaultSize(w));
    auto* tactile = w.findChild<QDockWidget*>("tactile");
    auto* hand = w.findChild<QDockWidget*>("hand");
    tactile->hide();  // the person closed one panel
    QTest::qWait(20);
    // Panels off: every dock goes, the 3-D view takes the window; on: the same docks come back.
    action(w, "panels")->trigger();
    QTest::qWait(20);
    for (auto* d : w.findChildren<QDockWidget*>()) EXPECT_FALSE(d->isVisible()) << d->objectName().toStdString();
    EXPECT_GT(widthShare(w), 0.95);
    action(w, "panels")->trigger();
    QTest::qWait(20);
    EXPECT_TRUE(hand->isVisible());
    EXPECT_FALSE(tactile->isVisible()) << "the panel the person had closed stays closed";
    // The default layout brings everything back where it was at first.
    hand->setFloating(true);
    action(w, "defaultLayout")->trigger();
    QTest::qWait(50);
    EXPECT_TRUE(tactile->isVisible());
    EXPECT_FALSE(hand->isFloating());
    EXPECT_EQ(w.dockWidgetArea(hand), Qt::RightDockWidgetArea);
    EXPECT_GE(widthShare(w), 0.60);
    // Remembered: a panel closed now is closed in the next session.
    tactile->hide();
    ASSERT_TRUE(w.close());
  }
  app::MainWindow again(test::barrett());
  again.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&again));
  EXPECT_FALSE(again.findChild<QDockWidget*>("tactile")->isVisible());
  EXPECT_TRUE(again.findChild<QDockWidget*>("hand")->isVisible());
}

TEST(LayoutGui, APlanResultAndFitViewKeepTheWholeHandInThePicture) {
  SEMGRASP_NEED_GL_PLATFORM();
  QSettings().clear();
  app::MainWindow w(test::barrett());
  ASSERT_NO_FATAL_FAILURE(test::openMugMapToPlan(w, "fit"));
  w.planningPanel()->targetBox()->setCurrentText("mujoco_mug");
  w.findChild<QDockWidget*>("hand")->raise();
  EXPECT_TRUE(w.planningPanel()->visibleRegion().isEmpty()) << "a tab behind the hand's panel";
  w.startPlanning("mujoco_mug", "pour-water");  // as --plan does, without the panel's button
  EXPECT_FALSE(w.planningPanel()->visibleRegion().isEmpty()) << "a plan brings its panel forward: its results are in sight";
  ASSERT_TRUE(w.planSession()->waitForJob(300000));
  ASSERT_NE(w.planSession()->report(), nullptr);
  ASSERT_FALSE(w.planSession()->report()->result.grasps.empty());
  QTest::qWait(50);
  EXPECT_TRUE(handInView(*w.sceneView())) << "the result on the target";
  EXPECT_TRUE(handInView(*w.compareView())) << "its exemplar on the source";
  // Zoomed in close, the hand leaves the picture; F frames it again.
  vtkCamera* cam = w.sceneView()->renderer()->GetActiveCamera();
  cam->Dolly(4.0);
  EXPECT_FALSE(handInView(*w.sceneView())) << "the check can fail";
  w.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&w)) << "the window must have the keyboard";
  w.sceneView()->setFocus();
  QTest::keyClick(w.sceneView(), Qt::Key_F);
  EXPECT_TRUE(handInView(*w.sceneView())) << "after Fit view";
  // Selecting another grasp frames it by itself.
  cam->Dolly(4.0);
  ASSERT_TRUE(w.showAuthoredGrasp(0));
  EXPECT_TRUE(handInView(*w.sceneView())) << "the exemplar selected in the grasp list";
}

}  // namespace
}  // namespace semgrasp
