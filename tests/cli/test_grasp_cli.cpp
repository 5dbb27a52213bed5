// `semgrasp grasp`: the documented keys, repeatability, an unstable grasp with its reason, and
// bad input refused with the right exit code.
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

json graspJson(const std::vector<std::string>& args, const std::string& name) {
  const std::string out = test::tempDir("grasp-cli-" + name) + "/g.json";
  std::vector<std::string> a = args;
  a.insert(a.end(), {"--json", out});
  EXPECT_EQ(runSemgrasp(a), 0);
  return json::parse(readFileBytes(out));
}

const std::vector<std::string> kMugGrasp = {"grasp", "--object", "ycb_025_mug", "--approach", "20,180", "--roll", "90"};

}  // namespace

TEST(GraspCli, StableMugGraspHasTheDocumentedKeys) {
  const json j = graspJson(kMugGrasp, "keys");
  EXPECT_GT(j.at("epsilon").get<double>(), 0.0);
  EXPECT_GT(j.at("volume").get<double>(), 0.0);
  EXPECT_TRUE(j.at("force_closure").get<bool>());
  ASSERT_EQ(j.at("joints").size(), 7u);
  for (const char* name : {"bh_j11_joint", "bh_j12_joint", "bh_j13_joint", "bh_j22_joint", "bh_j23_joint", "bh_j32_joint",
                           "bh_j33_joint"})
    EXPECT_TRUE(j.at("joints").contains(name)) << name;
  ASSERT_GE(j.at("contacts").size(), 3u);
  for (const auto& c : j.at("contacts")) {
    EXPECT_EQ(c.at("position").size(), 3u);
    EXPECT_EQ(c.at("normal").size(), 3u);
    EXPECT_FALSE(c.at("link").get<std::string>().empty());
  }
  ASSERT_EQ(j.at("tactile").size(), 96u);
  double total = 0;
  for (const auto& f : j.at("tactile")) total += f.get<double>();
  EXPECT_GT(total, 0.0);
  EXPECT_GT(j.at("seconds").get<double>(), 0.0);
}

TEST(GraspCli, SameCommandSameGrasp) {
  const json a = graspJson(kMugGrasp, "rep-a"), b = graspJson(kMugGrasp, "rep-b");
  EXPECT_EQ(a.at("joints"), b.at("joints"));
  EXPECT_EQ(a.at("tactile"), b.at("tactile"));
  EXPECT_EQ(a.at("contacts"), b.at("contacts"));
  EXPECT_EQ(a.at("epsilon"), b.at("epsilon"));
}

TEST(GraspCli, UnstableGraspSaysWhy) {
  const json j = graspJson({"grasp", "--object", "phone_handset", "--approach", "60,0", "--roll", "90"}, "unstable");
  EXPECT_EQ(j.at("epsilon").get<double>(), 0.0);
  EXPECT_FALSE(j.at("reason").get<std::string>().empty());
}

TEST(GraspCli, PoseAndJointsAreAcceptedAndReproduceTheGrasp) {
  const json g = graspJson(kMugGrasp, "pose-src");
  const auto& p = g.at("wrist").at("position");
  const auto& q = g.at("wrist").at("quaternion_wxyz");
  std::string pose;
  for (const auto& v : {p[0], p[1], p[2], q[0], q[1], q[2], q[3]}) pose += (pose.empty() ? "" : ",") + v.dump();
  // From the final joints the hand is already closed: every finger touches at once.
  std::string joints;
  for (const auto& name : g.at("joint_order")) joints += (joints.empty() ? "" : ",") + g.at("joints").at(name.get<std::string>()).dump();
  const json again = graspJson({"grasp", "--object", "ycb_025_mug", "--pose", pose, "--joints", joints}, "pose");
  EXPECT_NEAR(again.at("epsilon").get<double>(), g.at("epsilon").get<double>(), 1e-6);
}

TEST(GraspCli, BadInputIsRefused) {
  using test::refused;
  EXPECT_TRUE(refused({"grasp", "--object", "no_such_object", "--approach", "20,180"}, cli::kExitInput,
                      "no_such_object: no such file, and no bundled object of that name"));
  EXPECT_TRUE(refused({"grasp", "--object", "ycb_025_mug", "--pose", "0,0,nan,1,0,0,0"}, cli::kExitInput, "--pose holds a value that is not finite"));
  EXPECT_TRUE(refused({"grasp", "--object", "ycb_025_mug", "--pose", "0,0,0.3,2,0,0,0"}, cli::kExitInput, "--pose quaternion is not unit length"));
  EXPECT_TRUE(refused({"grasp", "--object", "ycb_025_mug", "--approach", "20,180", "--joints", "0,0,3,0,0,0,0"}, cli::kExitInput,
                      "= 3 rad is outside its limits"));
  EXPECT_TRUE(refused({"grasp", "--object", "ycb_025_mug", "--approach", "20,180", "--spread", "5"}, cli::kExitInput, "--spread 5 rad is outside"));
  EXPECT_TRUE(refused({"grasp", "--object", "ycb_025_mug", "--approach", "20,180", "--pose", "0,0,0,1,0,0,0"}, cli::kExitUsage,
                      "give exactly one of --approach LAT,LON and --pose"));
  EXPECT_TRUE(refused({"grasp", "--object", "ycb_025_mug"}, cli::kExitUsage, "give exactly one of --approach"));
  EXPECT_TRUE(refused({"grasp", "--object", "ycb_025_mug", "--approach", "20,180", "--distance", "-1"}, cli::kExitInput,
                      "--distance must be a positive number"));
  EXPECT_TRUE(refused({"grasp", "--object", "ycb_025_mug", "--approach", "20,x"}, cli::kExitUsage, "expects a number"));
  EXPECT_TRUE(refused({"grasp", "--obejct", "ycb_025_mug"}, cli::kExitUsage, "unknown option --obejct"));
}

}  // namespace semgrasp

namespace semgrasp {

// A power grasp on the door handle's lever closes with 24 contacts (192 wrenches). Under merging,
// qhull stops on a dupridge topology error (QH6271) for that set; the volume must still come out.
TEST(GraspCli, DenseContactSetsStillGetAVolume) {
  const json j = graspJson({"grasp", "--object", "gazebo_door_handle", "--approach", "0,270", "--roll", "180", "--aim",
                            "0.03,0,0.09", "--flex", "1.3"},
                           "dense");
  EXPECT_GE(j.at("contacts").size(), 20u);
  EXPECT_GT(j.at("epsilon").get<double>(), 0.0);
  EXPECT_GT(j.at("volume").get<double>(), 0.0) << j.at("reason");
  EXPECT_EQ(j.at("reason"), "");
}

}  // namespace semgrasp
