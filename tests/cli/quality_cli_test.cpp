// `semgrasp quality`: the JSON it writes agrees with the library, millimetre input gives the same
// answer, and bad input files fail with exit 1 and a message naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "core/common/atomic_file.h"
#include "core/quality/grasp_quality.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
using cli::runSemgrasp;
using nlohmann::json;

const std::string kMug = test::dataDir() + "/quality/mug_10_contacts.json";

json readJson(const std::string& path) { return json::parse(readFileBytes(path)); }

TEST(QualityCli, WritesTheKeysAndAgreesWithTheLibrary) {
  const std::string dir = test::tempDir("quality-cli"), out = dir + "/q.json";
  ASSERT_EQ(runSemgrasp({"quality", "--contacts", kMug, "--json", out}), 0);
  const json j = readJson(out);
  for (const char* key : {"epsilon", "volume", "force_closure", "reason", "wrenches", "seconds", "friction_edges"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  // The same contacts through the library directly.
  const json in = readJson(kMug);
  std::vector<WrenchContact> contacts;
  for (const auto& c : in.at("contacts")) {
    const auto p = c.at("position").get<std::vector<double>>(), n = c.at("normal").get<std::vector<double>>();
    contacts.push_back({{p[0], p[1], p[2]}, {n[0], n[1], n[2]}, c.at("friction").get<double>()});
  }
  const GraspQuality q = evaluateGraspQuality(contacts, Eigen::Vector3d::Zero(), 0.0834);
  ASSERT_TRUE(q.forceClosure) << q.reason;
  EXPECT_EQ(j.at("epsilon").get<double>(), q.epsilon);  // same computation, bit for bit
  EXPECT_EQ(j.at("volume").get<double>(), q.volume);
  EXPECT_TRUE(j.at("force_closure").get<bool>());
  EXPECT_EQ(j.at("reason").get<std::string>(), "");
  EXPECT_EQ(j.at("wrenches").get<int>(), 80);
  EXPECT_GT(j.at("seconds").get<double>(), 0.0);
}

TEST(QualityCli, MillimetresGiveTheSameEpsilon) {
  json in = readJson(kMug);
  in["units"] = "mm";
  in["max_radius"] = 83.4;
  for (auto& c : in["contacts"])
    for (auto& x : c["position"]) x = x.get<double>() * 1000;
  const std::string dir = test::tempDir("quality-cli-mm"), file = dir + "/mm.json", out = dir + "/q.json", ref = dir + "/r.json";
  writeFileAtomically(file, in.dump());
  ASSERT_EQ(runSemgrasp({"quality", "--contacts", file, "--json", out, "--no-volume"}), 0);
  ASSERT_EQ(runSemgrasp({"quality", "--contacts", kMug, "--json", ref, "--no-volume"}), 0);
  // Only the rounding of x * 1000 * 1e-3 differs: epsilon is scale-free.
  EXPECT_NEAR(readJson(out).at("epsilon").get<double>(), readJson(ref).at("epsilon").get<double>(), 1e-12);
  EXPECT_EQ(readJson(out).at("volume").get<double>(), 0.0);
}

TEST(QualityCli, DegenerateGraspIsAResultNotAnError) {
  const std::string dir = test::tempDir("quality-cli-deg"), file = dir + "/two.json", out = dir + "/q.json";
  writeFileAtomically(file, R"({"units": "m", "center_of_mass": [0, 0, 0], "max_radius": 0.05,
    "contacts": [{"position": [0.04, 0, 0], "normal": [-1, 0, 0]}, {"position": [-0.04, 0, 0], "normal": [1, 0, 0]}]})");
  ASSERT_EQ(runSemgrasp({"quality", "--contacts", file, "--json", out}), 0);
  const json j = readJson(out);
  EXPECT_EQ(j.at("epsilon").get<double>(), 0.0);
  EXPECT_FALSE(j.at("force_closure").get<bool>());
  EXPECT_EQ(j.at("reason").get<std::string>(), "wrenches span only 5 of 6 dimensions");
}

TEST(QualityCli, BadFilesAreInputErrorsThatNameTheFile) {
  const std::string dir = test::tempDir("quality-cli-bad");
  auto failsWith = [&](const std::string& name, const std::string& text, const std::string& message) {
    const std::string file = dir + "/" + name;
    if (!text.empty()) writeFileAtomically(file, text);
    const test::CliRun r = test::runCli({"quality", "--contacts", file, "--json", dir + "/out.json"});
    EXPECT_EQ(r.code, cli::kExitInput) << name;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  };
  const std::string head = R"({"units": "m", "center_of_mass": [0, 0, 0], "max_radius": 0.05, "contacts": )";
  failsWith("missing.json", "", "cannot open");
  failsWith("bad.json", "{\"units\": ", "not valid JSON");
  failsWith("nan.json", head + R"([{"position": [NaN, 0, 0], "normal": [1, 0, 0]}]})", "not valid JSON");
  failsWith("nokey.json", R"({"units": "m", "max_radius": 0.05, "contacts": []})", "missing key \"center_of_mass\"");
  failsWith("nonormal.json", head + R"([{"position": [0, 0, 0]}]})", "missing key \"contacts[0].normal\"");
  failsWith("units.json", R"({"units": "inch", "center_of_mass": [0, 0, 0], "max_radius": 1, "contacts": []})",
            "\"units\" must be \"m\" or \"mm\"");
  failsWith("short.json", head + R"([{"position": [0, 0], "normal": [1, 0, 0]}]})", "contacts[0].position: expected an array of 3");
  failsWith("edges.json", R"({"units": "m", "center_of_mass": [0, 0, 0], "max_radius": 1, "friction_edges": 88, "contacts": []})",
            "friction_edges: expected a whole number from 3 to 32");
  failsWith("zero.json", head + R"([{"position": [0, 0, 0], "normal": [0, 0, 0]}]})", "normal has zero length");
  failsWith("radius.json", R"({"units": "m", "center_of_mass": [0, 0, 0], "max_radius": -1, "contacts": []})",
            "maxRadius must be finite and > 0");
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.json")) << "a failed command leaves no file";
  EXPECT_TRUE(test::refused({"quality"}, cli::kExitUsage, "missing required option --contacts"));
}

}  // namespace
}  // namespace semgrasp
