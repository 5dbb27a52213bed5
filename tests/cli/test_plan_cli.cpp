// `semgrasp plan`: the documented keys, same seed same grasps, and refusals (unknown task, a map
// of another class, a map with no grasps).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "core/common/atomic_file.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
using cli::runSemgrasp;
using nlohmann::json;

class PlanCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::tempDir("plan-cli");
    empty_ = dir_ + "/empty.sgmap";
    map_ = dir_ + "/mug.sgmap";
    ASSERT_EQ(runSemgrasp({"build-map", "ycb_025_mug", "-o", empty_, "--step-deg", "10", "--resolution", "64"}), 0);
    std::filesystem::copy_file(empty_, map_);
    ASSERT_EQ(runSemgrasp({"author", "--map", map_, "--label", "pour-water", "--approach", "5,270", "--roll", "90"}), 0);
  }
  static json plan(const std::string& name, std::vector<std::string> extra = {}) {
    const std::string out = dir_ + "/" + name + ".json";
    std::vector<std::string> a{"plan", "--map", map_, "--target", "ycb_025_mug", "--task", "pour-water", "--iterations", "300",
                               "--seed", "3", "--json", out};
    a.insert(a.end(), extra.begin(), extra.end());
    EXPECT_EQ(runSemgrasp(a), 0);
    return json::parse(readFileBytes(out));
  }
  static std::string dir_, map_, empty_;
};
std::string PlanCli::dir_, PlanCli::map_, PlanCli::empty_;

}  // namespace

TEST_F(PlanCli, PlansStableGraspsWithTheDocumentedKeys) {
  // From a map direction with the multi-view estimator, the estimate is exact.
  const json j = plan("keys", {"--initial", "30,40", "--method", "multiview+gravity"});
  EXPECT_EQ(j.at("target"), "ycb_025_mug");
  EXPECT_EQ(j.at("task"), "pour-water");
  EXPECT_TRUE(j.at("estimate").contains("estimated"));
  EXPECT_TRUE(j.at("estimate").contains("adjusted"));
  ASSERT_GE(j.at("grasps").size(), 1u);
  for (const auto& g : j.at("grasps")) {
    EXPECT_GT(g.at("epsilon").get<double>(), 0.0);
    for (const char* k : {"volume", "distance", "joints", "pose", "contacts", "tactile", "constraint_ok"}) EXPECT_TRUE(g.contains(k)) << k;
  }
  // On its own source at the exemplar's direction, the best grasp is the exemplar again.
  EXPECT_LT(j.at("grasps")[0].at("distance").get<double>(), 0.01);
  EXPECT_TRUE(j.at("grasps")[0].at("constraint_ok").get<bool>());
  EXPECT_GT(j.at("seconds").get<double>(), 0.0);
}

TEST_F(PlanCli, SameSeedSameGrasps) {
  const json a = plan("seed-a"), b = plan("seed-b");
  ASSERT_EQ(a.at("grasps").size(), b.at("grasps").size());
  for (size_t i = 0; i < a.at("grasps").size(); ++i) {
    EXPECT_EQ(a.at("grasps")[i].at("joints"), b.at("grasps")[i].at("joints"));
    EXPECT_EQ(a.at("grasps")[i].at("epsilon"), b.at("grasps")[i].at("epsilon"));
    EXPECT_EQ(a.at("grasps")[i].at("pose"), b.at("grasps")[i].at("pose"));
  }
  EXPECT_EQ(a.at("stats"), b.at("stats"));
}

TEST_F(PlanCli, RefusesWhatItCannotPlan) {
  EXPECT_EQ(runSemgrasp({"plan", "--map", map_, "--target", "mujoco_mug", "--task", "answer-call"}), 2);
  EXPECT_EQ(runSemgrasp({"plan", "--map", map_, "--target", "phone_handset", "--task", "pour-water"}), 2);
  EXPECT_EQ(runSemgrasp({"plan", "--map", empty_, "--target", "mujoco_mug", "--task", "pour-water"}), 2);
  EXPECT_EQ(runSemgrasp({"plan", "--map", dir_ + "/none.sgmap", "--target", "mujoco_mug", "--task", "pour-water"}), 1);
}

}  // namespace semgrasp
