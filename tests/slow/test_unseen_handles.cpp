// The planner on handles it has never seen: generated bars and levers with other dimensions than
// any bundled one, written as object folders, planned from the bundled lever's full map and its
// recipe exemplars with the defaults and the source's parts carried over (as Table 1 is). Both
// top grasps must be stable and fit the task by the target's own parts.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/exemplar_recipes.h"
#include "core/common/atomic_file.h"
#include "tools/shapes/handle_builder.h"
#include "tools/shapes/object_writer.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
using nlohmann::json;

class UnseenHandles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::tempDir("unseen-handles");
    map_ = dir_ + "/handle.sgmap";
    ASSERT_EQ(cli::runSemgrasp({"build-map", "gazebo_door_handle", "-o", map_}), 0);
    for (const auto& r : cli::loadExemplarRecipes(cli::exemplarRecipePath(test::modelsDir(), "gazebo_door_handle"))) {
      std::vector<std::string> a{"author", "--map", map_, "--label", r.label};
      a.insert(a.end(), r.options.begin(), r.options.end());
      ASSERT_EQ(cli::runSemgrasp(a), 0) << r.label;
    }
    shapes::BarHandleParams bar;  // longer, thicker and standing off further than handle_bar
    bar.barLength = 0.2;
    bar.postSpacing = 0.16;
    bar.barRadius = 0.011;
    bar.barHeight = 0.06;
    bar_ = shapes::writeGeneratedObject(shapes::buildBarHandle(bar, "unseen_bar", "target", "test object"), dir_);
    shapes::LeverHandleParams lever;  // a longer, higher arm than handle_lever's
    lever.armLength = 0.16;
    lever.armHeight = 0.07;
    lever_ = shapes::writeGeneratedObject(shapes::buildLeverHandle(lever, "unseen_lever", "target", "test object"), dir_);
    // The bundled lever at 0.9 times its size, its labelled parts scaled alike (an object folder).
    const ObjectModel bundled = loadObject("handle_lever", test::modelsDir());
    shapes::GeneratedObject small{"small_lever", "handle", "target", "test object", bundled.mesh, bundled.info.parts};
    small.mesh.scale(0.9);
    for (PartRegion& r : small.parts) r.box = Eigen::AlignedBox3d(0.9 * r.box.min(), 0.9 * r.box.max());
    small_ = shapes::writeGeneratedObject(small, dir_);
  }
  static json expectBothTopFit(const std::string& target, const std::string& task, const std::string& yaw) {
    const std::string out = dir_ + "/" + task + yaw + ".json";
    EXPECT_EQ(cli::runSemgrasp({"plan", "--map", map_, "--target", target, "--task", task, "--yaw", yaw, "--json", out}), 0);
    const json j = json::parse(readFileBytes(out));
    EXPECT_EQ(j.at("part_prior").at("mode"), "source");
    EXPECT_GE(j.at("grasps").size(), 2u) << target << " " << task;
    for (size_t i = 0; i < 2 && i < j.at("grasps").size(); ++i) {
      const json& g = j.at("grasps")[i];
      EXPECT_GT(g.at("epsilon").get<double>(), 0.0) << target << " " << task << " #" << i + 1;
      EXPECT_TRUE(g.at("constraint_ok").get<bool>()) << target << " " << task << " #" << i + 1 << ": " << g.at("constraint");
    }
    return j;
  }
  static std::string dir_, map_, bar_, lever_, small_;
};
std::string UnseenHandles::dir_, UnseenHandles::map_, UnseenHandles::bar_, UnseenHandles::lever_, UnseenHandles::small_;

}  // namespace

TEST_F(UnseenHandles, BarPullPush) { expectBothTopFit(bar_, "pull-push", "90"); }
TEST_F(UnseenHandles, BarPushSideways) { expectBothTopFit(bar_, "push-sideways", "200"); }
TEST_F(UnseenHandles, LeverPullPush) { expectBothTopFit(lever_, "pull-push", "0"); }
TEST_F(UnseenHandles, LeverPushSideways) { expectBothTopFit(lever_, "push-sideways", "90"); }

// The bundled lever at 0.9 times its size, turned 200 degrees: on 2026-12-18 none of its 3200
// samples was predicted to fit, since each round centred on the nearest misses of the last. The
// exemplar's own approach now stays a centre while nothing fits.
TEST_F(UnseenHandles, ASmallerLeverTurnedAwayIsPredictedToFit) {
  const json j = expectBothTopFit(small_, "pull-push", "200");
  EXPECT_GT(j.at("stats").at("predicted_fit").get<long>(), 8);
}

}  // namespace semgrasp
