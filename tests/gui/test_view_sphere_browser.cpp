// ViewSphereBrowser on the offscreen platform: a coarse map of the YCB mug projected from above,
// entries found under the pointer, grasp bags shown in colour, and clicks reported.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <cmath>

#include "core/map/map_builder.h"
#include "tests/support/test_support.h"
#include "widgets/view_sphere_browser.h"

namespace semgrasp::widgets {
namespace {

// 10-degree sphere at 64 px: lat 0..80 x lon 0..350, 324 entries, built once.
std::shared_ptr<const AffordanceMap> mugMap() {
  static const auto map = [] {
    MapBuildParams p;
    p.sphere.stepDeg = 10;
    p.camera.width = p.camera.height = 64;
    return std::make_shared<const AffordanceMap>(buildMap(loadObject("ycb_025_mug", test::modelsDir()), p));
  }();
  return map;
}

long entryOf(const AffordanceMap& m, double lat, double lon) {
  for (size_t i = 0; i < m.size(); ++i)
    if (m.entries[i].direction.latDeg == lat && m.entries[i].direction.lonDeg == lon) return static_cast<long>(i);
  return -1;
}

double distance(const QPointF& a, const QPointF& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

TEST(ViewSphereBrowser, ProjectsTheUpperHemisphereFromAbove) {
  ViewSphereBrowser b;
  b.resize(360, 360);
  b.setMap(mugMap());
  const AffordanceMap& m = *mugMap();
  ASSERT_EQ(m.size(), 324u);
  const QPointF c = b.centre();
  long nearest = -1;
  for (size_t i = 0; i < m.size(); ++i) {
    const QPointF p = b.entryPosition(static_cast<long>(i));
    EXPECT_TRUE(QRectF(b.rect()).contains(p)) << "entry " << i << " leaves the widget";
    if (nearest < 0 || distance(p, c) < distance(b.entryPosition(nearest), c)) nearest = static_cast<long>(i);
    // Equidistant: the radius is proportional to the angle from the zenith. 1e-9: rounding only.
    const double expected = b.horizonRadius() * (90 - m.entries[i].direction.latDeg) / 90;
    EXPECT_NEAR(distance(p, c), expected, 1e-9) << i;
  }
  EXPECT_EQ(m.entries[static_cast<size_t>(nearest)].direction.latDeg, 80.0) << "the highest ring is innermost";
  EXPECT_GT(b.horizonRadius(), 100.0);  // the sphere uses most of a 360 px widget
}

TEST(ViewSphereBrowser, LongitudeZeroIsRightAndNinetyIsUp) {
  ViewSphereBrowser b;
  b.resize(500, 300);  // not square: the projection must stay circular and centred
  b.setMap(mugMap());
  const AffordanceMap& m = *mugMap();
  const QPointF c = b.centre();
  const QPointF lon0 = b.entryPosition(entryOf(m, 30, 0)), lon90 = b.entryPosition(entryOf(m, 30, 90));
  const QPointF lon180 = b.entryPosition(entryOf(m, 30, 180)), lon270 = b.entryPosition(entryOf(m, 30, 270));
  EXPECT_GT(lon0.x(), c.x() + 50);
  EXPECT_NEAR(lon0.y(), c.y(), 1e-9);
  EXPECT_LT(lon90.y(), c.y() - 50);  // screen y grows down
  EXPECT_NEAR(lon90.x(), c.x(), 1e-9);
  EXPECT_LT(lon180.x(), c.x() - 50);
  EXPECT_GT(lon270.y(), c.y() + 50);
  EXPECT_NEAR(distance(lon0, c), distance(lon90, c), 1e-9);
  // Counter-clockwise: lon 40 lies between lon 0 and lon 90, up and to the right.
  const QPointF lon40 = b.entryPosition(entryOf(m, 30, 40));
  EXPECT_GT(lon40.x(), c.x());
  EXPECT_LT(lon40.y(), c.y());
  EXPECT_TRUE(b.hasHeightForWidth());
  EXPECT_EQ(b.heightForWidth(300), 300);
}

TEST(ViewSphereBrowser, FindsTheEntryUnderThePointer) {
  ViewSphereBrowser b;
  b.resize(360, 360);
  EXPECT_EQ(b.entryAt(b.centre()), -1) << "no map, no entries";
  EXPECT_TRUE(b.entryPosition(0).isNull());
  b.setMap(mugMap());
  for (const long i : {0L, 1L, 17L, 35L, 36L, 100L, 200L, 288L, 300L, 323L})
    EXPECT_EQ(b.entryAt(b.entryPosition(i)), i);
  // A couple of pixels off still hits a dot on an outer ring; a corner is nowhere near one.
  const long e = entryOf(*mugMap(), 10, 120);
  EXPECT_EQ(b.entryAt(b.entryPosition(e) + QPointF(2, -2)), e);
  EXPECT_EQ(b.entryAt(QPointF(2, 2)), -1);
  EXPECT_EQ(b.entryAt(QPointF(-1, -1)), -1);
  EXPECT_EQ(b.entryPosition(324).isNull(), true);
  b.setMap(nullptr);
  EXPECT_EQ(b.entryAt(b.centre()), -1);
}

TEST(ViewSphereBrowser, ShowsWhichBagsHoldGrasps) {
  auto map = std::make_shared<AffordanceMap>(*mugMap());
  const long withGrasp = entryOf(*map, 30, 270), empty = entryOf(*map, 30, 90);
  map->entries[static_cast<size_t>(withGrasp)].grasps.push_back(
      test::placedGrasp("pour-water", map->entries[static_cast<size_t>(withGrasp)].direction));
  ViewSphereBrowser b;
  b.resize(360, 360);
  b.setMap(map);
  EXPECT_EQ(b.entriesWithGrasps(), 1);
  const QImage shot = b.grab().toImage();
  const QColor full = shot.pixelColor(b.entryPosition(withGrasp).toPoint());
  const QColor idle = shot.pixelColor(b.entryPosition(empty).toPoint());
  EXPECT_NE(full, idle);
  EXPECT_GT(full.red(), full.blue() + 100) << "a bag with pour-water grasps is vermilion";
  EXPECT_EQ(idle.red(), idle.green()) << "an empty bag is grey";
  EXPECT_EQ(idle.green(), idle.blue());
  EXPECT_EQ(b.entryText(withGrasp).toStdString(), "entry " + std::to_string(withGrasp) + ": lat 30, lon 270, 1 grasp (pour-water)");
  EXPECT_EQ(b.entryText(empty).toStdString(), "entry " + std::to_string(empty) + ": lat 30, lon 90, no grasps");
  // The bags change under the widget: refresh recounts and recolours.
  map->entries[static_cast<size_t>(withGrasp)].grasps.push_back(
      test::placedGrasp("hand-over", map->entries[static_cast<size_t>(withGrasp)].direction));
  map->entries[static_cast<size_t>(empty)].grasps.push_back(
      test::placedGrasp("pour-water", map->entries[static_cast<size_t>(empty)].direction));
  b.refresh();
  EXPECT_EQ(b.entriesWithGrasps(), 2);
  EXPECT_EQ(b.grab().toImage().pixelColor(b.entryPosition(empty).toPoint()), full);
  EXPECT_TRUE(b.entryText(withGrasp).endsWith("2 grasps (pour-water, hand-over)"));
  b.setMap(mugMap());
  EXPECT_EQ(b.entriesWithGrasps(), 0);
}

TEST(ViewSphereBrowser, ClickSelectsAndReportsTheEntry) {
  ViewSphereBrowser b;
  b.resize(360, 360);
  b.setMap(mugMap());
  QSignalSpy clicked(&b, &ViewSphereBrowser::entryClicked);
  QSignalSpy changed(&b, &ViewSphereBrowser::selectionChanged);
  const long e = entryOf(*mugMap(), 30, 40);
  ASSERT_GE(e, 0);
  QTest::mouseClick(&b, Qt::LeftButton, {}, b.entryPosition(e).toPoint());
  ASSERT_EQ(clicked.count(), 1);
  EXPECT_EQ(clicked.at(0).at(0).toLongLong(), e);
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(changed.at(0).at(0).toLongLong(), e);
  EXPECT_EQ(b.selected(), e);
  // Clicking the same dot again reports it but does not change the selection; off the dots,
  // and with the right button, nothing happens.
  QTest::mouseClick(&b, Qt::LeftButton, {}, b.entryPosition(e).toPoint());
  QTest::mouseClick(&b, Qt::LeftButton, {}, QPoint(2, 2));
  QTest::mouseClick(&b, Qt::RightButton, {}, b.entryPosition(0).toPoint());
  EXPECT_EQ(clicked.count(), 2);
  EXPECT_EQ(changed.count(), 1);
  EXPECT_EQ(b.selected(), e);
  // Setting the selection in code never emits; an index outside the map selects nothing.
  b.setSelected(3);
  EXPECT_EQ(b.selected(), 3);
  b.setSelected(5000);
  EXPECT_EQ(b.selected(), -1);
  EXPECT_EQ(changed.count(), 1);
  EXPECT_EQ(clicked.count(), 2);
}

TEST(ViewSphereBrowser, DrawsARingOnTheSelectedEntry) {
  ViewSphereBrowser b;
  b.resize(360, 360);
  b.setMap(mugMap());
  const long e = entryOf(*mugMap(), 20, 200);
  const QPoint ring = (b.entryPosition(e) + QPointF(8, 0)).toPoint();  // the ring's radius, 8 px
  const QColor before = b.grab().toImage().pixelColor(ring);
  b.setSelected(e);
  const QColor after = b.grab().toImage().pixelColor(ring);
  EXPECT_NE(before, after);
  EXPECT_GT(after.blue(), after.red() + 60) << "the ring is blue";
}

// The longitude labels stand clear of the disk: no label's box comes within 2 px of its rim (the
// horizon with a selected entry's ring on it), square or not, down to the smallest size, and none
// leaves the widget. In pixels: with the entry at lat 0, lon 0 selected, the "0°" box holds the
// label's text and none of the ring's blue.
TEST(ViewSphereBrowser, LongitudeLabelsStandClearOfTheDisk) {
  for (const QSize size : {QSize(360, 360), QSize(250, 300), QSize(500, 300), QSize(160, 160)}) {
    SCOPED_TRACE(size.width());
    ViewSphereBrowser b;
    b.resize(size);
    b.setMap(mugMap());
    EXPECT_GE(b.rimRadius(), b.horizonRadius() + 9.0) << "the selection ring (8 px) and half its pen";
    const QPointF c = b.centre();
    for (int lon = 0; lon < 360; lon += 45) {
      const QRectF box = b.longitudeLabelRect(lon);
      const QPointF nearest(std::clamp(c.x(), box.left(), box.right()), std::clamp(c.y(), box.top(), box.bottom()));
      EXPECT_GT(distance(nearest, c), b.rimRadius() + 2.0) << lon << "° touches the disk";
      EXPECT_TRUE(QRectF(b.rect()).contains(box)) << lon << "° leaves the widget";
    }
    b.setSelected(entryOf(*mugMap(), 0, 0));
    const QImage image = b.grab().toImage();
    const QRect zero = b.longitudeLabelRect(0).toAlignedRect();
    int blue = 0, text = 0;
    for (int y = zero.top(); y <= zero.bottom(); ++y)
      for (int x = zero.left(); x <= zero.right(); ++x) {
        const QColor p = image.pixelColor(x, y);
        blue += p.blue() > p.red() + 60;
        text += p.lightness() < 200;
      }
    EXPECT_EQ(blue, 0) << "the ring runs into the 0° label";
    EXPECT_GT(text, 5) << "the label is drawn there";
  }
}

}  // namespace
}  // namespace semgrasp::widgets
