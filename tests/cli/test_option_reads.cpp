// Every command reads only options it declares: Args throws std::logic_error (exit 1, "read but
// not declared") for any other, so running each command through its option-reading code catches
// an option the code uses and the table (and so the usage) lacks. The other CLI tests run most
// commands in depth; these are cheap runs of every command, including those they do not cover
// (bench, db, eval-plan, objects, render), each going as far as it can without a display.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "app/cli/commands.h"
#include "core/common/atomic_file.h"
#include "core/database/grasp_database.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

struct Invocation {
  cli::Argv argv;
  int code;  // the exit status expected: some runs stop on purpose at a late check
};

class OptionReads : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::tempDir("option_reads");
    ASSERT_EQ(cli::runSemgrasp({"build-map", "ycb_025_mug", "-o", dir_ + "/mug.sgmap", "--step-deg", "30", "--resolution", "32",
                                "--json", dir_ + "/build.json"}),
              0);
    std::filesystem::create_directories(dir_ + "/maps");
    std::filesystem::copy_file(dir_ + "/mug.sgmap", dir_ + "/maps/bare.sgmap");
    // A database with one grasp (id 1) for db show and export, whatever plan --db adds.
    DbGrasp g;
    g.object = "mujoco_mug";
    g.objectHash = "0123456789abcdef";
    g.label = "pour-water";
    g.grasp = nlohmann::json{{"format", "semgrasp-grasp"}, {"version", 1}, {"object", g.object},
                             {"wrist", {{"position", {0.1, 0.2, 0.3}}, {"quaternion_wxyz", {1, 0, 0, 0}}}},
                             {"joint_order", {"bh_j11_joint"}}, {"joints", {{"bh_j11_joint", 0.5}}}, {"approach_axis", {0, 0, -1}}}
                  .dump();
    g.source = "{}";
    g.params = "{}";
    GraspDatabase(dir_ + "/g.db").insertPlan({g});
  }
  static std::string dir_;
};
std::string OptionReads::dir_;

void expectReadsDeclared(const Invocation& r) {
  std::string line;
  for (const auto& a : r.argv) line += " " + a;
  const test::CliRun out = test::runCli(r.argv);
  EXPECT_EQ(out.err.find("declared"), std::string::npos) << "semgrasp" << line << ": " << out.err;
  EXPECT_EQ(out.code, r.code) << "semgrasp" << line << ": " << out.err;
}

TEST_F(OptionReads, EveryCommandReadsOnlyWhatItDeclares) {
  const std::string d = dir_, map = d + "/mug.sgmap";
  writeFileAtomically(d + "/contacts.json", R"({"units": "m", "center_of_mass": [0, 0, 0], "max_radius": 0.05,
    "contacts": [{"position": [0.04, 0, 0], "normal": [-1, 0, 0]}, {"position": [-0.04, 0, 0], "normal": [1, 0, 0]}]})");
  const std::vector<Invocation> runs = {
      {{"author", "--map", map, "--label", "pour-water", "--approach", "5,270", "--roll", "90", "--json", d + "/author.json"}, 0},
      {{"build-map", "ycb_025_mug", "-o", d + "/coarse.sgmap", "--step-deg", "45", "--lat-min", "0", "--lat-max", "45", "--lon-min", "0",
        "--lon-max", "315", "--resolution", "16", "--fov-x", "40", "--fov-y", "30", "--renderer", "embree", "--threads", "1", "--json",
        d + "/coarse.json"},
       0},
      {{"grasp", "--object", "ycb_025_mug", "--approach", "20,180", "--roll", "90", "--task", "pour-water", "--json", d + "/g.json"}, 0},
      {{"map", "show", map, "--json", d + "/show.json"}, 0},
      {{"map", "remove-grasp", map, "--entry", "0", "--index", "3"}, cli::kExitInput},
      {{"estimate", "--map", map, "--target", "ycb_025_mug", "--view", "30,120", "--depth-png", d + "/depth.png", "--json", d + "/e.json"}, 0},
      {{"eval-approach", "--map", map, "--target", "mujoco_mug", "--trials", "12", "--json", d + "/ea.json", "--per-trial", "yes",
        "--plot", d + "/ea.png", "--threads", "2"},
       0},
      {{"plan", "--map", map, "--target", "mujoco_mug", "--task", "pour-water", "--iterations", "100", "--samples", "40", "--db",
        d + "/g.db", "--json", d + "/plan.json"},
       0},
      {{"db", "list", d + "/g.db"}, 0},
      {{"db", "show", d + "/g.db", "--object", "mujoco_mug", "--label", "pour-water"}, 0},
      {{"db", "show", d + "/g.db", "--id", "1"}, 0},
      {{"db", "export", d + "/g.db", "--id", "1", "-o", d + "/moveit.json"}, 0},
      {{"render", "--object", "ycb_025_mug", "--view", "30,90", "-o", d + "/view.png", "--resolution", "32", "--feature-png",
        d + "/feature.png"},
       0},
      // Stops at --size, after everything but the drawing (which needs a GL context).
      {{"render", "--grasp", d + "/g.json", "-o", d + "/grasp.png", "--size", "big"}, cli::kExitUsage},
      {{"search", "--object", "mug_wide", "--task", "pour-water", "--lats", "15", "--lon-step", "180", "--rolls", "90", "--spreads",
        "0", "--flexes", "0", "--no-part-aims", "--keep", "1", "--json", d + "/search.json"},
       0},
      // A map without exemplars: every row says so, quickly.
      {{"eval-plan", "--maps", d + "/maps", "--yaws", "0", "--no-ceiling", "--ceiling-lats", "0", "--json", d + "/ep.json"}, 0},
      {{"objects", "ycb_025_mug", "--json", d + "/objects.json"}, 0},
      {{"quality", "--contacts", d + "/contacts.json", "--json", d + "/q.json", "--no-volume"}, 0},
      {{"make-objects", "--out", d + "/objects", "--only", "handle_bar"}, 0},
      {{"make-objects", "--trial", "--out", d + "/trial", "--only", "trial_knob"}, 0},
      {{"eval-parts", "--source", "gazebo_door_handle", d + "/objects/handle_bar", d + "/trial/trial_knob", "--yaws", "0,90", "--json",
        d + "/parts.json"},
       0},
      // Stop at their first checks (they are run in depth by test_cli).
      {{"bench", "--threads", "0"}, cli::kExitInput},
      {{"demo", "--stages", "approach,dance"}, cli::kExitInput},
  };
  std::set<std::string> covered;
  for (const Invocation& r : runs) {
    expectReadsDeclared(r);
    covered.insert(r.argv.front());
  }
  for (const auto& [name, info] : cli::commands()) EXPECT_TRUE(covered.count(name)) << "no run of " << name << " here";
}

}  // namespace
}  // namespace semgrasp
