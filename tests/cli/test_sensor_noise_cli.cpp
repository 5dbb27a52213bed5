// The sensor model on the command line: eval-approach --noise is seeded (the same seed, the same
// trials), names its model, and is really applied (a sensor that loses half its pixels costs
// accuracy that the clean views have); estimate refuses it on a real frame, which has its own.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "core/common/atomic_file.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

using json = nlohmann::json;

TEST(SensorNoiseCli, EvalApproachIsSeededNamedAndApplied) {
  const std::string dir = test::tempDir("sensor-noise-cli"), map = dir + "/mug.sgmap";
  ASSERT_EQ(cli::runSemgrasp({"build-map", "ycb_025_mug", "-o", map, "--step-deg", "10", "--resolution", "64"}), 0);
  auto eval = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> a{"eval-approach", "--map", map, "--target", "mujoco_mug", "--trials", "72", "--method", "orbit", "--json", dir + "/" + name,
                               "--per-trial", "yes"};
    a.insert(a.end(), extra.begin(), extra.end());
    EXPECT_EQ(cli::runSemgrasp(a), 0) << name;
    return json::parse(readFileBytes(dir + "/" + name));
  };
  const json clean = eval("clean.json", {});
  const json a = eval("a.json", {"--noise", "kinect"}), b = eval("b.json", {"--noise", "kinect"});
  EXPECT_EQ(a.at("per_trial"), b.at("per_trial")) << "the same seed, the same faults";
  EXPECT_NE(a.at("method").get<std::string>().find("sensor noise kinect"), std::string::npos);
  EXPECT_EQ(clean.at("method").get<std::string>().find("noise"), std::string::npos);
  const json harsh = eval("harsh.json", {"--noise", "kinect", "--noise-holes", "0.6", "--noise-edge", "2", "--noise-distance", "3"});
  EXPECT_GT(clean.at("within_20_deg").get<double>(), 0.9);
  EXPECT_LT(harsh.at("within_20_deg").get<double>(), clean.at("within_20_deg").get<double>() - 0.1);
  const json other = eval("other.json", {"--noise", "kinect", "--noise-holes", "0.6", "--noise-edge", "2", "--noise-distance", "3",
                                         "--noise-seed", "9"});
  EXPECT_NE(other.at("per_trial"), harsh.at("per_trial")) << "another seed, other faults";
}

// eval-approach --sensor-distance: the views come from a far sensor, read as frames; the JSON says
// so, the trials differ from the map's camera's, the noise is seeded, and a sensor that would
// stand inside the object or a negative distance is refused.
TEST(SensorNoiseCli, EvalApproachFromAFarSensor) {
  const std::string dir = test::tempDir("far-sensor-cli"), map = dir + "/mug.sgmap";
  ASSERT_EQ(cli::runSemgrasp({"build-map", "ycb_025_mug", "-o", map, "--step-deg", "10", "--resolution", "64"}), 0);
  auto eval = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> a{"eval-approach", "--map", map, "--target", "mujoco_mug", "--trials", "72", "--method", "three-views",
                               "--json", dir + "/" + name, "--per-trial", "yes"};
    a.insert(a.end(), extra.begin(), extra.end());
    EXPECT_EQ(cli::runSemgrasp(a), 0) << name;
    return json::parse(readFileBytes(dir + "/" + name));
  };
  const json near = eval("near.json", {});
  const json far = eval("far.json", {"--sensor-distance", "1.0"});
  EXPECT_DOUBLE_EQ(near.at("sensor_distance_m").get<double>(), 0.0);
  EXPECT_FALSE(near.contains("sensor_px_per_rad"));
  EXPECT_DOUBLE_EQ(far.at("sensor_distance_m").get<double>(), 1.0);
  EXPECT_NEAR(far.at("sensor_px_per_rad").get<double>(), 589.37, 0.01);  // a Kinect v1: 320 / tan(28.5 deg)
  EXPECT_NE(far.at("per_trial"), near.at("per_trial")) << "a far sensor's views are not the map camera's";
  EXPECT_GT(far.at("up_to_symmetry").at("within_20_deg").get<double>(), 0.8);  // still an estimate, not noise
  const json a = eval("a.json", {"--sensor-distance", "1.5", "--noise", "kinect"});
  const json b = eval("b.json", {"--sensor-distance", "1.5", "--noise", "kinect"});
  EXPECT_EQ(a.at("per_trial"), b.at("per_trial")) << "the same seed, the same faults";
  EXPECT_NE(a.at("method").get<std::string>().find("at 1.5 m"), std::string::npos) << "the noise is read at the sensor's distance";
  EXPECT_TRUE(test::refused({"eval-approach", "--map", map, "--target", "mujoco_mug", "--sensor-distance", "-1"}, cli::kExitInput,
                            "--sensor-distance must be 0"));
  EXPECT_TRUE(test::refused({"eval-approach", "--map", map, "--target", "mujoco_mug", "--sensor-distance", "0.01"}, cli::kExitInput,
                            "would stand inside the object's box"));
}

TEST(SensorNoiseCli, RefusesBadSettingsAndARealFrame) {
  EXPECT_TRUE(test::refused({"render", "--object", "ycb_025_mug", "--view", "30,40", "--output", "/tmp/x.png", "--noise", "loud"},
                            cli::kExitInput, "--noise must be none or kinect, not 'loud'"));
  EXPECT_TRUE(test::refused({"render", "--object", "ycb_025_mug", "--view", "30,40", "--output", "/tmp/x.png", "--noise", "kinect",
                             "--noise-holes", "1.5"},
                            cli::kExitInput, "hole fraction must be in [0, 1)"));
  EXPECT_TRUE(test::refused({"estimate", "--map", "none.sgmap", "--depth", "f.png", "--camera", "c.json", "--noise", "kinect"},
                            cli::kExitUsage, "a sensor's frame brings its own"));
}

}  // namespace
}  // namespace semgrasp
