// The windowless frame session on its own: the shipped frame, cut by the README's box, estimated
// as `semgrasp estimate --depth` estimates it (loadFrameView, estimateFromFrame); what is not a
// frame, a camera or a usable cut is refused naming its file, the last estimate kept; and a plan
// from a frame takes the frame's estimate, as plan --depth does.
#include <QCoreApplication>
#include <gtest/gtest.h>

#include <algorithm>

#include "app/session/frame_session.h"
#include "app/session/plan_session.h"
#include "core/map/approach_methods.h"
#include "core/planning/plan_report.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/feature_charts.h"

namespace semgrasp {
namespace {

std::shared_ptr<const AffordanceMap> mugMap() {
  static const auto map = std::make_shared<const AffordanceMap>(test::coarseMugMapWithExemplar());
  return map;
}

// The estimate the core makes of `source` on the mug's map, as estimate --depth --method `method` does.
ApproachEstimate coreEstimate(const FrameSource& source, const std::string& method) {
  return estimateFromFrame(*mugMap(), loadFrameView(source).view, approachMethod(method, mugMap()->meta.sphere.stepDeg));
}

void expectSameEstimate(const ApproachEstimate& a, const ApproachEstimate& b) {
  EXPECT_EQ(a.entry, b.entry);
  EXPECT_EQ(a.direction.latDeg, b.direction.latDeg);
  EXPECT_EQ(a.direction.lonDeg, b.direction.lonDeg);
  ASSERT_EQ(a.neighbours.size(), b.neighbours.size());
  for (size_t i = 0; i < a.neighbours.size(); ++i) {
    EXPECT_EQ(a.neighbours[i].entry, b.neighbours[i].entry);
    EXPECT_EQ(a.neighbours[i].distance, b.neighbours[i].distance);
  }
}

TEST(FrameSession, OffersOnlyOneViewMethodsPlanDepthsFirst) {
  const std::vector<std::string>& names = app::FrameSession::methods();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), kFramePlanMethod);
  for (const std::string& n : names) EXPECT_TRUE(approachMethod(n, 10.0).extraViews.empty()) << n;
  EXPECT_EQ(std::count(names.begin(), names.end(), "paper"), 1);
  EXPECT_EQ(std::count(names.begin(), names.end(), "orbit"), 0) << "orbit's views need hand motions";
}

TEST(FrameSession, EstimatesTheShippedFrameAsEstimateDepthDoes) {
  app::FrameSession s;
  const FrameSource source = test::shippedMugFrame();
  QString error;
  for (const std::string& method : {std::string(kFramePlanMethod), std::string("paper")}) {
    SCOPED_TRACE(method);
    ASSERT_TRUE(s.estimate(source, mugMap(), method, &error)) << error.toStdString();
    ASSERT_TRUE(s.hasEstimate());
    expectSameEstimate(s.approach(), coreEstimate(source, method));
    EXPECT_EQ(s.headingDeg(), frameHeadingDeg(s.view(), s.approach()));
    EXPECT_EQ(s.map(), mugMap());
  }
  // The picture shows exactly the kept pixels in orange: the cut-out object, and nothing else.
  const long kept = std::count_if(s.view().kept.begin(), s.view().kept.end(), [](uint8_t k) { return k != 0; });
  EXPECT_EQ(static_cast<size_t>(kept), s.view().points.size());
  EXPECT_GT(kept, 500) << "the mug, not a stray pixel";
  EXPECT_LT(static_cast<size_t>(kept), s.view().readings / 10) << "the box keeps the mug, not the table or the other box";
  EXPECT_EQ(test::orangePixels(widgets::toQImage(s.picture())), kept);
  EXPECT_TRUE(s.summary().contains("mug_on_table.png")) << s.summary().toStdString();
  EXPECT_TRUE(s.summary().contains(QString("%1 kept").arg(kept))) << s.summary().toStdString();
  EXPECT_EQ(s.planStep().frameName, "mug_on_table.png");
  EXPECT_EQ(s.planStep().view.points.size(), s.view().points.size());
}

TEST(FrameSession, WhatIsNotAFrameIsRefusedNamingItsFileAndTheLastEstimateStays) {
  app::FrameSession s;
  QString error;
  const FrameSource good = test::shippedMugFrame();
  ASSERT_TRUE(s.estimate(good, mugMap(), kFramePlanMethod, &error)) << error.toStdString();
  const size_t entry = s.approach().entry, kept = s.view().points.size();
  const std::string dir = test::tempDir("frame-session-refusals");
  struct Case {
    const char* what;
    FrameSource source;
    std::string method;
    QString says;
  };
  FrameSource eightBit = good, noFx = good, emptyCut = good, smallMask = good;
  eightBit.depthPng = test::eightBitPng(dir);
  noFx.cameraJson = test::cameraWithoutFx(dir);
  emptyCut.box.reset();
  emptyCut.depthRangeM = std::make_pair(5.0, 6.0);  // nothing lies 5 m away in a frame taken from 1 m
  smallMask.maskPng = dir + "/small_mask.png";
  RgbImage(64, 64, 255, 255, 255).savePng(smallMask.maskPng);
  const std::vector<Case> cases{{"an 8-bit PNG", eightBit, kFramePlanMethod, "eight_bit.png"},
                                {"a camera without fx", noFx, kFramePlanMethod, "no_fx.json"},
                                {"a cut that keeps nothing", emptyCut, kFramePlanMethod, "mug_on_table.png"},
                                {"a mask of another size", smallMask, kFramePlanMethod, "small_mask.png"},
                                {"a method with hand motions", good, "orbit", "extra views"}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    error.clear();
    EXPECT_FALSE(s.estimate(c.source, mugMap(), c.method, &error));
    EXPECT_TRUE(error.contains(c.says)) << error.toStdString();
    ASSERT_TRUE(s.hasEstimate()) << "the last estimate stays";
    EXPECT_EQ(s.source().depthPng, good.depthPng);
    EXPECT_EQ(s.approach().entry, entry);
    EXPECT_EQ(s.view().points.size(), kept);
  }
  EXPECT_FALSE(s.estimate(good, nullptr, kFramePlanMethod, &error));
  EXPECT_TRUE(error.contains("open a map")) << error.toStdString();
  FrameSource unnamed = good;
  unnamed.cameraJson.clear();
  EXPECT_FALSE(s.estimate(unnamed, mugMap(), kFramePlanMethod, &error));
  EXPECT_TRUE(error.contains("choose the camera file of") && error.contains("mug_on_table.png")) << error.toStdString();
  unnamed.depthPng.clear();
  EXPECT_FALSE(s.estimate(unnamed, mugMap(), kFramePlanMethod, &error));
  EXPECT_TRUE(error.contains("choose a depth frame")) << error.toStdString();
  EXPECT_EQ(s.approach().entry, entry);
}

// A segmenter's mask of exactly the pixels the box kept keeps them again: the same points, the same estimate.
TEST(FrameSession, AMaskOfTheBoxesPixelsCutsAsTheBoxDoes) {
  app::FrameSession s;
  QString error;
  const FrameSource boxed = test::shippedMugFrame();
  ASSERT_TRUE(s.estimate(boxed, mugMap(), kFramePlanMethod, &error)) << error.toStdString();
  const std::vector<uint8_t> kept = s.view().kept;
  const ApproachEstimate byBox = s.approach();
  const int w = s.frame().camera.width;
  RgbImage mask(w, s.frame().camera.height);
  for (size_t i = 0; i < kept.size(); ++i)
    if (kept[i]) mask.set(static_cast<int>(i % static_cast<size_t>(w)), static_cast<int>(i / static_cast<size_t>(w)), 255, 255, 255);
  FrameSource masked = boxed;
  masked.box.reset();
  masked.maskPng = test::tempDir("frame-session-mask") + "/mask.png";
  mask.savePng(masked.maskPng);
  ASSERT_TRUE(s.estimate(masked, mugMap(), kFramePlanMethod, &error)) << error.toStdString();
  EXPECT_EQ(s.view().kept, kept);
  expectSameEstimate(s.approach(), byBox);
}

// A frame of the mug as it stands, so the plan's target is what the frame shows.
TEST(FrameSession, APlanFromAFrameTakesTheFramesEstimate) {
  const std::string dir = test::tempDir("frame-session-plan");
  const FrameSource frame = test::renderedMugFrame(dir, {30.0, 60.0}, mugMap()->meta.camera);
  app::FrameSession frames;
  QString error;
  ASSERT_TRUE(frames.estimate(frame, mugMap(), kFramePlanMethod, &error)) << error.toStdString();
  app::PlanSession s(test::barrett());
  s.setPlannerParams(test::quickPlan());
  ASSERT_TRUE(s.openTarget("mujoco_mug", mugMap().get(), &error)) << error.toStdString();
  auto copy = std::make_shared<const AffordanceMap>(*mugMap());
  ASSERT_TRUE(s.startPlan(copy, "mug.sgmap", "pour-water", &error, frames.planStep())) << error.toStdString();
  ASSERT_TRUE(s.waitForJob(300000));
  ASSERT_NE(s.report(), nullptr) << s.status().toStdString();
  ASSERT_GE(s.resultCount(), 1) << s.status().toStdString();
  expectSameEstimate(s.report()->result.estimate, frames.approach());
  EXPECT_EQ(s.report()->result.headingDeg, frames.headingDeg()) << "the hand starts from the frame's view direction";
  EXPECT_EQ(s.resultFrame(), "frame.png");
  EXPECT_TRUE(s.status().contains("from the frame frame.png")) << s.status().toStdString();
  EXPECT_FALSE(s.approachView().has_value()) << "the frame is step 2's one view: no rendered ones";
  // A frame refuses what plan --depth refuses: a method whose extra views need hand motions.
  app::FrameStep orbit = frames.planStep();
  orbit.method = kDefaultPlanMethod;
  EXPECT_FALSE(s.startPlan(copy, "mug.sgmap", "pour-water", &error, orbit));
  EXPECT_TRUE(error.contains("extra views")) << error.toStdString();
  EXPECT_FALSE(s.running());
}

}  // namespace
}  // namespace semgrasp
