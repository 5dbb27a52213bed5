// Semantic grasps: the record round trip, maps holding them (format 3; format 1 still read, format
// 2 in tests/cli/test_files_from_42e0a78.cpp), the eq. 1 distance on hand-made contact sets, and
// the task constraints.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "core/contact/pregrasp_spec.h"
#include "core/common/atomic_file.h"
#include "core/common/checksum.h"
#include "core/common/error.h"
#include "core/contact/grasp_placement.h"
#include "core/map/map_builder.h"
#include "core/map/map_io.h"
#include "core/planning/grasp_distance.h"
#include "core/planning/semantic_planner.h"
#include "core/grasp/task_constraints.h"
#include "core/semantic/semantic_grasp.h"
#include "tests/support/test_support.h"

using namespace semgrasp;

namespace {

using test::barrett;

struct MugGrasp {
  ObjectModel mug = loadObject("ycb_025_mug", test::modelsDir());
  GraspWorld world{barrett(), mug.mesh, {true, 0.0}};
  GraspOutcome outcome;
  explicit MugGrasp(ViewDirection dir, double rollDeg) {
    HandState s = PregraspSpec::onViewSphere(*barrett(), dir, mug.mesh.bounds().center(), rollDeg * M_PI / 180, 0.25, Eigen::VectorXd::Zero(4)).moveIn(world);
    outcome = closeAndEvaluate(world, s);
  }
};

}  // namespace

TEST(SemanticGrasp, RecordRoundTrip) {
  const MugGrasp g({5, 270}, 90);
  ASSERT_GT(g.outcome.quality.epsilon, 0.0);
  const GraspRecord sg = makeSemanticGrasp("pour-water", g.world, g.mug, g.outcome, {6, 270});
  const GraspRecord back = readGraspRecord(writeGraspRecord(sg), "test");
  EXPECT_EQ(back.label, "pour-water");
  EXPECT_EQ(back.object, "ycb_025_mug");
  EXPECT_EQ(back.objectHash, g.mug.mesh.contentHash());
  EXPECT_EQ(back.jointNames, sg.jointNames);
  EXPECT_EQ(back.joints, sg.joints);
  EXPECT_EQ(back.dofs, sg.dofs);
  EXPECT_EQ(back.tactile, sg.tactile);
  ASSERT_EQ(back.tactileContacts.size(), sg.tactileContacts.size());
  for (size_t k = 0; k < sg.tactileContacts.size(); ++k) EXPECT_EQ(back.tactileContacts[k].padName, sg.tactileContacts[k].padName);
  EXPECT_TRUE(back.wrist.isometry().isApprox(g.outcome.grasp.state.wrist, 1e-12));
  ASSERT_TRUE(back.placement);
  EXPECT_EQ(writeGraspRecord(back), writeGraspRecord(sg)) << "every number as written, the poses' too";
  EXPECT_EQ(back.placement->direction.lonDeg, 270);
  EXPECT_THROW(readGraspRecord("{\"format\": \"semgrasp-sg\", \"version\": 3}", "ctx"), FileError);
  EXPECT_THROW(readGraspRecord("not json", "ctx"), FileError);
}

TEST(SemanticGrasp, MapsKeepTheirGraspsAndOldMapsStillLoad) {
  const ObjectModel mug = loadObject("ycb_025_mug", test::modelsDir());
  MapBuildParams p;
  p.sphere.stepDeg = 30;
  p.camera.width = p.camera.height = 32;
  AffordanceMap map = buildMap(mug, p);
  const std::string path = test::tempDir("sg-map") + "/m.sgmap";
  // A format 1 map: the same bytes with no grasps and version 1 in the header (checksum redone).
  saveMap(map, path);
  std::string bytes = readFileBytes(path);
  const uint32_t v1 = 1;
  std::memcpy(bytes.data() + 8, &v1, 4);
  const uint32_t crc = crc32(std::string_view(bytes.data(), bytes.size() - 4));
  std::memcpy(bytes.data() + bytes.size() - 4, &crc, 4);
  writeFileAtomically(path, bytes);
  EXPECT_EQ(loadMap(path).size(), map.size());
  const MugGrasp g({5, 270}, 90);
  const size_t entry = nearestEntry(map, {0, -1, 0});
  EXPECT_EQ(map.entries[entry].direction.lonDeg, 270);
  EXPECT_EQ(map.entries[entry].direction.latDeg, 0);
  map.entries[entry].grasps.push_back(makeSemanticGrasp("pour-water", g.world, mug, g.outcome, map.entries[entry].direction));
  saveMap(map, path);
  const AffordanceMap back = loadMap(path);
  ASSERT_EQ(back.entries[entry].grasps.size(), 1u);
  EXPECT_EQ(back.entries[entry].grasps[0].label, "pour-water");
  EXPECT_EQ(back.labels(), std::vector<std::string>{"pour-water"});
}

TEST(GraspDistance, EqOneOnHandMadeContactSets) {
  const std::vector<Eigen::Vector3d> a{{0, 0, 0}}, b{{0.01, 0, 0}, {0.03, 0, 0}};
  // 1/2 (0.01) + 1/2 (0.01 + 0.03) = 0.025, plus alpha |js1 - js2| = 2 * 0.5.
  EXPECT_NEAR(graspDistance(a, {0.0, 0.0}, b, {0.3, 0.4}, 2.0), 0.025 + 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(graspDistance(a, {0.1}, b, {0.1}, 5.0), graspDistance(b, {0.1}, a, {0.1}, 5.0));  // symmetric
  EXPECT_EQ(graspDistance(b, {0.2}, b, {0.2}, 1.0), 0.0);
  EXPECT_EQ(graspDistance({}, {0.0}, b, {0.0}, 1.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(graspDistance({}, {0.0}, {}, {0.5}, 1.0), 0.5);
  EXPECT_THROW(graspDistance(a, {0.0}, b, {0.0, 1.0}, 1.0), InvalidArgument);
  EXPECT_THROW(graspDistance(a, {0.0}, b, {0.0}, -1.0), InvalidArgument);
}

TEST(TaskConstraint, PourWaterKeepsTheOpeningFree) {
  const MugGrasp side({5, 270}, 90);
  const ObjectModel& mug = side.mug;
  const ConstraintCheck ok = checkTaskConstraint("pour-water", mug, *barrett(), side.outcome.grasp.state, side.outcome.grasp.contacts);
  EXPECT_TRUE(ok.ok) << ok.detail;
  const MugGrasp top({88, 0}, 0);  // the palm comes down on the rim: over the opening
  const ConstraintCheck bad = checkTaskConstraint("pour-water", mug, *barrett(), top.outcome.grasp.state, top.outcome.grasp.contacts);
  EXPECT_FALSE(bad.ok) << bad.detail;
}

TEST(TaskConstraint, ContactsOnTheGripAndUnknownTasks) {
  const ObjectModel drill = loadObject("ycb_035_power_drill", test::modelsDir());
  const HandState s = barrett()->stateFromDofs(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(4));
  const PartRegion* grip = drill.part("grip");
  ASSERT_NE(grip, nullptr);
  Contact on, off, onFinger;
  on.link = barrett()->palmLink();
  on.position = grip->box.center();
  onFinger = on;  // the grip is held from two sides: the palm and a finger
  onFinger.link = barrett()->linkIndex("bh_finger_13_link");
  off.position = drill.part("chuck")->box.center();
  EXPECT_TRUE(checkTaskConstraint("hold-and-drill", drill, *barrett(), s, {on, onFinger}).ok);
  EXPECT_FALSE(checkTaskConstraint("hold-and-drill", drill, *barrett(), s, {on, on}).ok) << "the palm alone holds no grip";
  EXPECT_FALSE(checkTaskConstraint("hold-and-drill", drill, *barrett(), s, {on, off}).ok);
  EXPECT_FALSE(checkTaskConstraint("hold-and-drill", drill, *barrett(), s, {}).ok);
  try {
    checkTaskConstraint("pour-water", drill, *barrett(), s, {on});
    FAIL() << "a drill task accepted pour-water";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("hold-and-drill"), std::string::npos) << e.what();
  }
  EXPECT_EQ(tasksOfClass("handle").size(), 2u);
}

// Handle tasks on hand-made contact sets: where (on the grip, centred in its middle third) and how
// (power: palm and three fingers; hook: two fingers curled behind the bar, without the palm).
TEST(TaskConstraint, HandleGraspsByPartAndHandSide) {
  const ObjectModel handle = loadObject("gazebo_door_handle", test::modelsDir());
  const HandModel& hand = *barrett();
  const HandState s = hand.stateFromDofs(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(4));
  const Eigen::Vector3d mid = handle.part("grip_mid")->box.center();
  auto at = [&](const char* link, const Eigen::Vector3d& p) {
    Contact c;
    c.link = hand.linkIndex(link);
    c.position = p;
    return c;
  };
  const Eigen::Vector3d dx(0.03, 0, 0);  // fingers 1 and 2 straddle the middle third
  // The palm (at z = 0.06 with the wrist at the origin) is below the lever; the fingers are on its
  // top face, the far side of the bar from the palm, so they hold it in their curl.
  const Eigen::Vector3d top = mid + Eigen::Vector3d(0, 0, handle.part("grip")->box.max().z() - mid.z());
  const std::vector<Contact> power = {at("bh_base_link", mid), at("bh_finger_13_link", top - dx),
                                      at("bh_finger_23_link", top + dx), at("bh_finger_33_link", top)};
  const std::vector<Contact> hook(power.begin() + 1, power.end());
  EXPECT_TRUE(checkTaskConstraint("pull-push", handle, hand, s, power).ok) << checkTaskConstraint("pull-push", handle, hand, s, power).detail;
  EXPECT_FALSE(checkTaskConstraint("push-sideways", handle, hand, s, power).ok) << "a hook does not touch the palm";
  EXPECT_TRUE(checkTaskConstraint("push-sideways", handle, hand, s, hook).ok) << checkTaskConstraint("push-sideways", handle, hand, s, hook).detail;
  EXPECT_FALSE(checkTaskConstraint("pull-push", handle, hand, s, hook).ok) << "a power grasp needs the palm";
  // The same grasp slid to the grip's end: on the grip, but not at its middle.
  std::vector<Contact> end = hook;
  const double shift = handle.part("grip")->box.max().x() - 0.01 - mid.x();
  for (auto& c : end) c.position.x() += shift - 0.03;
  EXPECT_FALSE(checkTaskConstraint("push-sideways", handle, hand, s, end).ok);
  // One contact on the rose (base) spoils it even when the centre is in the middle.
  std::vector<Contact> rose = hook;
  rose.push_back(at("bh_finger_33_link", handle.part("base")->box.center()));
  EXPECT_FALSE(checkTaskConstraint("push-sideways", handle, hand, s, rose).ok);
}

TEST(Planner, UnknownLabelListsTheMapsLabels) {
  AffordanceMap map;
  map.meta.objectName = "ycb_025_mug";
  map.entries.resize(3);
  map.entries[1].grasps.push_back(test::placedGrasp("pour-water", map.entries[1].direction));
  map.entries[2].grasps.push_back(test::placedGrasp("rim-hook", map.entries[2].direction));
  EXPECT_EQ(findExemplars(map, "pour-water").size(), 1u);
  try {
    findExemplars(map, "answer-call");
    FAIL() << "found an exemplar that is not there";
  } catch (const InvalidArgument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("pour-water"), std::string::npos) << what;
    EXPECT_NE(what.find("rim-hook"), std::string::npos) << what;
  }
  map.entries[1].grasps.clear();
  map.entries[2].grasps.clear();
  EXPECT_THROW(findExemplars(map, "pour-water"), InvalidArgument);
}
