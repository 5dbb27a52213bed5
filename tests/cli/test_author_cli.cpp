// `semgrasp author` and `semgrasp map`: a stable, task-fitting grasp is stored in the map; an
// unstable one, or one that breaks its task, is refused and the map is left byte for byte as it was.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "core/common/atomic_file.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
using cli::runSemgrasp;
using nlohmann::json;

class AuthorCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::tempDir("author-cli");
    map_ = dir_ + "/mug.sgmap";
    ASSERT_EQ(runSemgrasp({"build-map", "ycb_025_mug", "-o", map_, "--step-deg", "30", "--resolution", "32"}), 0);
  }
  json show() {
    EXPECT_EQ(runSemgrasp({"map", "show", map_, "--json", dir_ + "/show.json"}), 0);
    return json::parse(readFileBytes(dir_ + "/show.json"));
  }
  std::string dir_, map_;
};

}  // namespace

TEST_F(AuthorCli, StableTaskFittingGraspIsStoredAndCanBeRemoved) {
  ASSERT_EQ(runSemgrasp({"author", "--map", map_, "--label", "pour-water", "--approach", "5,270", "--roll", "90"}), 0);
  json j = show();
  ASSERT_EQ(j.at("grasps").size(), 1u);
  EXPECT_EQ(j.at("grasps")[0].at("label"), "pour-water");
  EXPECT_GT(j.at("grasps")[0].at("epsilon").get<double>(), 0.0);
  EXPECT_EQ(j.at("grasps")[0].at("lon_deg").get<double>(), 270.0);
  const int entry = j.at("grasps")[0].at("entry").get<int>();
  EXPECT_TRUE(test::refused({"map", "remove-grasp", map_, "--entry", std::to_string(entry + 1)}, cli::kExitInput, "holds 0 grasps"));
  ASSERT_EQ(runSemgrasp({"map", "remove-grasp", map_, "--entry", std::to_string(entry)}), 0);
  EXPECT_TRUE(show().at("grasps").empty());
}

TEST_F(AuthorCli, RefusalsLeaveTheMapUntouched) {
  const std::string before = readFileBytes(map_);
  // Unstable: from straight above onto the rim.
  EXPECT_TRUE(test::refused({"author", "--map", map_, "--label", "pour-water", "--approach", "88,0"}, cli::kExitInput,
                            "not authored: the grasp is not stable"));
  // Stable, but the palm's base reaches 32 mm into the opening's column: not a pour-water grasp.
  EXPECT_TRUE(test::refused({"author", "--map", map_, "--label", "pour-water", "--approach", "45,180", "--roll", "90"},
                            cli::kExitInput, "does not fit the task pour-water"));
  EXPECT_TRUE(test::refused({"author", "--map", map_, "--label", "Pour Water", "--approach", "5,270", "--roll", "90"}, cli::kExitInput,
                            "grasp label 'Pour Water': use lower-case letters"));
  EXPECT_TRUE(test::refused({"author", "--map", dir_ + "/missing.sgmap", "--label", "x", "--approach", "5,270"}, cli::kExitInput,
                            "missing.sgmap: cannot open for reading"));
  EXPECT_EQ(readFileBytes(map_), before);
  // A label that is not a task of the class is free-form and only needs stability.
  EXPECT_EQ(runSemgrasp({"author", "--map", map_, "--label", "rim-hook", "--approach", "45,180", "--roll", "90"}), 0);
  EXPECT_EQ(show().at("grasps").size(), 1u);
}

}  // namespace semgrasp
