// The paper's experiment at full scale on one bundled pair: a default 8100-view map of the YCB
// mug, evaluated on the MuJoCo mug. The floors sit a few points under the figures measured when
// they were written (docs/method.md, the Fig. 12 table), so a regression in rendering, features,
// search or voting fails.
#include <gtest/gtest.h>

#include "core/map/approach_eval.h"
#include "core/map/approach_methods.h"
#include "core/map/map_builder.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

class FullMugMap : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    source_ = new ObjectModel(loadObject("ycb_025_mug", test::modelsDir()));
    map_ = new AffordanceMap(buildMap(*source_, MapBuildParams{}));
  }
  static void TearDownTestSuite() {
    delete map_;
    delete source_;
  }
  static ApproachEvalResult run(const std::string& method, double yaw, const std::string& target = "mujoco_mug",
                                size_t trials = 2025, bool reducible = true) {
    ApproachEvalParams p = approachMethod(method, map_->meta.sphere.stepDeg);
    p.yawDeg = yaw;
    // 2025: 11 whole latitude rings spread from 0 to 80 deg (trialSubset); a fifth of them under
    // the sanitizers where the floors still hold on those rings (`reducible`).
    p.maxTrials = reducible && test::reducedSizes() ? trials / 5 : trials;
    return evaluateApproach(*map_, loadObject(target, test::modelsDir()), p);
  }
  static ObjectModel* source_;
  static AffordanceMap* map_;
};
ObjectModel* FullMugMap::source_ = nullptr;
AffordanceMap* FullMugMap::map_ = nullptr;

TEST_F(FullMugMap, HasThePapersSampling) { EXPECT_EQ(map_->size(), 8100u); }

TEST_F(FullMugMap, PaperMethodOnAnotherMug) {
  // Every trial even under the sanitizers: the single view's accuracy changes with latitude, and
  // on the 5 rings of a fifth it measured 59 % / 73 %, not the sphere's figure.
  const ApproachEvalResult r = run("paper", 0, "mujoco_mug", 2025, false);
  // Measured: about 79 % under 10 deg, 87 % under 20 deg (the issue quotes 73 % / 86 %).
  EXPECT_GE(r.within20, 0.82);
  EXPECT_GE(r.within10, 0.72);
  EXPECT_LT(r.msPerQuery, 50.0) << "sanity only; latency is measured by semgrasp bench";
}

TEST_F(FullMugMap, MultiViewWithGravityPriorBeatsThePaperAtAnyHeading) {
  for (const double yaw : {0.0, 90.0, 200.0}) {
    const ApproachEvalResult paper = run("paper", yaw), ours = run("multiview+gravity", yaw);
    // Measured at yaw 0: about 99 % under 10 deg and under 20 deg.
    EXPECT_GE(ours.within20, 0.95) << "yaw " << yaw;
    EXPECT_GE(ours.within10, 0.90) << "yaw " << yaw;
    EXPECT_GT(ours.within10, paper.within10) << "yaw " << yaw;
  }
}

TEST_F(FullMugMap, OrbitRecoversTheThinConcaveMugThePaperFailsOn) {
  const ApproachEvalResult paper = run("paper", 0, "mug_thin_concave", 600);
  const ApproachEvalResult orbit = run("orbit", 0, "mug_thin_concave", 600);
  // Measured on all 8100 views: paper about 31 % / 76 %, orbit about 97 % / 100 % (docs/method.md).
  EXPECT_LT(paper.within10, 0.5);
  EXPECT_GE(orbit.within10, 0.88);
  EXPECT_GE(orbit.within20, 0.95);
}

}  // namespace
}  // namespace semgrasp
