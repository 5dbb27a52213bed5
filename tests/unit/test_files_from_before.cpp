// Files written by earlier builds of SemGrasp (tests/data/v1/, how each was made is in its
// README.md) still read, with the same values: at 58ab420 (before the grasp record moved into
// core) and at 42e0a78 (the last build with two grasp formats: maps of "semgrasp-sg" records,
// "semgrasp-grasp" version 1 files and database rows).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/database/grasp_database.h"
#include "core/grasp/grasp_record.h"
#include "core/map/map_io.h"
#include "tests/support/test_support.h"

using namespace semgrasp;
using nlohmann::json;

namespace {
std::string v1(const std::string& name) { return test::dataDir() + "/v1/" + name; }
}  // namespace

TEST(FilesFromBefore, MapAndItsSemanticGraspRead) {
  const AffordanceMap map = loadMap(v1("mug_v1.sgmap"));
  EXPECT_EQ(map.meta.objectName, "ycb_025_mug");
  EXPECT_EQ(map.size(), 36u);
  size_t grasps = 0;
  for (const MapEntry& e : map.entries) {
    for (const GraspRecord& sg : e.grasps) {
      ++grasps;
      EXPECT_EQ(sg.label, "pour-water");
      EXPECT_EQ(sg.object, "ycb_025_mug") << "a semgrasp-sg record takes its map's object";
      EXPECT_EQ(sg.joints.size(), 7u);
      EXPECT_GT(sg.epsilon, 0.0);
      EXPECT_NEAR(sg.wrist.isometry().linear().determinant(), 1.0, 1e-9);
      // Written back (as version 2), the record reads to the same grasp.
      const GraspRecord again = readGraspRecord(writeGraspRecord(sg), "again");
      EXPECT_EQ(writeGraspRecord(again), writeGraspRecord(sg));
      EXPECT_EQ(again.joints, sg.joints);
      EXPECT_EQ(again.jointNames, sg.jointNames);
    }
  }
  EXPECT_EQ(grasps, 1u);
}

TEST(FilesFromBefore, GraspFileReadsToItsPoseAndJoints) {
  const std::string path = v1("grasp_v1.json");
  const json file = json::parse(readFileBytes(path));
  const GraspRecord r = readGraspRecord(readFileBytes(path), path);
  EXPECT_EQ(r.object, "mug_wide");
  EXPECT_TRUE(r.table);
  const auto& p = file.at("wrist").at("position");
  EXPECT_NEAR((r.wrist.position - Eigen::Vector3d(p[0], p[1], p[2])).norm(), 0.0, 1e-15);
  const HandState s = recordState(r, *test::barrett(), path);
  for (const auto& [name, value] : file.at("joints").items()) {
    size_t k = 0;
    while (k < r.jointNames.size() && r.jointNames[k] != name) ++k;
    ASSERT_LT(k, r.jointNames.size()) << name;
    EXPECT_EQ(r.joints[k], value.get<double>()) << name;
  }
  EXPECT_TRUE(s.wrist.isApprox(r.wrist.isometry(), 1e-12));
}

TEST(FilesFromBefore, DatabaseOpensAndExportsAsBefore) {
  const std::string path = test::tempDir("v1-db") + "/plans.db";
  std::filesystem::copy_file(v1("plans_v1.db"), path);
  GraspDatabase db(path);
  const auto rows = db.find("mug_wide", "pour-water");
  ASSERT_EQ(rows.size(), 2u);
  for (const DbGrasp& g : rows) {
    const GraspRecord r = readGraspRecord(g.grasp, "row");
    ASSERT_TRUE(r.constraintOk.has_value());
    EXPECT_NO_THROW(recordState(r, *test::barrett(), "row"));
  }
  // The MoveIt export of grasp 2, as `db export` wrote it before, number for number.
  const json before = json::parse(readFileBytes(v1("moveit_v1.json")));
  const json now = json::parse(exportMoveItGrasp(db.get(2)));
  EXPECT_EQ(now.at("grasp_posture"), before.at("grasp_posture"));
  EXPECT_EQ(now.at("pre_grasp_posture"), before.at("pre_grasp_posture"));
  const auto& a = now.at("grasp_pose").at("pose");
  const auto& b = before.at("grasp_pose").at("pose");
  for (const char* part : {"position", "orientation"})
    for (const auto& [k, v] : b.at(part).items()) EXPECT_NEAR(a.at(part).at(k).get<double>(), v.get<double>(), 1e-12) << part << k;
  EXPECT_EQ(now.at("pre_grasp_approach").at("direction"), before.at("pre_grasp_approach").at("direction"));
}

TEST(FilesFromBefore, ARecordOfAnotherVersionIsRefusedByName) {
  json g = json::parse(readFileBytes(v1("grasp_v1.json")));
  g["version"] = 7;
  try {
    readGraspRecord(g.dump(), "future.json");
    FAIL() << "version 7 read";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("future.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("version 7 is not supported"), std::string::npos) << e.what();
  }
  g["version"] = 1;
  g["wrist"]["quaternion_wxyz"] = {2, 0, 0, 0};
  EXPECT_THROW(readGraspRecord(g.dump(), "bad.json"), FileError);
}

// Schema 1 had no robustness column: read as it stands, its grasps have none (-1) and the file is
// not changed; opened to write, it is upgraded to schema 2 in one transaction, its old grasps keep
// "not measured", and a new plan stores its robustness.
TEST(FilesFromBefore, ASchemaOneDatabaseReadsAndIsUpgradedWhenWritten) {
  const std::string dir = test::tempDir("v1-db-upgrade");
  const std::string path = dir + "/plans.db";
  std::filesystem::copy_file(v1("plans_v1.db"), path);
  std::filesystem::permissions(path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  const std::string before = readFileBytes(path);
  {
    const GraspDatabase ro(path, DbAccess::ReadOnly);
    for (const DbGrasp& g : ro.all()) EXPECT_EQ(g.robustness, -1.0) << g.id;
  }
  EXPECT_EQ(readFileBytes(path), before) << "reading must not upgrade the file";
  GraspDatabase db(path);
  const auto old = db.all();
  ASSERT_FALSE(old.empty());
  for (const DbGrasp& g : old) EXPECT_EQ(g.robustness, -1.0) << g.id;
  DbGrasp fresh = old.front();
  fresh.robustness = 0.8125;
  const int64_t plan = db.insertPlan({fresh});
  bool found = false;
  for (const DbGrasp& g : db.all())
    if (g.planId == plan) {
      found = true;
      EXPECT_DOUBLE_EQ(g.robustness, 0.8125);
      EXPECT_DOUBLE_EQ(json::parse(exportMoveItGrasp(g)).at("semgrasp").at("robustness").get<double>(), 0.8125);
    }
  EXPECT_TRUE(found);
  EXPECT_TRUE(json::parse(exportMoveItGrasp(db.get(old.front().id))).at("semgrasp").at("robustness").is_null());
}
