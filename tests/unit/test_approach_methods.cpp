#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/map/approach_methods.h"

namespace semgrasp {
namespace {

// The presets as the methods list under the Fig. 12 tables describes them (docs/method.md; it was
// in the README when this test was named).
TEST(ApproachMethods, PresetsAreWhatTheREADMESays) {
  const ApproachMethod paper = approachMethod("paper", 2.0);
  EXPECT_EQ(paper.estimator.k, 5);
  EXPECT_TRUE(paper.extraViews.empty());
  EXPECT_FALSE(paper.estimator.gravityPrior);
  EXPECT_FALSE(paper.estimator.weightedVote);

  EXPECT_TRUE(approachMethod("weighted", 2.0).estimator.weightedVote);

  const ApproachMethod multi = approachMethod("multiview", 2.0);
  ASSERT_EQ(multi.extraViews.size(), 4u);  // -60, -30, +30, +60 deg in 2-deg steps
  EXPECT_EQ(multi.extraViews[0], std::make_pair(0, -30));
  EXPECT_EQ(multi.extraViews[3], std::make_pair(0, 30));
  EXPECT_FALSE(multi.estimator.gravityPrior);

  const ApproachMethod both = approachMethod("multiview+gravity", 2.0);
  EXPECT_EQ(both.extraViews, multi.extraViews);
  EXPECT_TRUE(both.estimator.gravityPrior);
  EXPECT_DOUBLE_EQ(both.estimator.latToleranceDeg, 4.0);

  const ApproachMethod three = approachMethod("three-views", 2.0);
  ASSERT_EQ(three.extraViews.size(), 2u);  // the first view and two more, a third of a turn apart
  EXPECT_EQ(three.extraViews[0], std::make_pair(0, 60));
  EXPECT_EQ(three.extraViews[1], std::make_pair(0, 120));
  EXPECT_TRUE(three.estimator.gravityPrior);
  EXPECT_DOUBLE_EQ(three.estimator.latToleranceDeg, 8.0);
  EXPECT_TRUE(three.estimator.knownElevation);
  EXPECT_EQ(three.estimator.joint, JointScore::Relative);

  const ApproachMethod orbit = approachMethod("orbit", 2.0);
  EXPECT_EQ(orbit.extraViews.size(), 11u);  // twelve views, 30 deg apart, around the object
  EXPECT_TRUE(orbit.estimator.gravityPrior);
  EXPECT_DOUBLE_EQ(orbit.estimator.latToleranceDeg, 8.0);
  EXPECT_TRUE(orbit.estimator.knownElevation);
  EXPECT_EQ(orbit.estimator.joint, JointScore::Summed);
  EXPECT_FALSE(both.estimator.knownElevation);  // one view's gravity methods keep the entry's own direction
  EXPECT_FALSE(approachMethod("gravity", 2.0).estimator.knownElevation);

  for (const auto& name : approachMethodNames()) EXPECT_NO_THROW(approachMethod(name, 2.0)) << name;
}

TEST(ApproachMethods, UnknownNameListsTheKnownOnes) {
  try {
    approachMethod("telepathy", 2.0);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("multiview+gravity"), std::string::npos) << e.what();
  }
  // Orbit offsets must fall on the map's grid: a 4-degree map takes them, a 7-degree one cannot.
  EXPECT_NO_THROW(approachMethod("orbit", 6.0));
  EXPECT_THROW(approachMethod("orbit", 7.0), InvalidArgument);
}

}  // namespace
}  // namespace semgrasp
