#include <gtest/gtest.h>

#include <atomic>

#include "core/common/error.h"
#include "core/map/approach_eval.h"
#include "core/map/map_builder.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

ObjectModel lShape() {
  // An L of two boxes: no symmetry, so every view direction looks different.
  ObjectModel o;
  o.info.name = "ell";
  o.mesh = test::boxMesh({-0.05, -0.02, 0}, {0.05, 0.02, 0.03});
  o.mesh.append(test::boxMesh({0.02, -0.02, 0.03}, {0.05, 0.02, 0.12}));
  o.mesh.append(test::boxMesh({-0.05, 0.02, 0}, {-0.03, 0.06, 0.05}));
  return o;
}

MapBuildParams coarse() {
  MapBuildParams p;
  p.sphere.stepDeg = 10;
  p.sphere.latMaxDeg = 80;
  p.sphere.lonMaxDeg = 350;
  p.camera.width = p.camera.height = 64;
  return p;
}

TEST(MapBuilder, RecordsWhatBuiltIt) {
  const ObjectModel o = lShape();
  const AffordanceMap m = buildMap(o, coarse());
  EXPECT_EQ(m.size(), 9u * 36u);
  EXPECT_EQ(m.meta.objectName, "ell");
  EXPECT_EQ(m.meta.objectHash, o.contentHash());
  EXPECT_EQ(m.meta.camera.width, 64);
  EXPECT_EQ(m.meta.renderer, "embree");
  EXPECT_FALSE(m.meta.createdUtc.empty());
  for (size_t i = 0; i < m.size(); ++i) {
    float s = 0;
    for (int b = 0; b < m.featureSize(); ++b) s += m.feature(i)[b];
    EXPECT_NEAR(s, 1.0f, 1e-4f) << "every view sees the object";
  }
}

TEST(MapBuilder, ThreadCountDoesNotChangeTheResult) {
  MapBuildParams p = coarse();
  p.threads = 1;
  const AffordanceMap a = buildMap(lShape(), p);
  p.threads = 2;
  const AffordanceMap b = buildMap(lShape(), p);
  EXPECT_EQ(a.features, b.features);
}

TEST(MapBuilder, ReportsProgressAndCancels) {
  std::atomic<size_t> last{0};
  buildMap(lShape(), coarse(), [&](size_t done, size_t total) {
    EXPECT_EQ(total, 324u);
    EXPECT_GT(done, last.load());
    last = done;
    return true;
  });
  EXPECT_EQ(last.load(), 324u);
  EXPECT_THROW(buildMap(lShape(), coarse(), [](size_t done, size_t) { return done < 20; }), Cancelled);
}

TEST(ApproachEval, TheSourceItselfIsRecognisedFromEveryView) {
  // Viewing the source object from its own sampled directions must give back those directions
  // (error 0) for all but near-ambiguous views; k = 1 removes the vote from the question.
  const ObjectModel o = lShape();
  const AffordanceMap m = buildMap(o, coarse());
  ApproachEvalParams p;
  p.estimator.k = 1;
  const ApproachEvalResult r = evaluateApproach(m, o, p);
  EXPECT_EQ(r.trials.size(), m.size());
  EXPECT_GE(r.within10, 0.97);
  ASSERT_EQ(r.histogram.size(), 18u);
  int total = 0;
  for (const int h : r.histogram) total += h;
  EXPECT_EQ(total, static_cast<int>(r.trials.size()));
}

TEST(ApproachEstimator, TheGravityPriorKeepsTheNearestRingWhenNoneIsWithinItsTolerance) {
  // A sensor's elevation of 35 deg on a map with rings every 10 deg: no ring within +-4 deg, so
  // the nearest (lat 30 or 40) is kept rather than refusing; the estimate lies on one of them.
  const ObjectModel o = lShape();
  const AffordanceMap m = buildMap(o, coarse());
  auto renderer = makeEmbreeRenderer(o.mesh);
  const DepthImage view = renderView(*renderer, o.mesh, {35.0, 50.0}, m.meta.camera);
  EstimatorParams ep;
  ep.gravityPrior = true;
  ep.knownLatDeg = 34.0;
  const ApproachEstimate est = estimateApproach(m, {{shapeContext(view, m.meta.feature)}}, ep);
  EXPECT_DOUBLE_EQ(est.direction.latDeg, 30.0);  // 34 is nearer 30 than 40
  for (const auto& n : est.neighbours) EXPECT_DOUBLE_EQ(m.entries[n.entry].direction.latDeg, 30.0);
  ep.knownLatDeg = 60.0;  // on a ring, the tolerance is as before: nothing beyond +-4 deg
  for (const auto& n : estimateApproach(m, {{shapeContext(view, m.meta.feature)}}, ep).neighbours)
    EXPECT_DOUBLE_EQ(m.entries[n.entry].direction.latDeg, 60.0);
}

TEST(ApproachEval, YawedTargetIsMeasuredInItsOwnFrame) {
  // Turning the target by a multiple of the step keeps every view on the grid: the estimate of
  // world view (lat, lon) must be the entry (lat, lon - yaw) of the unturned map.
  const ObjectModel o = lShape();
  const AffordanceMap m = buildMap(o, coarse());
  ApproachEvalParams p;
  p.estimator.k = 1;
  p.yawDeg = 90;
  p.maxTrials = 60;
  const ApproachEvalResult r = evaluateApproach(m, o, p);
  EXPECT_GE(r.within10, 0.95);
  EXPECT_DOUBLE_EQ(r.trials[0].truth.lonDeg, 270.0);  // world (0, 0) is (0, -90) in the turned target's frame
  EXPECT_LT(r.trials[0].errorDeg, 1e-6);
}

}  // namespace
}  // namespace semgrasp

namespace semgrasp {
namespace {

TEST(ApproachEval, TrialSubsetsKeepWholeRingsSoOrbitViewsAreShared) {
  const auto all = sampleViewSphere({});  // 45 rings x 180
  const auto rings = trialSubset(all, 2025);
  ASSERT_EQ(rings.size(), 11u * 180u);  // 2025 / 180 rounds to 11 rings
  EXPECT_DOUBLE_EQ(rings.front().latDeg, 0.0);
  EXPECT_DOUBLE_EQ(rings[180].latDeg, 8.0);  // ring 45 / 11 = 4, i.e. lat 8
  for (size_t i = 0; i < 180; ++i) EXPECT_DOUBLE_EQ(rings[i].lonDeg, 2.0 * static_cast<double>(i));
  const auto few = trialSubset(all, 90);  // under one ring: every n-th direction
  ASSERT_EQ(few.size(), 90u);
  EXPECT_DOUBLE_EQ(few[1].lonDeg, 180.0);
}

}  // namespace
}  // namespace semgrasp
