// The wrist drag handles of the 3-D view, driven with the mouse like a person: a handle's screen
// position comes from the renderer (world to display), the mouse presses there, moves and lets go,
// and the view must ask for a wrist moved along, or turned about, the right wrist axis. Needs the
// xcb platform (xvfb-run), as every test with a 3-D view.
#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>
#include <QTest>
#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <memory>
#include <vector>

#include "core/contact/pregrasp_spec.h"
#include "core/contact/auto_grasp.h"
#include "core/contact/grasp_placement.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/scene_view.h"

namespace semgrasp {
namespace {

using Handle = widgets::WristHandles::Handle;
constexpr double kDeg = M_PI / 180.0;

class WristHandles : public ::testing::Test {
 protected:
  void SetUp() override {
    SEMGRASP_NEED_GL_PLATFORM();
    view = std::make_unique<widgets::SceneView>();
    ASSERT_NO_FATAL_FAILURE(test::showAtSize(*view, 640, 480));
    mug = loadObject("ycb_025_mug", test::modelsDir());
    view->setObject(mug);
    hand = test::barrett();
    view->setHand(hand);
    // The owner's part, as the main window does it: the hand follows what the handles ask for.
    QObject::connect(view.get(), &widgets::SceneView::wristDragged, [this](const Eigen::Isometry3d& w) {
      dragged.push_back(w);
      state.wrist = w;
      view->setHandState(state);
    });
    QObject::connect(view.get(), &widgets::SceneView::wristDragFinished, [this] { ++finished; });
  }

  // The wrist above the mug, turned so that the gizmo is seen along `toCameraInWrist` (wrist frame).
  void placeWrist(const Eigen::Vector3d& toCameraInWrist) {
    const Eigen::Vector3d o = mug.mesh.bounds().center() + Eigen::Vector3d(0.0, 0.0, 0.10);
    double cam[3];
    view->renderer()->GetActiveCamera()->GetPosition(cam);
    const Eigen::Vector3d toCamera = (Eigen::Vector3d(cam[0], cam[1], cam[2]) - o).normalized();
    Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
    wrist.linear() = Eigen::Quaterniond::FromTwoVectors(toCameraInWrist.normalized(), toCamera).toRotationMatrix();
    wrist.translation() = o;
    state = hand->stateFromDofs(wrist, Eigen::VectorXd::Zero(4));
    view->setHandState(state);
    view->setWristHandlesVisible(true);
    view->renderToImage();
  }

  Eigen::Vector2d display(const Eigen::Vector3d& p) const {
    vtkRenderer* r = view->renderer();
    r->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    r->WorldToDisplay();
    return {r->GetDisplayPoint()[0], r->GetDisplayPoint()[1]};
  }
  QPoint mouseAt(const Eigen::Vector2d& d) const {  // VTK display (y up) -> widget position
    const double dpr = view->devicePixelRatioF();
    return {static_cast<int>(std::lround(d.x() / dpr)), static_cast<int>(std::lround((view->height() * dpr - 1.0 - d.y()) / dpr))};
  }
  Handle under(const QPoint& p) const {  // what the view itself picks at a widget position
    const double dpr = view->devicePixelRatioF();
    return view->wristHandles().pick(p.x() * dpr, view->height() * dpr - 1.0 - p.y() * dpr);
  }
  // Press on the first point, move through the others, release on the last.
  void drag(const std::vector<QPoint>& path) {
    QTest::mouseMove(view.get(), path.front());
    QTest::mousePress(view.get(), Qt::LeftButton, {}, path.front());
    for (size_t k = 1; k < path.size(); ++k) QTest::mouseMove(view.get(), path[k]);
    QTest::mouseRelease(view.get(), Qt::LeftButton, {}, path.back());
  }
  Eigen::Vector3d axis(int i) const { return state.wrist.linear().col(i); }

  std::unique_ptr<widgets::SceneView> view;
  ObjectModel mug;
  std::shared_ptr<const HandModel> hand;
  HandState state;
  std::vector<Eigen::Isometry3d> dragged;
  int finished = 0;
};

TEST_F(WristHandles, ArrowDragMovesTheWristAlongItsAxis) {
  placeWrist({1.0, 1.0, 1.0});  // all three arrows equally foreshortened
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("axis " + std::to_string(i));
    const Handle h = static_cast<Handle>(i);
    const Eigen::Isometry3d start = state.wrist;
    const Eigen::Vector3d d = axis(i), p = view->wristHandles().grabPoint(h);
    const double moveM = 0.02;
    const QPoint a = mouseAt(display(p)), b = mouseAt(display(p + moveM * d));
    const double pixels = std::hypot(b.x() - a.x(), b.y() - a.y());
    ASSERT_GT(pixels, 15.0) << "the arrow must be seen across, not end-on";
    ASSERT_EQ(under(a), h);
    // A hover sent straight to the view: QTest::mouseMove without a button was seen not to
    // arrive at all in a fresh X server under CTest.
    QMouseEvent hover(QEvent::MouseMove, QPointF(a), QPointF(view->mapToGlobal(a)), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(view.get(), &hover);
    EXPECT_EQ(view->wristHandles().highlight(), h) << "the hovered handle lights up";
    dragged.clear();
    finished = 0;
    std::vector<QPoint> path;
    for (int k = 0; k <= 5; ++k) path.push_back(a + (b - a) * k / 5);
    drag(path);
    ASSERT_EQ(dragged.size(), 5u) << "one wrist per mouse move";
    EXPECT_EQ(finished, 1);
    const Eigen::Vector3d moved = dragged.back().translation() - start.translation();
    EXPECT_NEAR(moved.dot(d), moveM, 2.0 * moveM / pixels + 1e-4) << "within two pixels' worth";
    EXPECT_LT((moved - moved.dot(d) * d).norm(), 1e-9) << "only along the axis";
    EXPECT_TRUE(dragged.back().linear().isApprox(start.linear(), 1e-12));
    for (size_t k = 1; k < dragged.size(); ++k)
      EXPECT_GT((dragged[k].translation() - start.translation()).dot(d), (dragged[k - 1].translation() - start.translation()).dot(d))
          << "the wrist follows the mouse step by step";
    EXPECT_TRUE(view->wristHandles().pose().isApprox(dragged.back(), 1e-12)) << "the handles moved with the drag";
  }
}

TEST_F(WristHandles, RingDragTurnsTheWristAboutItsAxis) {
  placeWrist({1.0, 1.0, 1.0});  // every ring seen at 35 degrees from edge-on
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("axis " + std::to_string(i));
    const Handle h = static_cast<Handle>(3 + i);
    const Eigen::Isometry3d start = state.wrist;
    const double from = 45.0 * kDeg, turn = 30.0 * kDeg;
    // Along the ring as it stands before the press (it turns under the mouse).
    std::vector<QPoint> path;
    for (int k = 0; k <= 6; ++k) path.push_back(mouseAt(display(view->wristHandles().grabPoint(h, from + turn * k / 6))));
    ASSERT_EQ(under(path.front()), h);
    dragged.clear();
    drag(path);
    ASSERT_EQ(dragged.size(), 6u);
    const Eigen::AngleAxisd rel(dragged.back().linear() * start.linear().transpose());
    EXPECT_NEAR(rel.angle(), turn, 3.0 * kDeg);
    EXPECT_GT(rel.axis().dot(start.linear().col(i)), 0.999) << "about the wrist's own axis, counter-clockwise";
    EXPECT_LT((dragged.back().translation() - start.translation()).norm(), 1e-12) << "about the wrist origin";
  }
  view->renderToImage().save(QString::fromStdString(test::outputDir() + "/wrist_handles_turned.png"));
}

TEST_F(WristHandles, EdgeOnRingTurnsAlongItsTangent) {
  placeWrist({1.0, 1.0, 0.15});  // the z ring nearly edge-on: a thin ellipse
  const Eigen::Isometry3d start = state.wrist;
  const double from = 45.0 * kDeg, turn = 15.0 * kDeg;  // at 45 degrees the ring faces the camera
  std::vector<QPoint> path;
  for (int k = 0; k <= 3; ++k) path.push_back(mouseAt(display(view->wristHandles().grabPoint(Handle::TurnZ, from + turn * k / 3))));
  ASSERT_EQ(under(path.front()), Handle::TurnZ);
  drag(path);
  ASSERT_FALSE(dragged.empty());
  const Eigen::AngleAxisd rel(dragged.back().linear() * start.linear().transpose());
  EXPECT_NEAR(rel.angle(), turn, 3.0 * kDeg);
  EXPECT_GT(rel.axis().dot(start.linear().col(2)), 0.999);
}

TEST_F(WristHandles, ShiftSnapsToFiveMillimetres) {
  placeWrist({1.0, 1.0, 1.0});
  const Eigen::Isometry3d start = state.wrist;
  const Eigen::Vector3d p = view->wristHandles().grabPoint(Handle::MoveX);
  const QPoint a = mouseAt(display(p)), b = mouseAt(display(p + 0.014 * axis(0)));
  QTest::mousePress(view.get(), Qt::LeftButton, {}, a);
  QMouseEvent move(QEvent::MouseMove, QPointF(b), view->mapToGlobal(QPointF(b)), Qt::NoButton, Qt::LeftButton, Qt::ShiftModifier);
  QApplication::sendEvent(view.get(), &move);
  QTest::mouseRelease(view.get(), Qt::LeftButton, {}, b);
  ASSERT_EQ(dragged.size(), 1u);
  EXPECT_NEAR((dragged.back().translation() - start.translation()).dot(start.linear().col(0)), 0.015, 1e-9);
}

TEST_F(WristHandles, EscapePutsTheWristBack) {
  placeWrist({1.0, 1.0, 1.0});
  const Eigen::Isometry3d start = state.wrist;
  const Eigen::Vector3d p = view->wristHandles().grabPoint(Handle::MoveZ);
  const QPoint a = mouseAt(display(p)), b = mouseAt(display(p + 0.03 * axis(2)));
  QTest::mousePress(view.get(), Qt::LeftButton, {}, a);
  QTest::mouseMove(view.get(), b);
  ASSERT_EQ(dragged.size(), 1u);
  EXPECT_GT((dragged.back().translation() - start.translation()).norm(), 0.01);
  QTest::keyClick(view.get(), Qt::Key_Escape);
  QTest::mouseMove(view.get(), a);  // the rest of the gesture does nothing
  QTest::mouseRelease(view.get(), Qt::LeftButton, {}, a);
  ASSERT_EQ(dragged.size(), 2u);
  EXPECT_TRUE(dragged.back().isApprox(start, 1e-12));
  EXPECT_EQ(finished, 1);
  EXPECT_FALSE(view->wristHandles().dragging());
}

TEST_F(WristHandles, DragOffTheHandlesTurnsTheCamera) {
  placeWrist({1.0, 1.0, 1.0});
  double before[3], after[3];
  view->renderer()->GetActiveCamera()->GetPosition(before);
  const QPoint a(40, 440), b(120, 440);  // bottom left: the table, far from the gizmo
  ASSERT_EQ(under(a), Handle::None);
  drag({a, (a + b) / 2, b});
  view->renderer()->GetActiveCamera()->GetPosition(after);
  EXPECT_TRUE(dragged.empty());
  EXPECT_EQ(finished, 0);
  EXPECT_GT(std::hypot(after[0] - before[0], after[1] - before[1]), 0.01) << "the camera orbits";

  // Hidden handles are not there for the mouse: a drag where an arrow was turns the camera.
  view->resetCamera();
  view->renderToImage();
  const QPoint onArrow = mouseAt(display(view->wristHandles().grabPoint(Handle::MoveX)));
  ASSERT_EQ(under(onArrow), Handle::MoveX);
  view->setWristHandlesVisible(false);
  EXPECT_EQ(under(onArrow), Handle::None);
  view->renderer()->GetActiveCamera()->GetPosition(before);
  drag({onArrow, onArrow + QPoint(30, 0), onArrow + QPoint(60, 0)});
  view->renderer()->GetActiveCamera()->GetPosition(after);
  EXPECT_TRUE(dragged.empty());
  EXPECT_GT(std::hypot(after[0] - before[0], after[1] - before[1]), 0.01);
}

TEST_F(WristHandles, FollowTheHandStateAndAreDrawnOnTop) {
  // A hand brought up to the mug: the wrist inside the hand's base, which the gizmo shows through.
  state = hand->stateFromDofs(wristOnViewSphere(*hand, mug.mesh.bounds().center(), {20, 180}, 0.25, M_PI / 2),
                              Eigen::VectorXd::Zero(4));
  approachToContact(GraspWorld(hand, mug.mesh, {true, 0.0}), state, 0.3, kContactGapM, nullptr);
  const Eigen::Isometry3d wrist = state.wrist;
  view->setHandState(state);
  const QImage plain = view->renderToImage();
  EXPECT_FALSE(view->wristHandlesVisible()) << "hidden until asked for";
  view->setWristHandlesVisible(true);
  EXPECT_TRUE(view->wristHandlesVisible());
  EXPECT_TRUE(view->wristHandles().pose().isApprox(wrist, 1e-12));
  const double size = view->wristHandles().size();
  EXPECT_GE(size, 0.03);
  EXPECT_LE(size, 0.06);
  const QImage shown = view->renderToImage();
  shown.save(QString::fromStdString(test::outputDir() + "/wrist_handles.png"));
  EXPECT_GT(test::changedFraction(plain, shown), 0.005) << "the gizmo is drawn";
  // Each handle is visible in its colour where it is grabbed, even inside the hand.
  const QImage rgb = shown.convertToFormat(QImage::Format_RGB32);
  const double dpr = view->devicePixelRatioF();
  for (int i = 0; i < 3; ++i) {
    const QPoint at = mouseAt(display(view->wristHandles().grabPoint(static_cast<Handle>(i)))) * dpr;
    const QRgb c = rgb.pixel(at);
    const int channel[3] = {qRed(c), qGreen(c), qBlue(c)};
    EXPECT_GT(channel[i], channel[(i + 1) % 3] + 40) << "arrow " << i << " at " << at.x() << "," << at.y();
    EXPECT_GT(channel[i], channel[(i + 2) % 3] + 40) << "arrow " << i;
  }
  // A new state moves them: no drag needed.
  Eigen::Isometry3d moved = wrist;
  moved.translation() += Eigen::Vector3d(0.0, 0.0, 0.05);
  state.wrist = moved;
  view->setHandState(state);
  EXPECT_TRUE(view->wristHandles().pose().isApprox(moved, 1e-12));
  // Without a hand there is nothing to drag.
  view->setHand(nullptr);
  EXPECT_FALSE(view->wristHandlesVisible());
  view->setHand(hand);
  EXPECT_TRUE(view->wristHandlesVisible());
}

}  // namespace
}  // namespace semgrasp
