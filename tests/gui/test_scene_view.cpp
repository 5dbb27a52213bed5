// The 3-D view through the project's Qt6/VTK bridge, on a real GL platform (xcb under Xvfb):
// it draws the object, the table and the hand; it follows hand states; the mouse turns the camera.
#include <gtest/gtest.h>

#include <QGuiApplication>
#include <QTest>
#include <cmath>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "core/contact/pregrasp_spec.h"
#include "core/contact/grasp_placement.h"
#include "core/grasp/grasp_outcome.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/scene_view.h"

namespace semgrasp {
namespace {

TEST(SceneView, DrawsObjectTableAndHand) {
  SEMGRASP_NEED_GL_PLATFORM();
  widgets::SceneView view;
  ASSERT_NO_FATAL_FAILURE(test::showAtSize(view, 640, 480));
  const QImage empty = view.renderToImage();
  const ObjectModel mug = loadObject("ycb_025_mug", test::modelsDir());
  view.setObject(mug);
  const QImage withMug = view.renderToImage();
  EXPECT_EQ(view.objectTriangles(), static_cast<int>(mug.mesh.triangles.size()));
  // The mug covers a good part of the frame; nothing but the table is drawn without it.
  EXPECT_GT(test::changedFraction(empty, withMug), 0.05);
  auto hand = HandModel::loadDefault();
  view.setHand(hand);
  HandState s = hand->stateFromDofs(wristOnViewSphere(*hand, mug.mesh.bounds().center(), {20, 180}, 0.25, M_PI / 2),
                                    Eigen::VectorXd::Zero(4));
  const GraspWorld world(hand, mug.mesh, {true, 0.0});
  approachToContact(world, s, 0.3, kContactGapM, nullptr);
  const GraspOutcome g = closeAndEvaluate(world, s);
  view.setHandState(g.grasp.state);
  view.setContacts(g.grasp.contacts, 0.5);
  const QImage grasp = view.renderToImage();
  EXPECT_EQ(view.contactCount(), g.grasp.contacts.size());
  EXPECT_GT(test::bluishFraction(grasp), 0.02) << "the hand is drawn";
  EXPECT_LT(test::bluishFraction(withMug), 0.001);
  grasp.save(QString::fromStdString(test::outputDir() + "/scene_view_grasp.png"));
}

TEST(SceneView, MouseDragTurnsTheCamera) {
  SEMGRASP_NEED_GL_PLATFORM();
  widgets::SceneView view;
  ASSERT_NO_FATAL_FAILURE(test::showAtSize(view, 400, 300));
  view.setObject(loadObject("ycb_025_mug", test::modelsDir()));
  view.renderToImage();
  double before[3], after[3];
  view.renderer()->GetActiveCamera()->GetPosition(before);
  QTest::mousePress(&view, Qt::LeftButton, {}, QPoint(200, 150));
  QTest::mouseMove(&view, QPoint(260, 150));
  QTest::mouseRelease(&view, Qt::LeftButton, {}, QPoint(260, 150));
  view.renderer()->GetActiveCamera()->GetPosition(after);
  EXPECT_GT(std::hypot(after[0] - before[0], after[1] - before[1]), 0.01) << "a drag to the right orbits the camera";
}

// Half the pixels per axis (the bench's lower-resolution case): VTK renders a quarter of the
// pixels and the frame is scaled up to fill the whole view, the same picture with softer edges
// and lines twice as thick. Back at 1 it is the same frame to the pixel.
TEST(SceneView, AHalfResolutionFrameFillsTheView) {
  SEMGRASP_NEED_GL_PLATFORM();
  widgets::SceneView view;
  ASSERT_NO_FATAL_FAILURE(test::showAtSize(view, 640, 480));
  view.setObject(loadObject("ycb_025_mug", test::modelsDir()));
  const QImage full = view.renderToImage();
  view.setRenderScale(0.5);
  EXPECT_EQ(view.renderWindow()->GetSize()[0], static_cast<int>(std::lround(320 * view.devicePixelRatioF())));
  const QImage half = view.renderToImage();
  ASSERT_EQ(half.size(), full.size());
  // Compared in blocks of 8 x 8 pixels (the thicker lines and softer edges average out, within
  // test::changedFraction's default 24 of 255): the two pictures agree nearly everywhere. The
  // frame left in one quarter, or stretched wrong, would not.
  auto blocks = [](const QImage& i) { return i.scaled(80, 60, Qt::IgnoreAspectRatio, Qt::SmoothTransformation); };
  const double moved = test::changedFraction(blocks(full), blocks(half));
  EXPECT_LT(moved, 0.05);
  view.setRenderScale(1.0);
  EXPECT_EQ(test::changedFraction(full, view.renderToImage(), 0), 0.0);
}

}  // namespace
}  // namespace semgrasp

