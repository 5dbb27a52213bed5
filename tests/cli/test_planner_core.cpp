// The planner at the core level (planSemanticGrasp): results come in the documented order and
// `top` is honoured; a cancel stops the search before it has spent its budget; the same seed
// gives the same grasps with 1 and with 2 threads; another seed gives another search. The map
// and its exemplar are made with the CLI (build-map, author) on the YCB mug, planned on the
// MuJoCo mug with the source's parts carried over, as Table 1 is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>

#include "app/cli/commands.h"
#include "core/planning/plan_report.h"
#include "core/common/error.h"
#include "core/map/approach_eval.h"
#include "core/map/approach_methods.h"
#include "core/map/map_io.h"
#include "core/planning/semantic_planner.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

class PlannerCore : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string dir = test::tempDir("planner-core");
    const std::string path = dir + "/mug.sgmap";
    ASSERT_EQ(cli::runSemgrasp({"build-map", "ycb_025_mug", "-o", path, "--step-deg", "10", "--resolution", "64"}), 0);
    ASSERT_EQ(cli::runSemgrasp({"author", "--map", path, "--label", "pour-water", "--approach", "5,270", "--roll", "90"}), 0);
    map_ = new AffordanceMap(loadMap(path));
    target_ = new ObjectModel(loadObject("mujoco_mug", test::modelsDir()));
    prior_ = new PartPrior(partPriorFor(*map_, *target_, 0.0, "source", test::modelsDir()).prior);
  }
  static void TearDownTestSuite() {
    delete map_;
    delete target_;
    delete prior_;
  }
  static PlannerParams small() {
    PlannerParams p;
    p.estimator = approachMethod("orbit", map_->meta.sphere.stepDeg);
    p.samples = 48;
    p.iterations = 400;
    p.top = 4;
    return p;
  }
  static PlanResult plan(const PlannerParams& p, const Progress& progress = {}) {
    return planSemanticGrasp(*map_, test::barrett(), yawedMesh(target_->mesh, 90.0), "pour-water", p, progress, *prior_);
  }
  // Two plans: with `p`, then with `p` changed by `change`.
  static std::pair<PlanResult, PlanResult> twoPlans(PlannerParams p, const std::function<void(PlannerParams&)>& change) {
    PlanResult a = plan(p);
    change(p);
    return {std::move(a), plan(p)};
  }
  static AffordanceMap* map_;
  static ObjectModel* target_;
  static PartPrior* prior_;
};
AffordanceMap* PlannerCore::map_ = nullptr;
ObjectModel* PlannerCore::target_ = nullptr;
PartPrior* PlannerCore::prior_ = nullptr;

bool sameGrasp(const PlannedGrasp& a, const PlannedGrasp& b) {
  return a.outcome.grasp.state.wrist.isApprox(b.outcome.grasp.state.wrist, 1e-12) &&
         a.outcome.grasp.state.joints.isApprox(b.outcome.grasp.state.joints, 1e-12) && a.chain == b.chain &&
         a.iteration == b.iteration;
}

}  // namespace

TEST_F(PlannerCore, ResultsComeInTheDocumentedOrderAndTopIsHonoured) {
  PlannerParams p = small();
  const PlanResult r = plan(p);
  ASSERT_GE(r.grasps.size(), 2u) << r.reason;
  EXPECT_LE(r.grasps.size(), 4u);
  EXPECT_FALSE(r.parts.parts.empty());  // the source's parts were carried over
  // Predicted to fit before predicted not to. The measured (robustness >= 0) come before the
  // unmeasured: those that meet both bars (margin and robustness) first, then by margin x
  // robustness - similarity x score. The unmeasured keep the older order (nearer to fitting, then score).
  auto solid = [&](const PlannedGrasp& g) { return g.margin >= p.marginBar && g.robustness >= p.robustnessBar; };
  auto key = [&](const PlannedGrasp& g) { return g.margin * g.robustness - p.similarityWeight * g.score; };
  for (size_t i = 0; i + 1 < r.grasps.size(); ++i) {
    const PlannedGrasp& a = r.grasps[i];
    const PlannedGrasp& b = r.grasps[i + 1];
    EXPECT_GT(a.outcome.quality.epsilon, 0.0);
    EXPECT_GE(a.predictedFit, b.predictedFit) << i;
    EXPECT_GE(a.robustness >= 0.0, b.robustness >= 0.0) << i;
    if (a.robustness >= 0.0 && b.robustness >= 0.0) {
      EXPECT_GE(solid(a), solid(b)) << i;
      if (solid(a) == solid(b)) {
        EXPECT_GE(key(a), key(b)) << i;
      }
    } else if (a.predictedFit == b.predictedFit && !a.predictedFit && a.shortfall != b.shortfall) {
      EXPECT_LT(a.shortfall, b.shortfall) << i;
    } else if (a.predictedFit == b.predictedFit && b.robustness < 0.0 && a.robustness < 0.0) {
      EXPECT_LE(a.score, b.score) << i;
    }
    EXPECT_NEAR(a.score, a.distance + p.partWeight * a.partOffset, 1e-12);
    EXPECT_GE(a.margin, 0.0);
    if (a.predictedFit) {
      EXPECT_LE(a.margin, 1.0) << i;  // the margin is over the best predicted to fit
    }
  }
  ASSERT_GE(r.grasps.front().robustness, 0.0) << "the first grasp's robustness is measured";
  p.top = 1;
  const PlanResult one = plan(p);
  ASSERT_EQ(one.grasps.size(), 1u);
  EXPECT_TRUE(sameGrasp(one.grasps[0], r.grasps[0]));
}

TEST_F(PlannerCore, ACancelStopsTheSearchBeforeItsBudgetIsSpent) {
  PlannerParams p = small();
  p.samples = 400;
  p.iterations = 20000;
  size_t last = 0, total = 0, cancelAt = 0;
  auto progress = [&](size_t done, size_t all) {
    last = done;
    total = all;
    if (cancelAt == 0 && done >= 10) cancelAt = done;
    return cancelAt == 0;
  };
  EXPECT_THROW(plan(p, progress), Cancelled);
  ASSERT_GT(cancelAt, 0u);
  EXPECT_GE(last, cancelAt);      // the final report counts what was done
  EXPECT_LT(last, total / 2) << "iterations done " << last << " of " << total;
}

TEST_F(PlannerCore, TheSameSeedGivesTheSameGraspsWithOneAndTwoThreads) {
  PlannerParams p = small();
  p.threads = 1;
  const auto [a, b] = twoPlans(p, [](PlannerParams& q) { q.threads = 2; });
  ASSERT_GE(a.grasps.size(), 1u) << a.reason;
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_TRUE(sameGrasp(a.grasps[i], b.grasps[i])) << i;
    EXPECT_EQ(a.grasps[i].outcome.quality.epsilon, b.grasps[i].outcome.quality.epsilon) << i;
  }
  EXPECT_EQ(a.stats.stable, b.stats.stable);
  EXPECT_EQ(a.stats.closed, b.stats.closed);
}

TEST_F(PlannerCore, ADifferentSeedGivesADifferentSearch) {
  PlannerParams p = small();
  p.top = 6;
  p.restartWork = 0;  // one seed may search again and the other not: then their budgets differ
  const auto [a, b] = twoPlans(p, [](PlannerParams& q) { q.seed = 2; });
  ASSERT_GE(a.grasps.size(), 1u) << a.reason;
  ASSERT_GE(b.grasps.size(), 1u) << b.reason;
  // Same budget, same work counted; but the grasps found are not the same ones.
  EXPECT_EQ(a.stats.samples, b.stats.samples);
  bool differ = a.grasps.size() != b.grasps.size() || a.stats.stable != b.stats.stable;
  for (size_t i = 0; !differ && i < a.grasps.size(); ++i) differ = !sameGrasp(a.grasps[i], b.grasps[i]);
  EXPECT_TRUE(differ) << "seed 1 and seed 2 found the same " << a.grasps.size() << " grasps";
}

TEST_F(PlannerCore, ASearchWithoutTwoSolidGraspsRunsAgainWithinItsWorkBudget) {
  // A robustness bar above 1 leaves every search without a solid grasp, so it runs again: its
  // samples once more from another stream, no annealing, and every report's count reaches the
  // total, which counted the restart in.
  PlannerParams p = small();
  p.robustnessBar = 1.01;
  p.restartWork = UINT64_MAX;  // whatever the first search cost
  size_t last = 0, total = 0;
  const PlanResult again = plan(p, [&](size_t done, size_t all) {
    last = done;
    total = all;
    return true;
  });
  EXPECT_EQ(again.stats.restarts, 1);
  EXPECT_EQ(last, total);
  EXPECT_GT(again.stats.collisionWork, 0u);
  // The same plan with the restart off, or with a budget below what the first search cost.
  p.restartWork = 0;
  const PlanResult once = plan(p);
  EXPECT_EQ(once.stats.restarts, 0);
  EXPECT_EQ(again.stats.samples, 2 * once.stats.samples);
  EXPECT_EQ(again.stats.states, once.stats.states) << "the restart anneals no more";
  EXPECT_GT(again.stats.collisionWork, once.stats.collisionWork);
  p.restartWork = once.stats.collisionWork - 1;
  EXPECT_EQ(plan(p).stats.restarts, 0);
  p.restartWork = once.stats.collisionWork;
  EXPECT_EQ(plan(p).stats.restarts, 1);
  // Bars every measured grasp meets: two solid ones, so no restart.
  p = small();
  p.restartWork = UINT64_MAX;
  p.robustnessBar = 0.0;
  p.marginBar = 0.0;
  EXPECT_EQ(plan(p).stats.restarts, 0);
}

TEST_F(PlannerCore, TheRestartAndItsWorkAreTheSameWithOneAndTwoThreads) {
  // The work meter sums FCL's tests: each follows from its poses alone, so the budget decides the
  // same way whatever the thread count.
  PlannerParams p = small();
  p.robustnessBar = 1.01;
  p.restartWork = UINT64_MAX;
  p.threads = 1;
  const auto [a, b] = twoPlans(p, [](PlannerParams& q) { q.threads = 2; });
  EXPECT_EQ(a.stats.restarts, 1);
  EXPECT_EQ(a.stats.collisionWork, b.stats.collisionWork);
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (size_t i = 0; i < a.grasps.size(); ++i) EXPECT_TRUE(sameGrasp(a.grasps[i], b.grasps[i])) << i;
}

// The exemplar's joints go into the hand by name: a map whose record lists them backwards plans as
// the map itself does (taken by position, eq. 1 would compare each joint with another one).
TEST_F(PlannerCore, TheExemplarsJointsAreTakenByName) {
  PlannerParams p = small();
  p.restartWork = 0;
  AffordanceMap backwards = *map_;
  size_t reversed = 0;
  for (MapEntry& e : backwards.entries)
    for (GraspRecord& g : e.grasps) {
      std::reverse(g.jointNames.begin(), g.jointNames.end());
      std::reverse(g.joints.begin(), g.joints.end());
      ++reversed;
    }
  ASSERT_EQ(reversed, 1u);
  const PlanResult a = plan(p);
  const PlanResult b = planSemanticGrasp(backwards, test::barrett(), yawedMesh(target_->mesh, 90.0), "pour-water", p, {}, *prior_);
  ASSERT_GE(a.grasps.size(), 1u) << a.reason;
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_TRUE(sameGrasp(a.grasps[i], b.grasps[i])) << i;
    EXPECT_EQ(a.grasps[i].distance, b.grasps[i].distance) << i;
  }
  EXPECT_EQ(b.exemplar.jointNames, a.exemplar.jointNames) << "the exemplar is reported in the hand's order";
}

}  // namespace semgrasp
