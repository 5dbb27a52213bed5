// The planner's sampled pre-grasps (local_samples.h) keep the exemplar's posture near, except that
// one in four draws its spread anywhere in the hand's range: the exemplar's spread is its author's
// choice, and the strong hooks from above on the bundled bar need 0.8 rad where the exemplar has 0.
#include <gtest/gtest.h>

#include <cmath>

#include "core/planning/local_samples.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

SampleCentre spreadZeroCentre() {
  SampleCentre c;
  c.pose.direction = {88.0, 0.0};
  c.pose.rollDeg = 90.0;
  c.pose.spreadRad = 0.0;
  c.pose.flexRad = 1.0;
  c.pose.aim = Eigen::Vector3d(0.0, 0.0, 0.05);
  c.aimHalf = Eigen::Vector3d(0.01, 0.003, 0.003);
  return c;
}

// How many of samples 1..n (only those with index % 4 == residue, or all when residue < 0) have a
// spread above `above`.
int spreadsAbove(const SampleSpread& s, double above, int residue, int n = 800) {
  int count = 0;
  for (size_t i = 1; i <= static_cast<size_t>(n); ++i) {
    if (residue >= 0 && static_cast<int>(i % 4) != residue) continue;
    if (localSample(spreadZeroCentre(), *test::barrett(), s, 7, i).spreadRad > above) ++count;
  }
  return count;
}

TEST(LocalSamples, OneInFourTakesAnySpreadInTheHandsRange) {
  const SampleSpread s;  // the default: every fourth sample's spread drawn over the whole range
  ASSERT_EQ(s.anySpreadEvery, 1);
  // 200 fourth samples, uniform over [0, pi]: about 58 % above 1.3 rad (a 4.3-sigma step).
  const int wide = spreadsAbove(s, 1.3, 3);
  EXPECT_GT(wide, 90);
  EXPECT_LT(wide, 150);
  EXPECT_GT(spreadsAbove(s, 2.6, 3), 20) << "the upper end of the range is reached too";
  // The other three in four stay near the exemplar's spread (sigma 0.3 rad).
  EXPECT_LE(spreadsAbove(s, 1.3, 0) + spreadsAbove(s, 1.3, 1) + spreadsAbove(s, 1.3, 2), 1);
  for (size_t i = 1; i < 200; ++i) {
    const double sp = localSample(spreadZeroCentre(), *test::barrett(), s, 7, i).spreadRad;
    EXPECT_TRUE(sp >= 0.0 && sp <= M_PI + 1e-12) << "sample " << i << ": spread " << sp << " outside the hand's range";
  }
}

TEST(LocalSamples, WithoutAnySpreadThePostureStaysNearTheExemplars) {
  SampleSpread s;
  s.anySpreadEvery = 0;
  EXPECT_LE(spreadsAbove(s, 1.3, -1), 1);
}

TEST(LocalSamples, SampleZeroIsTheCentreAndTheSameSeedGivesTheSamePose) {
  const SampleSpread s;
  const SampleCentre c = spreadZeroCentre();
  const SweepPose zero = localSample(c, *test::barrett(), s, 7, 0);
  EXPECT_EQ(zero.spreadRad, c.pose.spreadRad);
  EXPECT_EQ(zero.direction.latDeg, c.pose.direction.latDeg);
  for (size_t i : {3u, 7u, 11u}) {
    const SweepPose a = localSample(c, *test::barrett(), s, 7, i), b = localSample(c, *test::barrett(), s, 7, i);
    EXPECT_EQ(a.spreadRad, b.spreadRad);
    EXPECT_EQ(a.flexRad, b.flexRad);
    EXPECT_EQ(a.direction.lonDeg, b.direction.lonDeg);
    EXPECT_TRUE(a.aim.isApprox(b.aim));
    EXPECT_NE(localSample(c, *test::barrett(), s, 8, i).spreadRad, a.spreadRad) << "another seed, another sample";
  }
}

}  // namespace
}  // namespace semgrasp
