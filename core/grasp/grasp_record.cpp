#include "core/grasp/grasp_record.h"

#include "core/common/internal/json_pose.h"
#include "core/contact/grasp_placement.h"
#include "core/grasp/internal/grasp_document.h"

namespace semgrasp {

using nlohmann::json;
using json_io::vec3Json;

namespace {

constexpr const char* kFrames =
    "object frame (canonical, z up, table z = 0); wrist = hand root link in the object frame; palm frame = wrist * "
    "palm_offset, approach axis = palm +z; tactile contacts in the hand root frame";
// Said only in a semantic grasp's record, the one that has palm_in_view.
constexpr const char* kPlacementFrame = "; palm_in_view = palm frame in the view frame of the map entry's direction";

json recordJson(const GraspRecord& r) {
  json j;
  j["format"] = kGraspFormat;
  j["version"] = kGraspVersion;
  j["units"] = "metres, radians, newtons";
  j["frames"] = std::string(kFrames) + (r.placement ? kPlacementFrame : "");
  j["object"] = r.object;
  j["object_hash"] = r.objectHash;
  if (!r.objectSource.empty()) j["object_source"] = r.objectSource;
  j["hand"] = r.hand;
  j["table"] = r.table;
  j["wrist"] = json_io::poseJson(r.wrist);
  j["approach_axis"] = vec3Json(r.approachAxis);
  json joints = json::object();
  for (size_t k = 0; k < r.jointNames.size(); ++k) joints[r.jointNames[k]] = r.joints[k];
  j["joints"] = joints;
  j["joint_order"] = r.jointNames;
  j["tactile"] = r.tactile;
  json tcs = json::array();
  for (const TactileContact& t : r.tactileContacts)
    tcs.push_back({{"pad", t.padName}, {"position", vec3Json(t.position)}, {"normal", vec3Json(t.normal)}, {"force", t.force}, {"cells", t.cells}});
  j["tactile_contacts"] = tcs;
  j["epsilon"] = r.epsilon;
  j["volume"] = r.volume;
  if (r.constraintOk) j["constraint_ok"] = *r.constraintOk;
  if (!r.label.empty()) j["label"] = r.label;
  if (r.placement) {
    j["direction"] = {{"lat_deg", r.placement->direction.latDeg}, {"lon_deg", r.placement->direction.lonDeg}};
    j["palm_in_view"] = json_io::poseJson(r.placement->palmInView);
  }
  if (!r.dofs.empty()) j["dofs"] = r.dofs;
  if (!r.preDofs.empty()) j["pre_dofs"] = r.preDofs;
  return j;
}

}  // namespace

GraspRecord makeGraspRecord(const GraspWorld& world, const ObjectModel& object, const GraspOutcome& g) {
  const HandModel& hand = world.hand();
  GraspRecord r;
  r.object = object.info.name;
  r.objectHash = object.contentHash();
  r.objectSource = object.info.source;
  r.hand = hand.name();
  r.table = world.options().table;
  r.wrist = StoredPose::of(g.grasp.state.wrist);
  for (int ji : hand.reportedJoints()) {
    const HandJoint& joint = hand.joints()[static_cast<size_t>(ji)];
    r.jointNames.push_back(joint.name);
    r.joints.push_back(g.grasp.state.joints[joint.stateIndex]);
  }
  r.approachAxis = palmPose(hand, g.grasp.state).linear().col(2);
  r.tactile = g.tactile;
  r.tactileContacts = g.tactileContacts;
  r.epsilon = g.quality.epsilon;
  r.volume = g.quality.volume;
  return r;
}

std::string writeGraspRecord(const GraspRecord& record) { return recordJson(record).dump(); }

json json_io::graspDocument(const GraspWorld& world, const ObjectModel& object, const GraspOutcome& g,
                            const GraspEvalParams& params) {
  const HandModel& hand = world.hand();
  json j = recordJson(makeGraspRecord(world, object, g));
  j["palm_position"] = vec3Json(palmPose(hand, g.grasp.state).translation());
  json contacts = json::array();
  for (const Contact& c : g.grasp.contacts)
    contacts.push_back({{"position", vec3Json(c.position)}, {"normal", vec3Json(c.normal)}, {"link", c.linkName}, {"gap", c.gap}});
  j["contacts"] = contacts;
  j["table_contacts"] = g.grasp.tableContacts.size();
  json pads = json::array();
  for (const TactilePad& p : hand.tactilePads()) pads.push_back({{"name", p.name}, {"first", p.firstCell}, {"count", p.cellCount}});
  j["tactile_pads"] = pads;
  j["force_closure"] = g.quality.forceClosure;
  j["reason"] = g.quality.reason;
  j["friction"] = params.friction;
  json starts = json::array();
  for (size_t i = 0; i < g.grasp.startCollisions.size(); ++i)
    starts.push_back({{"link", g.grasp.startCollisions[i]}, {"with", g.grasp.startObstacles[i]}});
  j["start_collisions"] = starts;
  json fingers = json::array();
  for (const FingerOutcome& f : g.grasp.fingers) fingers.push_back({{"dof", f.dof}, {"stopped_by", f.stoppedBy}, {"steps", f.steps}});
  j["fingers"] = fingers;
  j["seconds"] = g.seconds;
  j["seconds_detail"] = {{"auto_grasp", g.graspSeconds}, {"tactile", g.tactileSeconds}, {"quality", g.qualitySeconds}};
  return j;
}

std::string graspRecordJson(const GraspWorld& world, const ObjectModel& object, const GraspOutcome& g,
                            const GraspEvalParams& params) {
  return json_io::graspDocument(world, object, g, params).dump();
}

}  // namespace semgrasp
