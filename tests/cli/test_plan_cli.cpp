// `semgrasp plan`: the documented keys, step 2 on a turned target, same seed same grasps, two
// processes on one database, and refusals (unknown task, a map of another class, no grasps).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>

#include "app/cli/commands.h"
#include "core/common/atomic_file.h"
#include "core/database/grasp_database.h"
#include "core/geometry/view_sphere.h"
#include "tests/support/cli_run.h"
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
                               "--samples", "60", "--seed", "3", "--json", out};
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
  // The best grasp is ranked on margin and robustness, with eq. 1 as a term, so on its own source
  // it need not be the exemplar. Ranked as before (no refinement, no robustness: eq. 1 and the
  // part term), the best grasp at the exemplar's direction is the exemplar again.
  const json eq1 = plan("eq1", {"--initial", "30,40", "--method", "multiview+gravity", "--refine-rounds", "0",
                                "--robust-candidates", "0"});
  EXPECT_LT(eq1.at("grasps")[0].at("distance").get<double>(), 0.01);
  EXPECT_TRUE(eq1.at("grasps")[0].at("robustness").is_null());
  for (const auto& g : j.at("grasps")) {
    EXPECT_TRUE(g.at("robustness").is_number()) << "the top grasps' robustness is measured";
    EXPECT_TRUE(g.at("robustness_checked").is_number());
    EXPECT_TRUE(g.contains("margin"));
  }
  EXPECT_EQ(j.at("robustness_model").at("tries").get<int>(), 16);
  EXPECT_NE(j.at("robustness_checked_seed"), j.at("robustness_model").at("seed")) << "the check draws its own errors";
  // A grasp returned as solid was confirmed with more tries than the first measurement's.
  int solid = 0;
  for (const auto& g : j.at("grasps")) {
    if (g.at("margin").get<double>() >= 0.5 && g.at("robustness").get<double>() >= 0.75) {
      EXPECT_EQ(g.at("robustness_tries").get<int>(), 32);
      ++solid;
    }
  }
  EXPECT_GE(solid, 1) << "the source's own mug has a solid grasp";
  EXPECT_TRUE(j.at("grasps")[0].at("constraint_ok").get<bool>());
  EXPECT_GT(j.at("seconds").get<double>(), 0.0);
}

// Step 2: the target is the source turned by 90 degrees about +z. The estimate recovers the turn
// and the hand is sent to the exemplar's direction turned with it.
TEST_F(PlanCli, StepTwoRecoversTheHeadingOfATurnedTarget) {
  const json j = plan("yaw90", {"--yaw", "90"});
  const json& est = j.at("estimate");
  const double heading = est.at("heading_deg").get<double>();
  EXPECT_LT(std::abs(std::remainder(heading - 90.0, 360.0)), 15.0) << est.dump();
  const json& ex = j.at("exemplar").at("direction");
  EXPECT_DOUBLE_EQ(est.at("adjusted").at("lat_deg").get<double>(), ex.at("lat_deg").get<double>());
  EXPECT_NEAR(est.at("adjusted").at("lon_deg").get<double>(), wrapLongitudeDeg(ex.at("lon_deg").get<double>() + heading), 1e-9);
  ASSERT_GE(j.at("grasps").size(), 1u);
  EXPECT_GT(j.at("grasps")[0].at("epsilon").get<double>(), 0.0);
}

// Step 2 from a sensor's frame: a frame of the turned target, written as a camera would, gives
// the heading and the grasps; the hand starts from the frame's own direction.
TEST_F(PlanCli, StepTwoFromADepthFrame) {
  const std::string png = dir_ + "/frame_depth.png", cam = dir_ + "/frame_camera.json";
  ASSERT_EQ(runSemgrasp({"render", "--object", "ycb_025_mug", "--view", "30,60", "--yaw", "90", "--resolution", "64", "-o",
                         dir_ + "/frame_view.png", "--depth-raw", png, "--camera-out", cam}),
            0);
  const json j = plan("frame", {"--yaw", "90", "--depth", png, "--camera", cam});
  const json& est = j.at("estimate");
  EXPECT_LT(std::abs(std::remainder(est.at("heading_deg").get<double>() - 90.0, 360.0)), 15.0) << est.dump();
  EXPECT_NEAR(est.at("initial").at("lat_deg").get<double>(), 30.0, 5.0);  // the frame's view, not --initial's default
  EXPECT_NEAR(std::remainder(est.at("initial").at("lon_deg").get<double>() - 60.0, 360.0), 0.0, 5.0);
  EXPECT_GT(j.at("depth_frame").at("kept").get<int>(), 100);
  EXPECT_EQ(est.at("method").get<std::string>(), "gravity") << "one frame is one view";
  ASSERT_GE(j.at("grasps").size(), 1u);
  EXPECT_GT(j.at("grasps")[0].at("epsilon").get<double>(), 0.0);
  // A frame has no hand motions for extra views, and no initial direction to render from.
  EXPECT_TRUE(test::refused({"plan", "--map", map_, "--target", "ycb_025_mug", "--task", "pour-water", "--depth", png, "--camera", cam,
                             "--method", "orbit"},
                            cli::kExitInput, "extra views"));
  EXPECT_TRUE(test::refused({"plan", "--map", map_, "--target", "ycb_025_mug", "--task", "pour-water", "--depth", png, "--camera", cam,
                             "--initial", "30,45"},
                            cli::kExitUsage, "--initial"));
}

// Two `semgrasp plan` processes write one database file at the same time: both plans are kept
// whole (each is one transaction; the second writer waits for the first).
TEST_F(PlanCli, TwoPlanProcessesShareOneDatabase) {
  const std::string db = dir_ + "/shared.db";
  auto cmd = [&](int seed) {
    return std::string(SEMGRASP_BIN) + " plan --map " + map_ + " --target ycb_025_mug --task pour-water --iterations 300 --samples 60 --seed " +
           std::to_string(seed) + " --db " + db + " --json " + dir_ + "/proc" + std::to_string(seed) + ".json > /dev/null";
  };
  const std::string both = cmd(5) + " & a=$!; " + cmd(6) + "; b=$?; wait $a; exit $(( $? | b ))";
  ASSERT_EQ(std::system(both.c_str()), 0) << both;
  size_t planned = 0;
  for (int seed : {5, 6}) planned += json::parse(readFileBytes(dir_ + "/proc" + std::to_string(seed) + ".json")).at("grasps").size();
  ASSERT_GT(planned, 0u);
  const GraspDatabase d(db);
  const auto rows = d.find("ycb_025_mug", "pour-water");
  EXPECT_EQ(rows.size(), planned);
  std::set<int64_t> plans;
  for (const auto& r : rows) plans.insert(r.planId);
  EXPECT_EQ(plans.size(), 2u) << "one plan per process";
}

TEST_F(PlanCli, SameSeedSameGrasps) {
  const json a = plan("seed-a"), b = plan("seed-b");
  ASSERT_GE(a.at("grasps").size(), 1u) << "no grasps: nothing compared";
  ASSERT_EQ(a.at("grasps").size(), b.at("grasps").size());
  for (size_t i = 0; i < a.at("grasps").size(); ++i) {
    EXPECT_EQ(a.at("grasps")[i].at("joints"), b.at("grasps")[i].at("joints"));
    EXPECT_EQ(a.at("grasps")[i].at("epsilon"), b.at("grasps")[i].at("epsilon"));
    EXPECT_EQ(a.at("grasps")[i].at("pose"), b.at("grasps")[i].at("pose"));
  }
  EXPECT_EQ(a.at("stats"), b.at("stats"));
}

// The paper's target is a bare scan: a mesh file with no object.json takes the map's class, and
// its task fit is reported as not checkable (it has no parts), never as failed or as an error.
TEST_F(PlanCli, PlansOnABareScanWithTheMapsClass) {
  const std::string out = dir_ + "/bare.json";
  ASSERT_EQ(runSemgrasp({"plan", "--map", map_, "--target", test::modelsDir() + "/objects/mug_wide/mug_wide.obj", "--task",
                         "pour-water", "--iterations", "300", "--samples", "60", "--json", out}),
            0);
  const json j = json::parse(readFileBytes(out));
  EXPECT_FALSE(j.at("checkable").get<bool>());
  EXPECT_EQ(j.at("part_prior").at("mode"), "source");  // the source's parts still guide the search
  ASSERT_GE(j.at("grasps").size(), 1u);
  for (const auto& g : j.at("grasps")) {
    EXPECT_FALSE(g.at("constraint_ok").get<bool>());
    EXPECT_NE(g.at("constraint").get<std::string>().find("no part regions"), std::string::npos) << g.at("constraint");
  }
}

// The default mode carries the source's parts over and never reads the target's labels: a
// labelled object folder and its bare mesh file give the same grasps.
TEST_F(PlanCli, DefaultModeIgnoresTheTargetsLabels) {
  namespace fs = std::filesystem;
  const fs::path from = fs::path(test::modelsDir()) / "objects" / "mug_wide";  // its mesh is already canonical
  const fs::path labelled = fs::path(dir_) / "labelled" / "mug_wide", bare = fs::path(dir_) / "bare";
  fs::create_directories(labelled);
  fs::create_directories(bare);
  for (const char* f : {"object.json", "mug_wide.obj"}) fs::copy_file(from / f, labelled / f, fs::copy_options::overwrite_existing);
  fs::copy_file(from / "mug_wide.obj", bare / "mug_wide.obj", fs::copy_options::overwrite_existing);
  auto planOn = [&](const fs::path& target, const std::string& name) {
    const std::string out = dir_ + "/" + name + ".json";
    EXPECT_EQ(runSemgrasp({"plan", "--map", map_, "--target", target.string(), "--task", "pour-water", "--iterations", "300",
                           "--samples", "60", "--seed", "3", "--json", out}),
              0);
    return json::parse(readFileBytes(out));
  };
  const json a = planOn(labelled, "labelled"), b = planOn(bare / "mug_wide.obj", "bare");
  EXPECT_TRUE(a.at("checkable").get<bool>()) << "the folder's parts serve the independent check";
  EXPECT_FALSE(b.at("checkable").get<bool>());
  EXPECT_EQ(a.at("part_prior").at("mode"), "source");
  EXPECT_EQ(b.at("part_prior").at("mode"), "source");
  ASSERT_GE(a.at("grasps").size(), 1u);
  ASSERT_EQ(a.at("grasps").size(), b.at("grasps").size());
  // Numbers, arrays of them and objects of them (joints by name, the wrist's position and
  // quaternion), equal to 1e-9.
  std::function<void(const json&, const json&, const std::string&)> near = [&](const json& x, const json& y, const std::string& what) {
    if (x.is_number()) {
      ASSERT_TRUE(y.is_number()) << what;
      EXPECT_NEAR(x.get<double>(), y.get<double>(), 1e-9) << what;
      return;
    }
    ASSERT_EQ(x.size(), y.size()) << what;
    if (x.is_array())
      for (size_t k = 0; k < x.size(); ++k) near(x[k], y[k], what + "[" + std::to_string(k) + "]");
    else
      for (const auto& [key, v] : x.items()) {
        ASSERT_TRUE(y.contains(key)) << what << "." << key;
        near(v, y.at(key), what + "." + key);
      }
  };
  for (size_t i = 0; i < a.at("grasps").size(); ++i) {
    const json &ga = a.at("grasps")[i], &gb = b.at("grasps")[i];
    const std::string at = "grasp " + std::to_string(i + 1);
    ASSERT_FALSE(ga.at("joints").empty()) << at;
    near(ga.at("joints"), gb.at("joints"), at + " joints");
    near(ga.at("wrist"), gb.at("wrist"), at + " wrist");
    near(ga.at("epsilon"), gb.at("epsilon"), at + " epsilon");
  }
}

// --target-parts: a person who labelled the target lets the planner read its own parts.
TEST_F(PlanCli, TargetPartsAreUsedOnRequest) {
  const json j = plan("target-parts", {"--target-parts"});
  EXPECT_EQ(j.at("part_prior").at("mode"), "target");
  const json s = plan("source-parts");
  EXPECT_EQ(s.at("part_prior").at("mode"), "source");
  // A bare mesh has no parts to read.
  EXPECT_TRUE(test::refused({"plan", "--map", map_, "--target", test::modelsDir() + "/objects/mug_wide/mug_wide.obj", "--task",
                             "pour-water", "--target-parts"},
                            cli::kExitInput, "--target-parts: mug_wide has no part regions"));
}

TEST_F(PlanCli, RefusesWhatItCannotPlan) {
  using test::refused;
  EXPECT_TRUE(refused({"plan", "--map", map_, "--target", "mujoco_mug", "--task", "answer-call"}, cli::kExitInput,
                      "holds no grasp labelled 'answer-call' (it holds: pour-water)"));
  EXPECT_TRUE(refused({"plan", "--map", map_, "--target", "phone_handset", "--task", "pour-water"}, cli::kExitInput,
                      "the map is of class 'mug' (ycb_025_mug) but phone_handset is a 'phone'"));
  EXPECT_TRUE(refused({"plan", "--map", empty_, "--target", "mujoco_mug", "--task", "pour-water"}, cli::kExitInput, "holds no grasp labelled"));
  EXPECT_TRUE(refused({"plan", "--map", dir_ + "/none.sgmap", "--target", "mujoco_mug", "--task", "pour-water"}, cli::kExitInput,
                      dir_ + "/none.sgmap: cannot open for reading"));
  EXPECT_TRUE(refused({"plan", "--map", map_, "--target", "mujoco_mug", "--task", "pour-water", "--target-parts", "--no-parts"},
                      cli::kExitUsage, "give at most one of --registered-parts, --target-parts and --no-parts"));
  EXPECT_TRUE(refused({"plan", "--map", map_, "--target", "mujoco_mug"}, cli::kExitUsage, "missing required option --task"));
}

// A database that cannot take the grasps is refused before the plan is computed, not after it.
TEST_F(PlanCli, ADatabaseThatCannotStoreIsRefusedBeforePlanning) {
  const std::string db = dir_ + "/no/such/folder/plans.db";
  ::testing::internal::CaptureStdout();
  const test::CliRun r = test::runCli({"plan", "--map", map_, "--target", "mujoco_mug", "--task", "pour-water", "--db", db});
  const std::string printed = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(r.code, cli::kExitInput);
  EXPECT_NE(r.err.find(db + ": cannot open the grasp database"), std::string::npos) << r.err;
  EXPECT_EQ(printed, "") << "the plan ran first";
}

}  // namespace semgrasp
