// What the README claims of Table 1, guarded on a subset of its rows: the mug map built and its
// recipe exemplars authored as scripts/make-maps.sh does, then `eval-plan` on two of its targets
// and a trial mug (an object folder) with the defaults (the source's parts carried over, the ceiling beside each row). In every row
// both top grasps are stable and fit, reach half the ceiling's best epsilon and are robust to
// pose error (0.75), and the ceiling holds: no planner grasp that fits is better than it. Time
// is not asserted (benchmarks measure it; a test under load must not fail on a clock).
// At yaw 0 only (each row costs CI about 40 s); under the sanitizers (reduced sizes) one target.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/exemplar_recipes.h"
#include "core/common/atomic_file.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
using nlohmann::json;

TEST(TableOneRows, TheMugRowsAreServedWithMarginAndRobustnessAndTheCeilingHolds) {
  const std::string dir = test::tempDir("table-one-rows");
  ASSERT_EQ(cli::runSemgrasp({"build-map", "ycb_025_mug", "-o", dir + "/ycb_025_mug.sgmap"}), 0);
  for (const auto& r : cli::loadExemplarRecipes(cli::exemplarRecipePath(test::modelsDir(), "ycb_025_mug"))) {
    std::vector<std::string> a{"author", "--map", dir + "/ycb_025_mug.sgmap", "--label", r.label};
    a.insert(a.end(), r.options.begin(), r.options.end());
    ASSERT_EQ(cli::runSemgrasp(a), 0) << r.label;
  }
  const bool reduced = test::reducedSizes();
  const std::string out = dir + "/rows.json";
  // And a mug no rule was drawn from, as an object folder (make-objects --trial).
  ASSERT_EQ(cli::runSemgrasp({"make-objects", "--trial", "--only", "trial_mug_straight", "--out", dir + "/trial"}), 0);
  ASSERT_EQ(cli::runSemgrasp({"eval-plan", "--maps", dir, "--yaws", "0", "--targets",
                              reduced ? "mujoco_mug" : "mujoco_mug,mug_thin_concave," + dir + "/trial/trial_mug_straight", "--json", out}),
            0);
  const json j = json::parse(readFileBytes(out));
  ASSERT_EQ(j.at("total").get<int>(), reduced ? 1 : 3);
  if (!reduced) {
    EXPECT_EQ(j.at("rows").back().at("target"), "trial_mug_straight");
  }
  for (const json& row : j.at("rows")) {
    const std::string name = row.at("target").get<std::string>() + " yaw " + std::to_string(row.at("yaw_deg").get<double>());
    const json& c = row.at("ceiling");
    ASSERT_GT(c.at("fitting").get<long>() + c.at("refined_fitting").get<long>(), 0) << name;
    const double best = c.at("best_epsilon").get<double>();
    ASSERT_GE(row.at("grasps").size(), 2u) << name;
    for (size_t i = 0; i < 2; ++i) {
      const json& g = row.at("grasps")[i];
      EXPECT_GT(g.at("epsilon").get<double>(), 0.0) << name << " #" << i + 1;
      EXPECT_TRUE(g.at("constraint_ok").get<bool>()) << name << " #" << i + 1 << ": " << g.at("constraint");
      EXPECT_GE(g.at("margin").get<double>(), 0.5) << name << " #" << i + 1;
      if (g.at("constraint_ok").get<bool>()) {
        EXPECT_LE(g.at("epsilon").get<double>(), best + 1e-12) << name << " #" << i + 1 << ": the ceiling must hold";
      }
    }
    for (size_t i = 0; i < 2; ++i)
      EXPECT_GE(row.at("grasps")[i].at("robustness").get<double>(), 0.75) << name << " #" << i + 1;
    // The ceiling measured the robustness of what it kept, and some of it meets both bars too.
    EXPECT_GE(c.at("measured").get<int>(), 2) << name;
    EXPECT_GE(c.at("solid").get<int>(), 1) << name;
    EXPECT_LE(c.at("solid").get<int>(), c.at("measured").get<int>()) << name;
    EXPECT_LE(c.at("best_robust_epsilon").get<double>(), best + 1e-12) << name;
  }
}

}  // namespace
}  // namespace semgrasp
