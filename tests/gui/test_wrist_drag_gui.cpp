// The wrist handles in the main window: dragging the approach arrow in the 3-D view moves the
// session's hand along its approach axis, and the hand panel's wrist fields and the evaluation
// follow, as they do for a slider.
#include <gtest/gtest.h>

#include <QTest>
#include <vtkRenderer.h>

#include "app/gui/main_window.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/hand_panel.h"
#include "widgets/scene_view.h"
#include "widgets/wrist_handles.h"

namespace semgrasp {
namespace {

using Handle = widgets::WristHandles::Handle;

QPoint onScreen(widgets::SceneView* view, const Eigen::Vector3d& p) {
  vtkRenderer* r = view->renderer();
  r->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  r->WorldToDisplay();
  const double dpr = view->devicePixelRatioF();
  return {static_cast<int>(std::lround(r->GetDisplayPoint()[0] / dpr)),
          static_cast<int>(std::lround((view->height() * dpr - 1.0 - r->GetDisplayPoint()[1]) / dpr))};
}

TEST(WristDragGui, TheApproachArrowMovesTheHand) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(test::barrett());
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(w.openObject("ycb_025_mug", true));
  widgets::SceneView* view = w.sceneView();
  ASSERT_TRUE(view->wristHandlesVisible()) << "shown by default (View > Wrist handles)";
  view->renderToImage();
  const Eigen::Isometry3d before = w.session()->state().wrist;
  const Eigen::Vector3d axis = before.linear().col(2);  // the approach axis
  const Eigen::Vector3d grab = view->wristHandles().grabPoint(Handle::MoveZ);
  const QPoint from = onScreen(view, grab);
  // Away from the object by 2 cm along the approach axis, in a few mouse moves.
  const QPoint to = onScreen(view, grab - 0.02 * axis);
  ASSERT_GT((to - from).manhattanLength(), 8) << "the arrow is not seen end-on";
  QTest::mouseMove(view, from);
  QTest::mousePress(view, Qt::LeftButton, {}, from);
  for (int k = 1; k <= 4; ++k) QTest::mouseMove(view, from + (to - from) * k / 4);
  QTest::mouseRelease(view, Qt::LeftButton, {}, to);
  const Eigen::Vector3d moved = w.session()->state().wrist.translation() - before.translation();
  EXPECT_NEAR(moved.dot(-axis), 0.02, 0.004) << "along the approach axis, backwards";
  EXPECT_LT((moved - moved.dot(axis) * axis).norm(), 1e-6) << "and nowhere else";
  EXPECT_TRUE(w.session()->state().wrist.linear().isApprox(before.linear(), 1e-9)) << "not turned";
  EXPECT_NEAR(w.handPanel()->wrist().translation().z(), w.session()->state().wrist.translation().z(), 1e-6) << "the fields follow";
  EXPECT_TRUE(w.session()->outcome().grasp.contacts.empty()) << "pulled back off the mug, the hand touches nothing";
}

}  // namespace
}  // namespace semgrasp
