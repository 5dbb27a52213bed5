// The wrist handles over a closed grasp, in the real window: drawn on top of the scene, they must
// not hide the hand they sit in. The measure is what a person sees inside the hand's projected
// box: the share of its pixels that the handles change by more than a quarter of the colour range
// (64 of 255 in some channel), between the view drawn with View > Wrist handles on and off. An
// opaque gizmo changes its full colour difference there (100 to 200 on the blue hand); a quiet
// one at most kQuietOpacity of it (about 40), under the bar. Measured when written (llvmpipe,
// Xvfb, the exemplar on the source mug at 1600 x 1000): opaque handles cover 6.4 % of the box,
// quiet ones 0.003 %, and change 6.5 % of it by more than 8 (they are still there to grab).
// The bar, 0.5 %, is a thirteenth of what the opaque handles cover.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QMouseEvent>
#include <QSettings>
#include <QTest>
#include <vtkRenderer.h>

#include "app/gui/main_window.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/scene_view.h"

namespace semgrasp {
namespace {

using Handle = widgets::WristHandles::Handle;

// Share of the pixels inside `box` (widget pixels) that differ by more than `tol` in a channel.
double coveredShare(const QImage& a, const QImage& b, const QRect& box, int tol) {
  const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
  const QRect in = box.intersected(x.rect());
  long changed = 0;
  for (int r = in.top(); r <= in.bottom(); ++r)
    for (int c = in.left(); c <= in.right(); ++c) {
      const QRgb p = x.pixel(c, r), q = y.pixel(c, r);
      changed += std::abs(qRed(p) - qRed(q)) > tol || std::abs(qGreen(p) - qGreen(q)) > tol || std::abs(qBlue(p) - qBlue(q)) > tol;
    }
  return in.isEmpty() ? 0.0 : static_cast<double>(changed) / (static_cast<double>(in.width()) * in.height());
}

TEST(GraspUnderHandlesGui, TheClosedGraspShowsThroughTheWristHandles) {
  SEMGRASP_NEED_GL_PLATFORM();
  QSettings().clear();
  app::MainWindow w(test::barrett());
  ASSERT_NO_FATAL_FAILURE(test::showAtDefaultSize(w));
  test::mugMapWithExemplar(w, "handles-quiet");  // the exemplar closed on the source, as the authoring shot
  w.fitView();
  QTest::qWait(50);
  widgets::SceneView* view = w.sceneView();
  auto* handles = w.findChild<QAction*>("wristHandles");
  ASSERT_NE(handles, nullptr);
  ASSERT_TRUE(handles->isChecked()) << "on by default";
  ASSERT_GT(view->contactCount(), 0u) << "a closed grasp is shown";
  ASSERT_TRUE(view->wristHandlesVisible());
  EXPECT_TRUE(view->wristHandles().quiet());
  const double dpr = view->devicePixelRatioF();
  const QRectF handF = view->handScreenBounds();
  ASSERT_FALSE(handF.isEmpty());
  const QRect hand(QPoint(static_cast<int>(handF.left() * dpr), static_cast<int>(handF.top() * dpr)),
                   QPoint(static_cast<int>(handF.right() * dpr), static_cast<int>(handF.bottom() * dpr)));
  const QImage with = view->renderToImage();
  handles->setChecked(false);
  const QImage without = view->renderToImage();
  handles->setChecked(true);
  with.save(QString::fromStdString(test::outputDir() + "/grasp_under_handles.png"));
  const double covered = coveredShare(with, without, hand, 64);
  EXPECT_LT(covered, 0.005) << "share of the hand's box the handles cover";
  // Still there, faint: a person sees where to grab them.
  EXPECT_GT(coveredShare(with, without, hand, 8), 0.01) << "the quiet handles are drawn";

  // A hovered handle is drawn whole, so the one about to turn the wrist stands out.
  const Eigen::Vector3d p = view->wristHandles().grabPoint(Handle::TurnZ);
  vtkRenderer* r = view->renderer();
  r->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  r->WorldToDisplay();
  const QPointF at(r->GetDisplayPoint()[0] / dpr, (view->height() * dpr - 1.0 - r->GetDisplayPoint()[1]) / dpr);
  QMouseEvent hover(QEvent::MouseMove, at, view->mapToGlobal(at), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(view, &hover);
  ASSERT_EQ(view->wristHandles().highlight(), Handle::TurnZ);
  EXPECT_DOUBLE_EQ(view->wristHandles().opacity(Handle::TurnZ), 1.0);
  EXPECT_DOUBLE_EQ(view->wristHandles().opacity(Handle::TurnX), widgets::WristHandles::kQuietOpacity);

  // The hand backed off the mug touches nothing: no grasp to see, so the handles are whole for posing it.
  HandState away = w.session()->state();
  away.wrist.translation() -= 0.10 * away.wrist.linear().col(2);  // along the approach axis, away from the mug
  w.session()->setState(away);
  EXPECT_EQ(view->contactCount(), 0u);
  EXPECT_FALSE(view->wristHandles().quiet());
}

}  // namespace
}  // namespace semgrasp
