// `semgrasp eval-parts` and `make-objects --trial`: the trial shapes written as object folders,
// and the part prior's two methods measured on them against their own parts.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
using nlohmann::json;

TEST(EvalPartsCli, TrialObjectsAreWrittenOnlyWhereAskedWithTheirParts) {
  EXPECT_TRUE(test::refused({"make-objects", "--trial"}, cli::kExitUsage, "--trial needs --out DIR"));
  const std::string dir = test::tempDir("trial-objects");
  ASSERT_EQ(cli::runSemgrasp({"make-objects", "--trial", "--only", "trial_knob", "--out", dir}), 0);
  const ObjectModel knob = loadObject(dir + "/trial_knob", test::modelsDir());
  EXPECT_EQ(knob.info.objectClass, "handle");
  ASSERT_NE(knob.part("grip"), nullptr);
  ASSERT_NE(knob.part("base"), nullptr);
  // The head is wider than the rose's neck and stands above it.
  EXPECT_GT(knob.part("grip")->box.min().z(), 0.03);
  EXPECT_TRUE(test::refused({"make-objects", "--trial", "--only", "handle_bar", "--out", dir}, cli::kExitInput, "no trial object named"));
}

TEST(EvalPartsCli, MeasuresBothMethodsOnEachPartAndRefusesAnotherClass) {
  const std::string out = test::tempDir("eval-parts") + "/parts.json";
  const test::CliRun r = test::runCli({"eval-parts", "--source", "gazebo_door_handle", "handle_bar", "--yaws", "0,90", "--json", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(readFileBytes(out));
  EXPECT_EQ(j.at("format"), "semgrasp-eval-parts");
  ASSERT_EQ(j.at("rows").size(), 2u * 3u);  // grip, grip_mid and base at two yaws
  for (const json& row : j.at("rows")) {
    for (const char* m : {"rules", "registered"}) {
      const double iou = row.at(m).at("iou");
      EXPECT_GE(iou, 0.0);
      EXPECT_LE(iou, 1.0);
    }
    EXPECT_GT(row.at("own_samples").get<int>(), 0);
  }
  // The bar's grip by rules: the ends and section rules were written for it.
  int grips = 0;
  for (const json& row : j.at("rows"))
    if (row.at("part") == "grip") {
      ++grips;
      EXPECT_GT(row.at("rules").at("iou").get<double>(), 0.8) << row.dump();
      // Why the rules stay (docs/method.md, Rank): registered, the lever's one neck lands on one
      // of the bar's posts and the grip runs down it.
      EXPECT_LT(row.at("registered").at("iou").get<double>(), row.at("rules").at("iou").get<double>() - 0.1) << row.dump();
      EXPECT_LT(row.at("registered").at("box").at("min")[2].get<double>(), row.at("own").at("min")[2].get<double>() - 0.01);
    }
  EXPECT_EQ(grips, 2);
  EXPECT_TRUE(test::refused({"eval-parts", "--source", "gazebo_door_handle", "mug_wide"}, cli::kExitInput, "is a 'mug'"));
  EXPECT_TRUE(test::refused({"eval-parts", "--source", "gazebo_door_handle", "--yaws", "0,x"}, cli::kExitUsage, "'x' is not a number of degrees"));
  EXPECT_TRUE(test::refused({"eval-parts", "handle_bar"}, cli::kExitUsage, "--source"));
  // A bare mesh has no parts to compare with.
  EXPECT_TRUE(test::refused({"eval-parts", "--source", "gazebo_door_handle", test::modelsDir() + "/objects/handle_bar/handle_bar.obj"},
                            cli::kExitInput, "has no part regions to compare with"));
}

}  // namespace
}  // namespace semgrasp
