#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/map/approach_estimator.h"
#include "core/map/map_builder.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

// One-hot features, so distances are known exactly (test_support.h).
AffordanceMap syntheticMap(double step = 30) { return test::oneHotMap(step, 60); }

TEST(MapQuery, FastDistanceEqualsTheDefinition) {
  ObjectModel box;
  box.mesh = test::boxMesh({-0.04, -0.02, 0}, {0.05, 0.02, 0.1});
  MapBuildParams p;
  p.sphere.stepDeg = 20;
  p.sphere.lonMaxDeg = 340;
  p.camera.width = p.camera.height = 48;
  AffordanceMap m = buildMap(box, p);
  const Feature q(m.feature(7), m.feature(7) + m.featureSize());
  const auto fast = distancesToAll(m, q);
  for (size_t i = 0; i < m.size(); ++i) {
    // Float rounding of the two algebraically equal forms differs by ~1e-7 per bin.
    EXPECT_NEAR(fast[i], chi2Distance(q.data(), m.feature(i), m.featureSize()), 1e-5) << i;
  }
  EXPECT_NEAR(fast[7], 0.0, 1e-6);
}

TEST(MapQuery, NearestAreSortedAndSkipInfinity) {
  const std::vector<double> d = {0.5, 0.1, std::numeric_limits<double>::infinity(), 0.1, 0.3};
  const auto nb = nearestOf(d, 4);
  ASSERT_EQ(nb.size(), 4u);
  EXPECT_EQ(nb[0].entry, 1u);  // ties go to the lower index
  EXPECT_EQ(nb[1].entry, 3u);
  EXPECT_EQ(nb[2].entry, 4u);
  EXPECT_EQ(nb[3].entry, 0u);
  EXPECT_THROW(nearestOf(d, 0), InvalidArgument);
}

TEST(MapQuery, Algorithm1PicksTheNeighbourTheOthersAgreeWith) {
  AffordanceMap m = syntheticMap(10);
  auto at = [&](double lat, double lon) {
    for (size_t i = 0; i < m.size(); ++i) {
      if (m.entries[i].direction.latDeg == lat && m.entries[i].direction.lonDeg == lon) return i;
    }
    return size_t{0};
  };
  // The nearest by feature (lat 60) is an outlier; three neighbours cluster at lat 0 around lon 20.
  // Summed angular distances: lon 20: 60 + 10 + 10 = 80; lon 10 and 30: ~60.4 + 10 + 20 = 90.4.
  const std::vector<Neighbour> nb = {{at(60, 20), 0.1}, {at(0, 10), 0.2}, {at(0, 20), 0.3}, {at(0, 30), 0.4}};
  EXPECT_EQ(mostAgreedNeighbour(m, nb), 2u);
  // Weighted by similarity (d_min / d_m), a far more similar outlier outvotes the cluster.
  const std::vector<Neighbour> nbw = {{at(60, 20), 0.001}, {at(0, 10), 0.2}, {at(0, 20), 0.3}, {at(0, 30), 0.4}};
  EXPECT_EQ(mostAgreedNeighbour(m, nbw, true), 0u);
  EXPECT_EQ(mostAgreedNeighbour(m, nbw, false), 2u);
}

TEST(MapQuery, ShiftedIndexWrapsLongitudeAndStopsAtLatitudeEnds) {
  const AffordanceMap m = syntheticMap(30);  // 3 latitudes x 12 longitudes
  EXPECT_EQ(m.shiftedIndex(0, 0, 1), 1);
  EXPECT_EQ(m.shiftedIndex(0, 0, -1), 11);   // lon 0 - 30 wraps to 330
  EXPECT_EQ(m.shiftedIndex(11, 0, 1), 0);
  EXPECT_EQ(m.shiftedIndex(0, 1, 0), 12);
  EXPECT_EQ(m.shiftedIndex(25, 1, 0), -1);   // above lat 60
  EXPECT_EQ(m.shiftedIndex(0, -1, 0), -1);
}

TEST(ApproachEstimator, MultiViewScoresTheShiftedEntries) {
  AffordanceMap m = syntheticMap(30);
  // View 0 looks exactly like entry 5 and also partly like entry 17; view 1 (after +1 lon step)
  // matches entry 18 = shift(17): jointly, 17 wins although 5 is the better single match.
  Feature f0(m.size(), 0.0f), f1(m.size(), 0.0f);
  f0[5] = 0.6f;
  f0[17] = 0.4f;
  f1[18] = 1.0f;
  EstimatorParams p;
  p.k = 1;
  EXPECT_EQ(estimateApproach(m, {{f0, 0, 0}}, p).entry, 5u);
  EXPECT_EQ(estimateApproach(m, {{f0, 0, 0}, {f1, 0, 1}}, p).entry, 17u);
}

TEST(ApproachEstimator, EmptyViewIsAnError) {
  const AffordanceMap m = syntheticMap(30);
  EXPECT_THROW(estimateApproach(m, {{Feature(m.size(), 0.0f), 0, 0}}), Error);
}

TEST(ApproachEstimator, ExtraViewSpecs) {
  const auto v = parseExtraViews("lon:-20,20;lat:4", 2.0);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], std::make_pair(0, -10));
  EXPECT_EQ(v[1], std::make_pair(0, 10));
  EXPECT_EQ(v[2], std::make_pair(2, 0));
  EXPECT_TRUE(parseExtraViews("", 2.0).empty());
  EXPECT_THROW(parseExtraViews("lon:3", 2.0), InvalidArgument);
  EXPECT_THROW(parseExtraViews("up:4", 2.0), InvalidArgument);
  EXPECT_THROW(parseExtraViews("lon:x", 2.0), InvalidArgument);
}

}  // namespace
}  // namespace semgrasp
