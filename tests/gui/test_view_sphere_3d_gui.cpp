// The 3-D view sphere in the main window's View sphere panel: a click on a point selects the same
// entry as a click on that entry's dot in the 2-D disk (and shows its depth view), a drag orbits
// without selecting, the selected entry's camera looks at the object from its point, and the
// hand's marker sits on the direction the hand was put on.
#include <gtest/gtest.h>

#include <QDockWidget>
#include <QTest>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "app/gui/main_window.h"
#include "core/geometry/view_sphere.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/label_colours.h"
#include "widgets/view_detail.h"
#include "widgets/view_sphere_3d.h"
#include "widgets/view_sphere_browser.h"

namespace semgrasp {
namespace {

// The window on the mug's coarse map with its exemplar, the View sphere tab in front and its 3-D
// sphere drawn.
void showTheSphere(app::MainWindow& w, const std::string& name) {
  ASSERT_NO_FATAL_FAILURE(test::showAtDefaultSize(w));
  test::mugMapWithExemplar(w, name);
  w.findChild<QDockWidget*>("viewSphere")->raise();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(w.viewSphere3d()));
  QTest::qWait(50);
}

TEST(ViewSphere3DGui, AClickOnAPointSelectsTheSameEntryAsTheDisk) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(test::barrett());
  ASSERT_NO_FATAL_FAILURE(showTheSphere(w, "sphere3d"));
  widgets::ViewSphere3D* sphere = w.viewSphere3d();
  ASSERT_EQ(sphere->selected(), w.viewSphere()->selected()) << "both start on the authored grasp's entry";
  // Entries spread over the visible side: the authored one, and others the camera faces.
  std::vector<long> entries;
  for (size_t e = 0; e < w.document()->map()->size(); ++e)
    if (!w.document()->map()->entries[e].grasps.empty()) entries.push_back(static_cast<long>(e));
  ASSERT_EQ(entries.size(), 1u);
  std::vector<long> facing;
  for (size_t e = 0; e < w.document()->map()->size(); ++e)
    if (!sphere->entryPosition(static_cast<long>(e)).isNull()) facing.push_back(static_cast<long>(e));
  EXPECT_LT(facing.size(), w.document()->map()->size()) << "the far side is not clickable";
  for (size_t k = 0; k < 5 && !facing.empty(); ++k) entries.push_back(facing[k * facing.size() / 5]);
  ASSERT_GE(entries.size(), 4u);
  for (const long e : entries) {
    QTest::mouseClick(sphere, Qt::LeftButton, {}, sphere->entryPosition(e).toPoint());
    EXPECT_EQ(sphere->selected(), e);
    EXPECT_EQ(w.viewSphere()->selected(), e) << "the disk follows the 3-D click";
    EXPECT_EQ(w.viewDetail()->entry(), e) << "and the entry's depth view is shown";
    const long before = e == entries[0] ? entries[1] : entries[0];
    QTest::mouseClick(w.viewSphere(), Qt::LeftButton, {}, w.viewSphere()->entryPosition(before).toPoint());
    EXPECT_EQ(sphere->selected(), before) << "and the 3-D sphere follows the disk";
  }
  // The authored entry wears its label's colour on both; an empty one is grey.
  EXPECT_NE(widgets::entryColour(*w.document()->map(), w.document()->map()->entries[static_cast<size_t>(entries[0])]), widgets::kEmptyEntryColour);
  // A drag orbits the camera and selects nothing.
  const long kept = sphere->selected();
  Eigen::Vector3d eye0, eye1;
  sphere->renderer()->GetActiveCamera()->GetPosition(eye0.data());
  const QPoint from = sphere->rect().center();
  QTest::mousePress(sphere, Qt::LeftButton, {}, from);
  for (int k = 1; k <= 10; ++k) QTest::mouseMove(sphere, from + QPoint(8 * k, 3 * k));
  QTest::mouseRelease(sphere, Qt::LeftButton, {}, from + QPoint(80, 30));
  sphere->renderer()->GetActiveCamera()->GetPosition(eye1.data());
  EXPECT_GT((eye1 - eye0).norm(), 0.1 * sphere->radius()) << "the sphere turned";
  EXPECT_EQ(sphere->selected(), kept);
}

// The selected entry's camera glyph, read from the geometry drawn: its eye on the entry's point,
// its base towards the object (the sphere's centre), for entries clicked all round the sphere.
TEST(ViewSphere3DGui, TheSelectedEntrysCameraSitsOnItsPointAndLooksAtTheObject) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(test::barrett());
  ASSERT_NO_FATAL_FAILURE(showTheSphere(w, "sphere3d-glyph"));
  widgets::ViewSphere3D* sphere = w.viewSphere3d();
  const Eigen::Vector3d centre = w.session()->object()->mesh.bounds().center();
  std::vector<long> facing;
  for (size_t e = 0; e < w.document()->map()->size(); ++e)
    if (!sphere->entryPosition(static_cast<long>(e)).isNull()) facing.push_back(static_cast<long>(e));
  ASSERT_GE(facing.size(), 5u);
  for (size_t k = 0; k < 5; ++k) {
    const long e = facing[k * facing.size() / 5];
    QTest::mouseClick(sphere, Qt::LeftButton, {}, sphere->entryPosition(e).toPoint());
    ASSERT_EQ(sphere->selected(), e);
    const auto glyph = sphere->cameraGlyph();
    ASSERT_TRUE(glyph.has_value()) << "entry " << e;
    // Rounding only: the glyph is placed by one rigid transform and a scale.
    EXPECT_LT((glyph->eye - sphere->pointOf(e)).norm(), 1e-9 * sphere->radius()) << "entry " << e;
    EXPECT_LT(angleBetweenDeg(glyph->baseCentre - glyph->eye, centre - glyph->eye), 0.01) << "entry " << e << ": it looks at the object";
  }
  sphere->setSelected(-1);
  EXPECT_FALSE(sphere->cameraGlyph().has_value()) << "no entry, no camera";
}

TEST(ViewSphere3DGui, TheHandsMarkerSitsOnTheDirectionItWasPutOn) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(test::barrett());
  w.show();
  test::mugMapWithExemplar(w, "sphere3d-hand");
  widgets::ViewSphere3D* sphere = w.viewSphere3d();
  const long n = static_cast<long>(w.document()->map()->size());
  for (const long e : {n / 4, n / 2, 3 * n / 4}) {
    w.snapHandToEntry(e);
    const Eigen::Vector3d centre = w.session()->object()->mesh.bounds().center();  // the source's: the sphere's centre
    const Eigen::Vector3d marker = sphere->handMarker() - centre, point = sphere->pointOf(e) - centre;
    // The hand is aimed at the box centre along the entry's radius: a few degrees of slack for
    // the start pose's contact move, which keeps the direction.
    EXPECT_LT(angleBetweenDeg(marker, point), 3.0) << "entry " << e;
    EXPECT_NEAR(marker.norm(), sphere->radius(), 1e-9);
  }
}

}  // namespace
}  // namespace semgrasp
