// `semgrasp search`, the ceiling: its counts and JSON keys, that each grasp it reports is what
// `semgrasp grasp` gives for the same pre-grasp (the sweep is the shell loop, done right), the
// same seed with 1 and 2 threads, a bare mesh (fit not checkable), and refusals.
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

// A small grid on the wide mug: side approaches at lat 15 from four sides, two rolls.
json search(const std::string& name, std::vector<std::string> extra = {}) {
  const std::string out = test::tempDir("search-cli-" + name) + "/s.json";
  std::vector<std::string> a{"search", "--object", "mug_wide", "--task", "pour-water", "--lats", "15", "--lon-step", "90",
                             "--rolls", "90,270", "--spreads", "0", "--flexes", "0,0.6", "--json", out};
  a.insert(a.end(), extra.begin(), extra.end());
  EXPECT_EQ(runSemgrasp(a), 0);
  return json::parse(readFileBytes(out));
}

std::string list(const json& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + std::to_string(x.get<double>());
  return s;
}

}  // namespace

TEST(SearchCli, CountsAndGraspsAsGraspReportsThem) {
  const json j = search("keys");
  EXPECT_EQ(j.at("closed"), j.at("total"));
  EXPECT_GT(j.at("closed").get<long>(), 0);
  EXPECT_LE(j.at("stable").get<long>(), j.at("closed").get<long>());
  EXPECT_LE(j.at("fitting").get<long>(), j.at("stable").get<long>());
  EXPECT_GT(j.at("refined").get<long>(), 0);
  EXPECT_GE(j.at("best_epsilon").get<double>(), j.at("grid_best_epsilon").get<double>()) << "refinement keeps the grid's best";
  EXPECT_GE(j.at("best_robustness").get<double>(), 0.0);
  EXPECT_GT(j.at("seconds").get<double>(), 0.0);
  ASSERT_GE(j.at("grasps").size(), 1u) << "the wide mug can be held for pouring from its side (issue 10)";
  double previous = 1e9;
  for (const auto& g : j.at("grasps")) {
    EXPECT_TRUE(g.at("constraint_ok").get<bool>());
    EXPECT_GT(g.at("epsilon").get<double>(), 0.0);
    EXPECT_LE(g.at("epsilon").get<double>(), previous);  // best first
    previous = g.at("epsilon").get<double>();
  }
  // The best one, closed again by `semgrasp grasp` from the pre-grasp it closed from: the same grasp.
  // (A refined grasp's pre-grasp is a wrist pose and joints, not a grid point.)
  const json& start = j.at("grasps")[0].at("start");
  const std::string out = test::tempDir("search-cli-regrasp") + "/g.json";
  ASSERT_EQ(runSemgrasp({"grasp", "--object", "mug_wide", "--pose", list(start.at("pose")), "--joints", list(start.at("joints")),
                         "--task", "pour-water", "--json", out}),
            0);
  const json g = json::parse(readFileBytes(out));
  EXPECT_TRUE(g.at("constraint_ok").get<bool>());
  // std::to_string keeps 6 decimals of the angles: the re-closed grasp is the same to within that.
  EXPECT_NEAR(g.at("epsilon").get<double>(), j.at("grasps")[0].at("epsilon").get<double>(), 0.01);
}

TEST(SearchCli, SameSeedSameSweepWithOneAndTwoThreads) {
  const json a = search("t1", {"--threads", "1", "--seed", "4"});
  const json b = search("t2", {"--threads", "2", "--seed", "4"});
  EXPECT_EQ(a.at("stable"), b.at("stable"));
  EXPECT_EQ(a.at("fitting"), b.at("fitting"));
  ASSERT_EQ(a.at("grasps").size(), b.at("grasps").size());
  for (size_t i = 0; i < a.at("grasps").size(); ++i) EXPECT_EQ(a.at("grasps")[i].at("wrist"), b.at("grasps")[i].at("wrist")) << i;
  const json c = search("s5", {"--seed", "5"});
  EXPECT_NE(a.at("grasps")[0].at("pregrasp"), c.at("grasps")[0].at("pregrasp")) << "the seed moves the grid points";
}

TEST(SearchCli, ABareMeshIsSweptButItsFitIsNotCheckable) {
  const std::string out = test::tempDir("search-cli-bare") + "/s.json";
  // A bare mesh has no class, so no task of its own.
  ASSERT_TRUE(test::refused({"search", "--object", test::modelsDir() + "/objects/mug_wide/mug_wide.obj", "--task", "pour-water",
                             "--lats", "15", "--lon-step", "180", "--rolls", "90", "--spreads", "0", "--flexes", "0.6", "--json", out},
                            cli::kExitInput, "unknown task 'pour-water' for mug_wide of class ''"));
  ASSERT_EQ(runSemgrasp({"search", "--object", test::modelsDir() + "/objects/mug_wide/mug_wide.obj", "--class", "mug", "--task",
                         "pour-water", "--lats", "15", "--lon-step", "180", "--rolls", "90", "--spreads", "0", "--flexes", "0.6",
                         "--json", out}),
            0);
  const json j = json::parse(readFileBytes(out));
  EXPECT_FALSE(j.at("checkable").get<bool>());
  EXPECT_EQ(j.at("fitting").get<long>(), 0);
  EXPECT_GT(j.at("closed").get<long>(), 0);
  EXPECT_TRUE(test::refused({"search", "--object", "mug_wide", "--task", "answer-call"}, cli::kExitInput,
                            "unknown task 'answer-call' for mug_wide of class 'mug' (it has: pour-water)"));
  EXPECT_TRUE(test::refused({"search", "--object", "mug_wide", "--task", "pour-water", "--lats", "15,x"}, cli::kExitUsage,
                            "--lats: 'x' is not a finite number"));
}

}  // namespace semgrasp
