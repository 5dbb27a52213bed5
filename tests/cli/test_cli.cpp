// The `semgrasp` commands, run in-process as a user would run them: exit codes, files written,
// and the JSON keys scripts rely on.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "core/mesh/object_model.h"
#include "core/common/atomic_file.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
using cli::runSemgrasp;
using nlohmann::json;

json readJson(const std::string& path) { return json::parse(readFileBytes(path)); }

// A coarse sphere keeps these tests fast; the method is the same at any step.
const std::vector<std::string> kCoarse = {"--step-deg", "10", "--resolution", "64", "--threads", "2"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

class Cli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::tempDir("cli");
    map_ = dir_ + "/mug.sgmap";
    ASSERT_EQ(runSemgrasp(with({"build-map", "ycb_025_mug", "-o", map_, "--json", dir_ + "/build.json"}, kCoarse)), 0);
  }
  static std::string dir_, map_;
};
std::string Cli::dir_, Cli::map_;

TEST_F(Cli, BuildMapWritesTheMapAndItsSummary) {
  ASSERT_TRUE(std::filesystem::exists(map_));
  const json j = readJson(dir_ + "/build.json");
  EXPECT_EQ(j.at("views").get<int>(), 9 * 36);  // lat 0..80, lon 0..350 at 10 deg
  EXPECT_GT(j.at("seconds").get<double>(), 0.0);
  EXPECT_EQ(j.at("resolution").get<int>(), 64);
  EXPECT_EQ(j.at("renderer").get<std::string>(), "embree");
  EXPECT_EQ(j.at("metadata").at("object").at("name").get<std::string>(), "ycb_025_mug");
}

TEST_F(Cli, EstimateReportsEstimateTruthAndError) {
  const std::string out = dir_ + "/est.json";
  ASSERT_EQ(runSemgrasp({"estimate", "--map", map_, "--target", "ycb_025_mug", "--view", "30,120", "--k", "1", "--json", out}), 0);
  const json j = readJson(out);
  // The source seen from one of its own sampled directions is recognised exactly (k = 1: on this
  // coarse 10-degree map the paper's vote among neighbours may settle on the next entry).
  EXPECT_DOUBLE_EQ(j.at("estimate").at("lat_deg").get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(j.at("estimate").at("lon_deg").get<double>(), 120.0);
  EXPECT_NEAR(j.at("error_deg").get<double>(), 0.0, 1e-9);
  EXPECT_EQ(j.at("neighbours").size(), 1u);
  EXPECT_NEAR(j.at("neighbours")[0].at("chi2").get<double>(), 0.0, 1e-6);
}

TEST_F(Cli, EvalApproachWritesTheKeysScriptsUse) {
  const std::string out = dir_ + "/eval.json", plot = dir_ + "/hist.png";
  ASSERT_EQ(runSemgrasp({"eval-approach", "--map", map_, "--target", "mujoco_mug", "--yaw", "90", "--method", "multiview+gravity",
                         "--extra-views", "lon:-30,30", "--json", out, "--plot", plot}),
            0);
  const json j = readJson(out);
  for (const char* key : {"target", "map", "trials", "within_10_deg", "within_20_deg", "histogram", "ms_per_query"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j.at("target").get<std::string>(), "mujoco_mug");
  EXPECT_EQ(j.at("trials").get<int>(), 9 * 36);
  const double w10 = j.at("within_10_deg").get<double>(), w20 = j.at("within_20_deg").get<double>();
  EXPECT_GE(w10, 0.0);
  EXPECT_LE(w10, w20);
  EXPECT_LE(w20, 1.0);
  int sum = 0;
  for (const auto& h : j.at("histogram")) sum += h.get<int>();
  EXPECT_EQ(sum, 9 * 36);
  const std::string png = readFileBytes(plot);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // A mug has no turn symmetry (its handle): the figures up to it are the plain ones.
  EXPECT_EQ(j.at("symmetry_order").get<int>(), 1);
  EXPECT_DOUBLE_EQ(j.at("up_to_symmetry").at("within_10_deg").get<double>(), w10);
  EXPECT_DOUBLE_EQ(j.at("up_to_symmetry").at("within_20_deg").get<double>(), w20);
}

TEST_F(Cli, EvalApproachJudgesASymmetricTargetUpToItsHalfTurn) {
  // A bar on two posts seen from lon and lon + 180 looks the same: on its own map, with one
  // neighbour, every estimate is an exact view of it, but half of them are the turned twin.
  const std::string map = dir_ + "/bar.sgmap", out = dir_ + "/bar_eval.json";
  ASSERT_EQ(runSemgrasp(with({"build-map", "handle_bar", "-o", map}, kCoarse)), 0);
  ASSERT_EQ(runSemgrasp({"eval-approach", "--map", map, "--target", "handle_bar", "--k", "1", "--json", out, "--per-trial", "yes"}), 0);
  const json j = readJson(out);
  EXPECT_EQ(j.at("symmetry_order").get<int>(), 2);
  EXPECT_DOUBLE_EQ(j.at("up_to_symmetry").at("within_10_deg").get<double>(), 1.0);
  EXPECT_LT(j.at("within_10_deg").get<double>(), 0.9);
  int twins = 0;
  for (const auto& t : j.at("per_trial")) {
    const double plain = t.at("error_deg").get<double>(), sym = t.at("error_up_to_symmetry_deg").get<double>();
    EXPECT_LE(sym, plain + 1e-9);
    twins += plain > 150.0 && sym < 1e-6;
  }
  EXPECT_GT(twins, 0);
}

TEST_F(Cli, BadInputFailsWithAClearMessageAndNonZeroExit) {
  using test::refused;
  EXPECT_TRUE(refused({"estimate", "--map", dir_ + "/missing.sgmap", "--target", "mujoco_mug", "--view", "1,2"}, cli::kExitInput,
                      dir_ + "/missing.sgmap: cannot open for reading"));
  EXPECT_TRUE(refused({"build-map", "ycb_025_mug", "-o", dir_ + "/x.sgmap", "--bogus", "1"}, cli::kExitUsage, "unknown option --bogus"));
  EXPECT_TRUE(refused({"build-map", "no_such_object", "-o", dir_ + "/x.sgmap"}, cli::kExitInput, "no bundled object of that name"));
  EXPECT_TRUE(refused({"build-map", "ycb_025_mug", "mujoco_mug", "-o", dir_ + "/x.sgmap"}, cli::kExitUsage,
                      "build-map takes exactly one OBJECT"));
  EXPECT_TRUE(refused({"eval-approach", "--map", map_, "--target", "mujoco_mug", "--method", "magic"}, cli::kExitInput,
                      "unknown approach method \"magic\""));
  EXPECT_TRUE(refused({"no-such-command"}, cli::kExitUsage, "unknown command \"no-such-command\""));
  // The exit statuses are documented where a user looks.
  const test::CliRun help = test::runCli({"help"});
  for (const char* s : {"exit status", "2    usage error", "3    input error", "130  cancelled"})
    EXPECT_NE(help.out.find(s), std::string::npos) << s;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/x.sgmap")) << "a failed command leaves no file";
}

TEST_F(Cli, DemoBuildsCachesAndReportsEveryTarget) {
  const std::string cache = dir_ + "/cache", out = dir_ + "/demo.json";
  ASSERT_EQ(runSemgrasp(with({"demo", "--stages", "approach", "--out", dir_ + "/report_a", "--cache", cache, "--trials", "20",
                              "--methods", "paper", "--json", out},
                             kCoarse)),
            0);
  const json j = readJson(out);
  // Every bundled target of every class, once per method.
  int targets = 0;
  for (const auto& name : listObjects(test::modelsDir())) targets += loadObject(name, test::modelsDir()).info.role == "target";
  EXPECT_EQ(static_cast<int>(j.at("rows").size()), targets);
  size_t maps = 0;
  for (const auto& e : std::filesystem::directory_iterator(cache)) maps += e.path().extension() == ".sgmap";
  EXPECT_EQ(maps, 4u) << "one cached map per source object";
  // A second run reuses the cache: the maps are not rewritten.
  const auto before = std::filesystem::last_write_time(std::filesystem::directory_iterator(cache)->path());
  ASSERT_EQ(runSemgrasp(with({"demo", "--stages", "approach", "--out", dir_ + "/report_b", "--cache", cache, "--trials", "5",
                              "--methods", "paper"},
                             kCoarse)),
            0);
  EXPECT_EQ(std::filesystem::last_write_time(std::filesystem::directory_iterator(cache)->path()), before);
  EXPECT_TRUE(std::filesystem::exists(dir_ + "/report_b/report.md"));
  EXPECT_TRUE(test::refused({"demo", "--stages", "approach,dance"}, cli::kExitInput, "unknown stage 'dance'"));
}

// The whole pipeline: exemplars authored from each source's exemplars.txt, every task planned on
// every target, and a report with pictures of the grasps it lists.
TEST_F(Cli, DemoPlansEveryTaskAndReportsWithPictures) {
  const std::string report = dir_ + "/report_plan";
  ASSERT_EQ(runSemgrasp(with({"demo", "--stages", "plan", "--out", report, "--cache", dir_ + "/cache", "--yaws", "0",
                              "--iterations", "800", "--samples", "400"},
                             kCoarse)),
            0);
  const json j = readJson(report + "/report.json");
  size_t recipes = 0, rows = 0;
  for (const auto& name : listObjects(test::modelsDir())) {
    const ObjectModel o = loadObject(name, test::modelsDir());
    if (o.info.role == "target") rows += o.info.objectClass == "handle" ? 2 : 1;  // one row per task at one yaw
    std::ifstream in(test::modelsDir() + "/objects/" + name + "/exemplars.txt");
    for (std::string line; std::getline(in, line);) recipes += !line.empty() && line[0] != '#';
  }
  ASSERT_EQ(j.at("exemplars").size(), recipes);
  for (const auto& e : j.at("exemplars")) {
    EXPECT_TRUE(e.at("ok").get<bool>()) << e.dump();
    EXPECT_GT(e.at("epsilon").get<double>(), 0.0);
    EXPECT_TRUE(std::filesystem::exists(report + "/" + e.at("image").get<std::string>()));
  }
  ASSERT_EQ(j.at("plan").size(), rows);
  int pictured = 0;
  for (const auto& r : j.at("plan"))
    for (const auto& g : r.at("grasps")) {
      ASSERT_TRUE(g.contains("image"));
      EXPECT_TRUE(std::filesystem::exists(report + "/" + g.at("image").get<std::string>()));
      ++pictured;
    }
  EXPECT_GT(pictured, 0) << "some grasp was planned";
  const std::string md = readFileBytes(report + "/report.md");
  EXPECT_NE(md.find("| mujoco_mug | pour-water | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("<img src=\"images/"), std::string::npos);
}

}  // namespace
}  // namespace semgrasp
