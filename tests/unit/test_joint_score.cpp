// How a multi-view estimate scores its views together (approach_estimator.h): summed, a view the
// source matches poorly everywhere outweighs one that tells the entries apart; relative to each
// view's best, both count alike. And with the elevation known, the estimate takes it.
#include <gtest/gtest.h>

#include "core/map/approach_estimator.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

// One ring (lat 0) of 12 entries 30 deg apart, each feature two bins (a, 1 - a).
AffordanceMap ringMap(const std::vector<float>& a) {
  AffordanceMap m;
  m.meta.sphere.stepDeg = 30;
  m.meta.sphere.latMinDeg = 0;
  m.meta.sphere.latMaxDeg = 0;
  m.meta.sphere.lonMaxDeg = 330;
  m.meta.feature = {2, 1, 1};
  const auto dirs = sampleViewSphere(m.meta.sphere);
  for (size_t i = 0; i < dirs.size(); ++i) {
    m.entries.push_back({dirs[i], {}});
    m.features.push_back(a[i]);
    m.features.push_back(1.0f - a[i]);
  }
  m.prepareSearch();
  return m;
}

TEST(JointScore, RelativeLetsTheViewThatTellsEntriesApartCount) {
  // The target is seen from entry 0. Its first view (1, 0) is like no entry: its chi-squared is
  // 0.25 to entry 0 and 0.21 to entry 6, 0.47-1.0 to the rest. Its second view, after +90 deg,
  // (0.3, 0.7) is entry 3's (0.31) almost exactly: 1e-4, against 0.004 to entry 9 (0.36), the
  // view entry 6 predicts. Summed, entry 6 wins by the first view's 0.04 (0.216 against 0.250);
  // relative to each view's best, entry 0 scores 2.2 and entry 6 36.
  std::vector<float> a(12, 0.0f);
  a[0] = 0.6f;
  a[6] = 0.65f;
  a[3] = 0.31f;
  a[9] = 0.36f;
  const AffordanceMap m = ringMap(a);
  const std::vector<ViewObservation> views = {{{1.0f, 0.0f}, 0, 0}, {{0.3f, 0.7f}, 0, 3}};
  EstimatorParams p;
  p.k = 1;
  EXPECT_EQ(estimateApproach(m, views, p).entry, 6u);  // the counterexample: summed
  p.joint = JointScore::Relative;
  EXPECT_EQ(estimateApproach(m, views, p).entry, 0u);
  // One view has nothing to weigh against: relative is the plain chi-squared.
  EXPECT_EQ(estimateApproach(m, {views.front()}, p).entry, 6u);
}

TEST(JointScore, AKnownElevationIsTheEstimatesLatitude) {
  // Two rings, 0 and 30 deg; the feature matches the lat-30 entry at lon 60 exactly.
  const AffordanceMap m = test::oneHotMap(30, 30);
  const size_t at30_60 = 12 + 2;
  Feature f(m.size(), 0.0f);
  f[at30_60] = 1.0f;
  EstimatorParams p;
  p.k = 1;
  p.gravityPrior = true;
  p.knownLatDeg = 20.0;  // the arm's elevation; the window of +-10 deg admits only the lat-30 ring
  p.latToleranceDeg = 10.0;
  const ApproachEstimate matched = estimateApproach(m, {{f, 0, 0}}, p);
  EXPECT_EQ(matched.entry, at30_60);
  EXPECT_DOUBLE_EQ(matched.direction.latDeg, 30.0);  // without it: the entry's own direction
  p.knownElevation = true;
  const ApproachEstimate known = estimateApproach(m, {{f, 0, 0}}, p);
  EXPECT_EQ(known.entry, at30_60);
  EXPECT_DOUBLE_EQ(known.direction.latDeg, 20.0);
  EXPECT_DOUBLE_EQ(known.direction.lonDeg, 60.0);
  p.gravityPrior = false;  // no prior, no known elevation
  EXPECT_DOUBLE_EQ(estimateApproach(m, {{f, 0, 0}}, p).direction.latDeg, 30.0);
}

}  // namespace
}  // namespace semgrasp
