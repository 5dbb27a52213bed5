// `semgrasp author` and `semgrasp map`: a stable, task-fitting grasp is stored in the map; an
// unstable one, or one that breaks its task, is refused and the map is left byte for byte as it was.
#include <gtest/gtest.h>

#include <algorithm>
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

// `author --recipes FILE`: every line of an exemplars.txt authored in order, the map saved once,
// only when all are; a line that fails names the file and the line and leaves the map as it was.
TEST_F(AuthorCli, RecipesAreAuthoredAllTogetherOrNotAtAll) {
  const std::string good = dir_ + "/good.txt", bad = dir_ + "/bad.txt", odd = dir_ + "/odd.txt", none = dir_ + "/none.txt";
  writeFileAtomically(good, "# two grasps\npour-water --approach 5,270 --roll 90  # a side wrap\n\nrim-hook --approach 45,180 --roll 90\n");
  writeFileAtomically(bad, "pour-water --approach 5,270 --roll 90\npour-water --approach 88,0\n");
  writeFileAtomically(odd, "pour-water --approach 5,270 --roll 90\npour-water --approach 5,270 --bogus 1\n");
  writeFileAtomically(none, "# nothing here\n");
  const std::string before = readFileBytes(map_);
  EXPECT_TRUE(test::refused({"author", "--map", map_, "--recipes", bad}, cli::kExitInput, "bad.txt, line 2: not authored: the grasp is not stable"));
  EXPECT_TRUE(test::refused({"author", "--map", map_, "--recipes", odd}, cli::kExitInput, "odd.txt: line 2: unknown option --bogus"));
  EXPECT_TRUE(test::refused({"author", "--map", map_, "--recipes", none}, cli::kExitInput, "none.txt: holds no recipes"));
  EXPECT_TRUE(test::refused({"author", "--map", map_, "--recipes", good, "--label", "x"}, cli::kExitUsage, "--label"));
  EXPECT_EQ(readFileBytes(map_), before) << "a recipe that fails leaves the map byte for byte as it was";

  ASSERT_EQ(runSemgrasp({"author", "--map", map_, "--recipes", good}), 0);
  const json j = show();
  ASSERT_EQ(j.at("grasps").size(), 2u);
  std::vector<std::string> labels;
  for (const auto& g : j.at("grasps")) labels.push_back(g.at("label"));
  std::sort(labels.begin(), labels.end());
  EXPECT_EQ(labels, (std::vector<std::string>{"pour-water", "rim-hook"}));
  // The same grasps as authored one at a time.
  const std::string single = dir_ + "/single.sgmap";
  writeFileAtomically(single, before);
  ASSERT_EQ(runSemgrasp({"author", "--map", single, "--label", "pour-water", "--approach", "5,270", "--roll", "90"}), 0);
  ASSERT_EQ(runSemgrasp({"author", "--map", single, "--label", "rim-hook", "--approach", "45,180", "--roll", "90"}), 0);
  ASSERT_EQ(runSemgrasp({"map", "show", single, "--json", dir_ + "/single.json"}), 0);
  const json k = json::parse(readFileBytes(dir_ + "/single.json"));
  ASSERT_EQ(k.at("grasps").size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(k.at("grasps")[i].at("epsilon"), j.at("grasps")[i].at("epsilon")) << i;
    EXPECT_EQ(k.at("grasps")[i].at("entry"), j.at("grasps")[i].at("entry")) << i;
  }
}

}  // namespace semgrasp
