// When the wrist handles go quiet, in the real window: over a grasp shown (just closed, a plan
// result, an authored grasp selected), and not over a hand that merely touches the object while
// a person poses it, whose handles must stay whole to be grabbed. A finger's slider nudged on a
// closed grasp keeps the fingers on the mug (contacts shown) but makes it the person's hand.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QTest>

#include "app/gui/main_window.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/hand_panel.h"
#include "widgets/planning_panel.h"
#include "widgets/scene_view.h"

namespace semgrasp {
namespace {

// One step of finger 1's slider (1/1000 of its range) inwards, as a person's nudge: it stays on the mug.
void nudgeFinger(app::MainWindow& w) {
  QSlider* finger = w.handPanel()->dofSlider(1);
  finger->setValue(finger->value() < finger->maximum() ? finger->value() + 1 : finger->value() - 1);
}

TEST(HandlesOverAGraspGui, QuietOverAGraspShownNotOverAHandThatTouches) {
  SEMGRASP_NEED_GL_PLATFORM();
  QSettings().clear();
  app::MainWindow w(test::barrett());
  ASSERT_NO_FATAL_FAILURE(test::showAtDefaultSize(w));
  test::mugMapWithExemplar(w, "handles-over-a-grasp");  // the exemplar closed on the source
  const widgets::SceneView& view = *w.sceneView();
  ASSERT_TRUE(view.wristHandlesVisible());
  EXPECT_TRUE(view.wristHandles().quiet()) << "just closed";

  nudgeFinger(w);
  ASSERT_GT(view.contactCount(), 0u) << "the fingers still touch the mug";
  EXPECT_FALSE(view.wristHandles().quiet()) << "a hand being posed that touches is not a grasp shown";

  QTest::mouseClick(w.handPanel()->closeButton(), Qt::LeftButton);
  EXPECT_TRUE(view.wristHandles().quiet()) << "closed with the panel's Close";
  EXPECT_TRUE(w.statusBar()->currentMessage().startsWith("closed: ")) << w.statusBar()->currentMessage().toStdString();

  nudgeFinger(w);
  ASSERT_FALSE(view.wristHandles().quiet());
  ASSERT_TRUE(w.showAuthoredGrasp(0));
  EXPECT_TRUE(view.wristHandles().quiet()) << "the authored grasp selected in the list";

  nudgeFinger(w);
  ASSERT_FALSE(view.wristHandles().quiet());
  w.planSession()->setPlannerParams(test::quickPlan());
  w.planningPanel()->targetBox()->setCurrentText("mujoco_mug");
  w.startPlanning("mujoco_mug", "pour-water");
  ASSERT_TRUE(w.planSession()->waitForJob(300000));
  ASSERT_NE(w.planSession()->report(), nullptr);
  ASSERT_FALSE(w.planSession()->report()->result.grasps.empty());
  EXPECT_TRUE(view.wristHandles().quiet()) << "the best result, shown on the target";
  nudgeFinger(w);
  EXPECT_FALSE(view.wristHandles().quiet()) << "the result moved by the person";
}

}  // namespace
}  // namespace semgrasp
