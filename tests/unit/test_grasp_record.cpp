// The one stored grasp (core/grasp/grasp_record.h): version 2 keeps every field, joints go into a
// hand by name whatever order a record lists them in (version 2, version 1, and the maps'
// semgrasp-sg), and a bad record is refused with the file and the problem named. The records
// used are real: tests/data/v1/42e0a78/ (its README says how they were made).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <tuple>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/grasp/grasp_record.h"
#include "tests/support/test_support.h"

using namespace semgrasp;
using nlohmann::json;

namespace {

std::string before(const std::string& name) { return test::dataDir() + "/v1/42e0a78/" + name; }

// A semgrasp-grasp version 1 file, as `grasp --json` wrote it.
json graspFileV1() { return json::parse(readFileBytes(before("grasp.json"))); }

// The first semgrasp-sg record of the format 2 map, as its bytes hold it: a u64 length, then the
// JSON, whose first key (nlohmann sorts them) is "direction".
json mapRecordV1() {
  const std::string bytes = readFileBytes(before("mug_sg.sgmap"));
  const size_t at = bytes.find("{\"direction\"");
  uint64_t n = 0;
  std::memcpy(&n, bytes.data() + at - sizeof n, sizeof n);
  return json::parse(bytes.substr(at, n));
}

GraspRecord read(const json& j) { return readGraspRecord(j.dump(), "rec.json"); }

void expectRefused(const json& j, const std::string& problem) {
  try {
    read(j);
    ADD_FAILURE() << "read: " << j.dump().substr(0, 200);
  } catch (const FileError& e) {
    EXPECT_EQ(e.path(), "rec.json");
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(GraspRecord, VersionTwoKeepsEveryField) {
  GraspRecord r = read(mapRecordV1());
  r.object = "ycb_025_mug";
  r.objectSource = "ycb_025_mug";
  r.constraintOk = true;
  const std::string text = writeGraspRecord(r);
  const json j = json::parse(text);
  EXPECT_EQ(j.at("format"), kGraspFormat);
  EXPECT_EQ(j.at("version"), 2);
  EXPECT_TRUE(j.at("joints").is_object()) << "joints are name -> radians";
  EXPECT_TRUE(j.at("tactile_contacts").at(0).at("pad").is_string()) << "pads by name";
  const GraspRecord back = readGraspRecord(text, "back");
  const auto names = [](const GraspRecord& g) { return std::tie(g.label, g.object, g.objectHash, g.objectSource, g.hand, g.jointNames); };
  const auto values = [](const GraspRecord& g) { return std::tie(g.joints, g.dofs, g.preDofs, g.tactile, g.epsilon, g.volume); };
  EXPECT_EQ(names(back), names(r));
  EXPECT_EQ(values(back), values(r));
  EXPECT_EQ(back.constraintOk, std::optional<bool>(true));
  EXPECT_EQ(back.approachAxis, r.approachAxis);
  ASSERT_TRUE(back.placement);
  EXPECT_EQ(back.placement->direction.latDeg, r.placement->direction.latDeg);
  EXPECT_EQ(back.placement->direction.lonDeg, r.placement->direction.lonDeg);
  EXPECT_EQ(back.placement->palmInView.rotation.coeffs(), r.placement->palmInView.rotation.coeffs());
  EXPECT_EQ(back.placement->palmInView.position, r.placement->palmInView.position);
  ASSERT_EQ(back.tactileContacts.size(), r.tactileContacts.size());
  for (size_t k = 0; k < r.tactileContacts.size(); ++k) {
    EXPECT_EQ(back.tactileContacts[k].padName, r.tactileContacts[k].padName);
    EXPECT_EQ(back.tactileContacts[k].position, r.tactileContacts[k].position);
    EXPECT_EQ(back.tactileContacts[k].force, r.tactileContacts[k].force);
    EXPECT_EQ(back.tactileContacts[k].cells, r.tactileContacts[k].cells);
  }
  EXPECT_EQ(writeGraspRecord(back), text) << "every number as it was read, the poses' too";
  // A grasp outside a map writes no semantic key.
  GraspRecord plain = read(graspFileV1());
  const json p = json::parse(writeGraspRecord(plain));
  for (const char* key : {"label", "direction", "palm_in_view", "dofs", "pre_dofs", "constraint_ok"}) EXPECT_FALSE(p.contains(key)) << key;
}

TEST(GraspRecord, JointsGoIntoTheHandByNameInAnyOrder) {
  const HandModel& hand = *test::barrett();
  // Version 2 with its joints listed backwards.
  const GraspRecord file = read(graspFileV1());
  const HandState state = recordState(file, hand, "grasp.json");
  GraspRecord backwards = file;
  std::reverse(backwards.jointNames.begin(), backwards.jointNames.end());
  std::reverse(backwards.joints.begin(), backwards.joints.end());
  const GraspRecord v2 = readGraspRecord(writeGraspRecord(backwards), "backwards.json");
  EXPECT_EQ(v2.jointNames.front(), file.jointNames.back()) << "the record keeps its own order";
  EXPECT_EQ(recordState(v2, hand, "backwards.json").joints, state.joints);
  EXPECT_EQ(inHandOrder(v2, hand, "backwards.json").joints, file.joints);
  // Version 1 without joint_order: the joints object's own (sorted) order.
  json noOrder = graspFileV1();
  noOrder.erase("joint_order");
  EXPECT_EQ(recordState(read(noOrder), hand, "rec.json").joints, state.joints);
  // A map's semgrasp-sg record with its parallel lists turned backwards.
  json sg = mapRecordV1();
  const HandState sgState = recordState(read(sg), hand, "rec.json");
  for (const char* key : {"joint_names", "joints"}) std::reverse(sg[key].begin(), sg[key].end());
  EXPECT_EQ(recordState(read(sg), hand, "rec.json").joints, sgState.joints);
  EXPECT_EQ(inHandOrder(read(sg), hand, "rec.json").jointNames.front(), hand.joints()[static_cast<size_t>(hand.reportedJoints().front())].name);
}

TEST(GraspRecord, AMissingJointIsNamedWithItsFile) {
  json j = graspFileV1();
  j["joints"].erase("bh_j22_joint");
  j["joint_order"].erase(std::find(j["joint_order"].begin(), j["joint_order"].end(), "bh_j22_joint"));
  const GraspRecord r = read(j);
  for (const std::function<void()>& use : std::vector<std::function<void()>>{
           [&] { recordState(r, *test::barrett(), "short.json"); }, [&] { inHandOrder(r, *test::barrett(), "short.json"); }}) {
    try {
      use();
      ADD_FAILURE() << "a grasp without bh_j22_joint went into the hand";
    } catch (const FileError& e) {
      EXPECT_EQ(e.path(), "short.json");
      EXPECT_NE(e.problem().find("no value for joint bh_j22_joint"), std::string::npos) << e.what();
    }
  }
}

TEST(GraspRecord, BadRecordsAreRefusedNamingTheProblem) {
  using Change = std::function<void(json&)>;
  const std::vector<std::tuple<json, Change, std::string>> cases = {
      {graspFileV1(), [](json& j) { j["version"] = 3; }, "grasp record version 3 is not supported (this program reads 1 to 2)"},
      {graspFileV1(), [](json& j) { j["format"] = "semgrasp-map"; }, "not a SemGrasp grasp record"},
      {graspFileV1(), [](json& j) { j = json::array(); }, "not a JSON object"},
      {graspFileV1(), [](json& j) { j["joints"] = json::array({0.1}); }, "joints must be an object"},
      {graspFileV1(), [](json& j) { j["joints"]["bh_j11_joint"] = "zero"; }, "joint bh_j11_joint must be a number"},
      {graspFileV1(), [](json& j) { j["joint_order"].push_back("bh_j11_joint"); }, "the record names a joint twice"},
      {graspFileV1(), [](json& j) { j["joints"]["bh_j99_joint"] = 0.5; }, "joint_order and joints list different joints"},
      {graspFileV1(), [](json& j) { j["joint_order"][0] = "bh_j99_joint"; }, "joint_order names bh_j99_joint"},
      {graspFileV1(), [](json& j) { j["joint_order"] = "bh_j11_joint"; }, "joint_order must be a list"},
      {graspFileV1(), [](json& j) { j["tactile"][5] = nullptr; }, "tactile must be a number"},
      {graspFileV1(), [](json& j) { j["tactile_contacts"][0].erase("pad"); }, "pad"},
      {graspFileV1(), [](json& j) { j["tactile_contacts"][0]["cells"] = 2.5; }, "cells"},
      {graspFileV1(), [](json& j) { j["direction"] = {{"lat_deg", 0}, {"lon_deg", 0}}; }, "direction and palm_in_view go together"},
      {graspFileV1(), [](json& j) { j["wrist"]["quaternion_wxyz"] = {2, 0, 0, 0}; }, "quaternion"},
      {mapRecordV1(), [](json& j) { j["version"] = 2; }, "semantic grasp record version 2 is not supported (this program reads 1)"},
      {mapRecordV1(), [](json& j) { j["joints"].erase(0); }, "joint names and values differ in number"},
      {mapRecordV1(), [](json& j) { j["joint_names"][1] = j["joint_names"][0]; }, "the record names a joint twice"},
      {mapRecordV1(), [](json& j) { j["pre_dofs"].erase(0); }, "pre_dofs and dofs differ in number"},
      {mapRecordV1(), [](json& j) { j.erase("palm_in_view"); }, "palm_in_view"},
      {mapRecordV1(), [](json& j) { j["tactile_contacts"][0]["pad_name"] = 3; }, "a tactile contact's pad must be a string"},
  };
  for (const auto& [start, change, problem] : cases) {
    json j = start;
    change(j);
    expectRefused(j, problem);
  }
  EXPECT_THROW(readGraspRecord("{\"format\": ", "rec.json"), FileError);
}

TEST(GraspRecord, InHandOrderRefusesARecordOfAnotherHand) {
  const HandModel& hand = *test::barrett();
  const GraspRecord sg = read(mapRecordV1());
  const auto refused = [&](const GraspRecord& r, const std::string& problem) {
    try {
      inHandOrder(r, hand, "rec.json");
      ADD_FAILURE() << "taken into the hand: " << problem;
    } catch (const FileError& e) {
      EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
    }
  };
  GraspRecord other = sg;
  other.hand = "Shadow hand";
  refused(other, "recorded with the hand 'Shadow hand'");
  GraspRecord fewer = sg;
  fewer.tactile.pop_back();
  refused(fewer, "95 tactile readings");
  GraspRecord dofs = sg;
  dofs.dofs.push_back(0.0);
  refused(dofs, "5 DOF values");
  GraspRecord pad = sg;
  pad.tactileContacts.front().padName = "finger4_tip";
  refused(pad, "pad finger4_tip");
}
