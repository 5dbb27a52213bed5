// ViewDetail on the offscreen platform: one entry of a coarse YCB mug map as its depth view and
// feature histogram, checked against the feature the map stores; wrong sources and indices refused.
#include <gtest/gtest.h>

#include <QImage>
#include <QTest>
#include <functional>

#include "core/map/map_builder.h"
#include "tests/gui/gui_support.h"
#include "widgets/feature_charts.h"
#include "core/render/depth_renderer.h"
#include "tests/support/test_support.h"
#include "widgets/view_detail.h"

namespace semgrasp::widgets {
namespace {

std::shared_ptr<const ObjectModel> mug() {
  static const auto object = std::make_shared<const ObjectModel>(loadObject("ycb_025_mug", test::modelsDir()));
  return object;
}

// 10-degree sphere at 64 px: lat 0..80 x lon 0..350, 324 entries, built once.
std::shared_ptr<const AffordanceMap> mugMap() {
  static const auto map = [] {
    MapBuildParams p;
    p.sphere.stepDeg = 10;
    p.camera.width = p.camera.height = 64;
    return std::make_shared<const AffordanceMap>(buildMap(*mug(), p));
  }();
  return map;
}

long entryOf(const AffordanceMap& m, double lat, double lon) {
  for (size_t i = 0; i < m.size(); ++i)
    if (m.entries[i].direction.latDeg == lat && m.entries[i].direction.lonDeg == lon) return static_cast<long>(i);
  return -1;
}

int countPixels(const QImage& image, const std::function<bool(const QColor&)>& pred) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) n += pred(image.pixelColor(x, y)) ? 1 : 0;
  return n;
}

TEST(ViewDetail, RendersTheDepthViewBesideItsFeature) {
  ViewDetail v;
  v.resize(640, 300);
  ASSERT_TRUE(v.setSource(mugMap(), mug())) << v.errorText().toStdString();
  const long e = entryOf(*mugMap(), 30, 270);
  ASSERT_TRUE(v.showEntry(e)) << v.errorText().toStdString();
  EXPECT_EQ(v.entry(), e);
  const QImage depth = v.depthImage();
  ASSERT_EQ(depth.size(), QSize(64, 64)) << "the map's camera";
  // Object pixels are exactly those an independent render of that view hits; background black.
  const DepthImage truth = makeEmbreeRenderer(mug()->mesh)->render(
      viewCamera(mug()->mesh.bounds(), mugMap()->entries[static_cast<size_t>(e)].direction, mugMap()->meta.camera));
  const int object = countPixels(depth, [](const QColor& c) { return c != Qt::black; });
  EXPECT_EQ(object, static_cast<int>(truth.hitCount()));
  EXPECT_GT(object, 64 * 64 / 10);
  EXPECT_LT(object, 64 * 64);
  // Near is light green, far is red: a mug seen from lat 30 spans both.
  EXPECT_GT(countPixels(depth, [](const QColor& c) { return c.green() > c.red() + 60; }), 0);
  EXPECT_GT(countPixels(depth, [](const QColor& c) { return c.red() > c.green() + 60; }), 0);
  // The histogram has bars (core's bar-chart blue), not only its white background and text.
  const QImage feature = v.featureImage();
  ASSERT_FALSE(feature.isNull());
  EXPECT_GT(countPixels(feature, [](const QColor& c) { return c == QColor(52, 101, 164); }), 100);
  const std::string caption = "entry " + std::to_string(e) + ": lat 30, lon 270 — no grasps — feature matches the map";
  EXPECT_TRUE(v.caption().startsWith(QString::fromStdString(caption))) << v.caption().toStdString();
  // What a person sees: both images drawn in the widget.
  const QImage shot = v.grab().toImage();
  EXPECT_GT(countPixels(shot, [](const QColor& c) { return c.green() > c.red() + 60 && c.green() > c.blue() + 60; }), 50);
  EXPECT_GT(countPixels(shot, [](const QColor& c) { return c.blue() > c.red() + 60 && c.green() < 150; }), 100);
}

// A click on the thumbnail opens the histogram in its own window at the chart's own size (at
// least 600 px wide), its d and alpha bins labelled, the stored feature as ticks.
TEST(ViewDetail, OpensTheFeatureAtAReadableSizeWithItsBinsLabelled) {
  ViewDetail v;
  v.resize(480, 240);  // a narrow dock: the thumbnail is small
  ASSERT_TRUE(v.setSource(mugMap(), mug()));
  const long e = entryOf(*mugMap(), 30, 90);
  ASSERT_TRUE(v.showEntry(e));
  EXPECT_EQ(v.featureWindow(), nullptr);
  v.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&v));
  v.repaint();
  const QRectF thumb = v.featureThumbnailRect();
  ASSERT_FALSE(thumb.isEmpty());
  EXPECT_LT(thumb.width(), 600) << "the dock's thumbnail alone is not readable";
  QTest::mouseClick(&v, Qt::LeftButton, {}, thumb.center().toPoint());
  FeatureCharts* window = v.featureWindow();
  ASSERT_NE(window, nullptr) << "the click opened it";
  EXPECT_TRUE(window->isVisible());
  EXPECT_TRUE(window->isWindow());
  ASSERT_EQ(window->panelCount(), 1);
  const QImage chart = window->chartImage(0);
  EXPECT_GE(chart.width(), 600);
  EXPECT_GE(window->width(), chart.width()) << "the window holds the chart at its size";
  // Drawn unscaled: the window's pixels where the chart sits are the chart's.
  const QImage shot = window->grab().toImage();
  const QRect at = window->chartRect(0);
  ASSERT_TRUE(shot.rect().contains(at));
  EXPECT_LT(test::changedFraction(shot.copy(at), chart, 8), 0.001);
  // Its labels: the 6 alpha bins under each of the 10 d bins, as the feature's layout has them.
  const QStringList labels = window->groupLabels(0);
  ASSERT_EQ(labels.size(), 2);
  EXPECT_EQ(labels[0].toStdString(), "ALPHA: " + [] {
    std::string s;
    for (int d = 0; d < 10; ++d)
      for (int a = 0; a < 6; ++a) s += (s.empty() ? "" : " ") + std::to_string(a);
    return s;
  }());
  EXPECT_EQ(labels[1], "D: 0 1 2 3 4 5 6 7 8 9");
  // Bars: the fresh feature; ticks: the map's stored one (here the same).
  const BarChart& c = window->panel(0).chart;
  ASSERT_EQ(c.values.size(), 360u);
  ASSERT_EQ(c.marks.size(), 360u);
  for (size_t i = 0; i < 360; ++i) EXPECT_EQ(c.marks[i], static_cast<double>(mugMap()->feature(static_cast<size_t>(e))[i])) << i;
  EXPECT_FALSE(window->panel(0).depth.isNull());
  EXPECT_TRUE(window->caption().contains("chi2 0.0000")) << window->caption().toStdString();
  // It follows the selection while open, and closes with the source.
  ASSERT_TRUE(v.showEntry(e + 1));
  EXPECT_EQ(window->panel(0).chart.values.size(), 360u);
  EXPECT_EQ(window->panel(0).chart.marks[0], static_cast<double>(mugMap()->feature(static_cast<size_t>(e + 1))[0]));
  EXPECT_TRUE(window->windowTitle().contains(QString::number(e + 1)));
  ASSERT_TRUE(v.setSource(nullptr, nullptr));
  EXPECT_FALSE(window->isVisible());
}

TEST(ViewDetail, ChecksTheFreshFeatureAgainstTheMap) {
  ViewDetail v;
  ASSERT_TRUE(v.setSource(mugMap(), mug()));
  // The map was built with Embree at the same camera: the fresh feature is the stored one.
  // 1e-9: the same floats give 0 exactly; anything else is a real mismatch.
  for (const long e : {0L, 40L, 125L, 200L, 323L}) {
    ASSERT_TRUE(v.showEntry(e));
    EXPECT_NEAR(v.featureChi2(), 0.0, 1e-9) << e;
    EXPECT_TRUE(v.featureMatches()) << e;
    EXPECT_TRUE(v.caption().endsWith("feature matches the map (chi2 0.0000)")) << v.caption().toStdString();
  }
  // A map whose stored feature for this entry is another view's: the check must notice.
  auto wrong = std::make_shared<AffordanceMap>(*mugMap());
  const long e = entryOf(*wrong, 30, 270), other = entryOf(*wrong, 30, 0);
  std::copy(wrong->feature(static_cast<size_t>(other)), wrong->feature(static_cast<size_t>(other)) + wrong->featureSize(),
            wrong->features.begin() + e * wrong->featureSize());
  wrong->entries[static_cast<size_t>(e)].grasps.push_back(
      test::placedGrasp("pour-water", wrong->entries[static_cast<size_t>(e)].direction));
  ASSERT_TRUE(v.setSource(wrong, mug()));
  ASSERT_TRUE(v.showEntry(e));
  EXPECT_GT(v.featureChi2(), ViewDetail::kFeatureMatchChi2);
  EXPECT_FALSE(v.featureMatches());
  EXPECT_TRUE(v.caption().contains("1 grasp — feature differs from the map")) << v.caption().toStdString();
}

TEST(ViewDetail, RefusesAnObjectThatIsNotTheMapsSource) {
  ViewDetail v;
  ASSERT_TRUE(v.setSource(mugMap(), mug()));
  ASSERT_TRUE(v.showEntry(5));
  const auto other = std::make_shared<const ObjectModel>(loadObject("mujoco_mug", test::modelsDir()));
  ASSERT_NE(other->mesh.contentHash(), mugMap()->meta.objectHash);
  EXPECT_FALSE(v.setSource(mugMap(), other));
  const std::string error = v.errorText().toStdString();
  EXPECT_NE(error.find(mugMap()->meta.objectHash), std::string::npos) << error;
  EXPECT_NE(error.find(other->mesh.contentHash()), std::string::npos) << error;
  EXPECT_NE(error.find("mujoco_mug"), std::string::npos) << error;
  // Nothing of the old source is kept.
  EXPECT_EQ(v.entry(), -1);
  EXPECT_TRUE(v.depthImage().isNull());
  EXPECT_TRUE(v.featureImage().isNull());
  EXPECT_FALSE(v.showEntry(5));
  EXPECT_FALSE(v.setSource(mugMap(), nullptr));
  EXPECT_TRUE(v.setSource(nullptr, nullptr));
  EXPECT_TRUE(v.errorText().isEmpty());
}

TEST(ViewDetail, RefusesAnEntryOutsideTheMap) {
  ViewDetail v;
  EXPECT_FALSE(v.showEntry(0)) << "no source yet";
  ASSERT_TRUE(v.setSource(mugMap(), mug()));
  ASSERT_TRUE(v.showEntry(7));
  EXPECT_FALSE(v.showEntry(-1));
  EXPECT_FALSE(v.showEntry(324));
  EXPECT_TRUE(v.errorText().contains("entry 324 is not in the map (entries 0 to 323)")) << v.errorText().toStdString();
  EXPECT_EQ(v.entry(), 7) << "the shown entry stays";
  EXPECT_FALSE(v.depthImage().isNull());
  ASSERT_TRUE(v.showEntry(8));
  EXPECT_TRUE(v.errorText().isEmpty());
}

}  // namespace
}  // namespace semgrasp::widgets
