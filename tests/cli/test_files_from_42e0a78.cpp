// The files of tests/data/v1/42e0a78/ (how each was made: tests/data/v1/README.md), written by the
// last build with two grasp formats, give the figures that build gave: `map show` of a map of
// "semgrasp-sg" records and `db export` of a database of "semgrasp-grasp" version 1 rows write
// what they wrote then; the records go into the hand by name; written again (map format 3,
// "semgrasp-grasp" version 2) they read back to the same records.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "core/common/atomic_file.h"
#include "core/grasp/grasp_record.h"
#include "core/map/map_io.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

using nlohmann::json;

std::string before(const std::string& name) { return test::dataDir() + "/v1/42e0a78/" + name; }

// What `map show MAP --json` says of each grasp.
json shownGrasps(const std::string& map, const std::string& dir) {
  const std::string out = dir + "/show.json";
  EXPECT_EQ(cli::runSemgrasp({"map", "show", map, "--json", out}), 0);
  return json::parse(readFileBytes(out)).at("grasps");
}

}  // namespace

TEST(FilesFrom42e0a78, MapShowGivesTheSameFiguresAsBefore) {
  const std::string dir = test::tempDir("42e0a78-show");
  const json then = json::parse(readFileBytes(before("mug_sg_show.json"))).at("grasps");
  ASSERT_EQ(then.size(), 2u);
  // Number for number: a double written by nlohmann reads back to the same double.
  EXPECT_EQ(shownGrasps(before("mug_sg.sgmap"), dir), then);
  // Saved again, the map is format 3 of version 2 records, and shows the same.
  const std::string again = dir + "/again.sgmap";
  saveMap(loadMap(before("mug_sg.sgmap")), again);
  uint32_t version = 0;
  std::memcpy(&version, readFileBytes(again).data() + 8, 4);
  EXPECT_EQ(version, kMapFormatVersion);
  EXPECT_EQ(shownGrasps(again, dir), then);
}

TEST(FilesFrom42e0a78, TheMapsRecordsGoIntoTheHandByName) {
  const AffordanceMap map = loadMap(before("mug_sg.sgmap"));
  const HandModel& hand = *test::barrett();
  size_t n = 0;
  for (size_t e = 0; e < map.size(); ++e)
    for (const GraspRecord& g : map.entries[e].grasps) {
      ++n;
      EXPECT_EQ(g.object, "ycb_025_mug") << "a semgrasp-sg record takes its map's object";
      EXPECT_EQ(g.objectHash, map.meta.objectHash);
      ASSERT_TRUE(g.placement);
      EXPECT_EQ(g.placement->direction.lonDeg, map.entries[e].direction.lonDeg);
      const GraspRecord in = inHandOrder(g, hand, "test");
      ASSERT_EQ(in.dofs.size(), hand.dofs().size());
      ASSERT_EQ(in.preDofs.size(), hand.dofs().size());
      ASSERT_EQ(in.tactile.size(), hand.tactileCells().size());
      ASSERT_FALSE(in.tactileContacts.empty());
      for (const TactileContact& t : in.tactileContacts) EXPECT_EQ(hand.tactilePads().at(static_cast<size_t>(t.pad)).name, t.padName);
      // The closed grasp's DOFs as stored are the DOFs of its joints, taken by name.
      const Eigen::VectorXd dofs = hand.dofsOf(recordState(g, hand, "test"));
      for (size_t d = 0; d < hand.dofs().size(); ++d) EXPECT_EQ(dofs[static_cast<Eigen::Index>(d)], in.dofs[d]) << d;
      // The approach axis a semgrasp-sg record did not store is the palm's +z of its wrist.
      const Eigen::Vector3d palmZ = (g.wrist.isometry() * hand.palmFrame()).linear().col(2);
      EXPECT_LT((g.approachAxis - palmZ).norm(), 1e-12);  // two products of rotations, a few ulps apart
      const GraspRecord back = readGraspRecord(writeGraspRecord(g), "back");
      EXPECT_EQ(writeGraspRecord(back), writeGraspRecord(g)) << "version 2 keeps every number as read";
    }
  EXPECT_EQ(n, 2u);
}

TEST(FilesFrom42e0a78, TheGraspFileReadsToItsJointsAndTactileContacts) {
  const std::string path = before("grasp.json");
  const json file = json::parse(readFileBytes(path));
  EXPECT_EQ(file.at("version"), 1);
  const GraspRecord r = readGraspRecord(readFileBytes(path), path);
  EXPECT_EQ(r.object, "ycb_025_mug");
  EXPECT_EQ(r.jointNames, file.at("joint_order").get<std::vector<std::string>>());
  for (size_t k = 0; k < r.jointNames.size(); ++k) EXPECT_EQ(r.joints[k], file.at("joints").at(r.jointNames[k]).get<double>());
  EXPECT_EQ(r.tactile, file.at("tactile").get<std::vector<double>>());
  ASSERT_EQ(r.tactileContacts.size(), file.at("tactile_contacts").size());
  for (size_t k = 0; k < r.tactileContacts.size(); ++k) {
    const json& t = file.at("tactile_contacts")[k];
    EXPECT_EQ(r.tactileContacts[k].padName, t.at("pad"));
    EXPECT_EQ(r.tactileContacts[k].force, t.at("force").get<double>());
    EXPECT_EQ(r.tactileContacts[k].cells, t.at("cells").get<int>());
  }
  EXPECT_EQ(r.epsilon, file.at("epsilon").get<double>());
  EXPECT_FALSE(r.placement) << "a grasp file is no map's";
  const HandState s = recordState(r, *test::barrett(), path);
  EXPECT_TRUE(s.wrist.isApprox(r.wrist.isometry(), 1e-15));
}

TEST(FilesFrom42e0a78, DbExportWritesTheSameFileAsBefore) {
  const std::string dir = test::tempDir("42e0a78-db");
  std::filesystem::copy_file(before("plans.db"), dir + "/plans.db");
  ASSERT_EQ(cli::runSemgrasp({"db", "export", dir + "/plans.db", "--id", "1", "-o", dir + "/moveit.json"}), 0);
  EXPECT_EQ(readFileBytes(dir + "/moveit.json"), readFileBytes(before("plans_moveit_1.json")));
}

}  // namespace semgrasp
