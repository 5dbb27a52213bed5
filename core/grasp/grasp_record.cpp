#include "core/grasp/grasp_record.h"

#include <stdexcept>

#include "core/common/error.h"
#include "core/common/internal/json_int.h"
#include "core/common/internal/json_pose.h"
#include "core/common/internal/json_text.h"
#include "core/contact/grasp_placement.h"
#include "core/grasp/internal/grasp_document.h"

namespace semgrasp {

using nlohmann::json;
using json_io::vec3;
using json_io::vec3Json;

json json_io::graspDocument(const GraspWorld& world, const ObjectModel& object, const GraspOutcome& g,
                            const GraspEvalParams& params) {
  const HandModel& hand = world.hand();
  json j;
  j["format"] = kGraspFormat;
  j["version"] = kGraspVersion;
  j["units"] = "metres, radians, newtons";
  j["frames"] =
      "object frame (canonical, z up, table z = 0); wrist = hand root link in the object frame; palm frame = wrist * "
      "palm_offset, approach axis = palm +z; tactile contacts in the hand root frame";
  j["object"] = object.info.name;
  j["object_hash"] = object.contentHash();
  if (!object.info.source.empty()) j["object_source"] = object.info.source;
  j["hand"] = hand.name();
  j["table"] = world.options().table;
  j["wrist"] = json_io::poseJson(g.grasp.state.wrist);
  const Eigen::Isometry3d palm = palmPose(hand, g.grasp.state);
  j["approach_axis"] = vec3Json(palm.linear().col(2));
  j["palm_position"] = vec3Json(palm.translation());
  json joints = json::object(), order = json::array();
  for (int ji : hand.reportedJoints()) {
    const HandJoint& joint = hand.joints()[static_cast<size_t>(ji)];
    joints[joint.name] = g.grasp.state.joints[joint.stateIndex];
    order.push_back(joint.name);
  }
  j["joints"] = joints;
  j["joint_order"] = order;
  json contacts = json::array();
  for (const Contact& c : g.grasp.contacts)
    contacts.push_back({{"position", vec3Json(c.position)}, {"normal", vec3Json(c.normal)}, {"link", c.linkName}, {"gap", c.gap}});
  j["contacts"] = contacts;
  j["table_contacts"] = g.grasp.tableContacts.size();
  j["tactile"] = g.tactile;
  json pads = json::array();
  for (const TactilePad& p : hand.tactilePads()) pads.push_back({{"name", p.name}, {"first", p.firstCell}, {"count", p.cellCount}});
  j["tactile_pads"] = pads;
  json tcs = json::array();
  for (const TactileContact& t : g.tactileContacts)
    tcs.push_back({{"pad", t.padName}, {"position", vec3Json(t.position)}, {"normal", vec3Json(t.normal)}, {"force", t.force}, {"cells", t.cells}});
  j["tactile_contacts"] = tcs;
  j["epsilon"] = g.quality.epsilon;
  j["volume"] = g.quality.volume;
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

GraspRecord readGraspRecord(const std::string& text, const std::string& context) {
  const json j = json_io::parseText(text, context);
  try {
    if (!j.is_object() || j.value("format", "") != kGraspFormat) throw std::runtime_error("not a grasp file from semgrasp grasp --json");
    const int version = json_io::wholeNumber(j.at("version"), "version");
    if (version != kGraspVersion)
      throw std::runtime_error("grasp file version " + std::to_string(version) + " is not supported (this program reads 1)");
    GraspRecord r;
    r.object = j.at("object").get<std::string>();
    r.objectHash = j.value("object_hash", "");
    r.objectSource = j.value("object_source", "");
    r.hand = j.value("hand", "");
    r.table = j.value("table", true);
    r.wrist = json_io::pose(j.at("wrist"));
    const json& joints = j.at("joints");
    if (!joints.is_object()) throw std::runtime_error("joints must be an object of name: radians");
    if (j.contains("joint_order")) {
      for (const auto& n : j.at("joint_order")) r.jointNames.push_back(n.get<std::string>());
    } else {
      for (auto it = joints.begin(); it != joints.end(); ++it) r.jointNames.push_back(it.key());
    }
    for (const std::string& n : r.jointNames) r.joints.push_back(joints.at(n).get<double>());
    if (j.contains("approach_axis")) r.approachAxis = vec3(j.at("approach_axis"));
    r.epsilon = j.value("epsilon", 0.0);
    r.volume = j.value("volume", 0.0);
    if (j.contains("constraint_ok")) r.constraintOk = j.at("constraint_ok").get<bool>();
    return r;
  } catch (const std::exception& e) {
    throw FileError(context, e.what());
  }
}

HandState recordState(const GraspRecord& record, const HandModel& hand, const std::string& context) {
  std::vector<double> values;
  for (int ji : hand.reportedJoints()) {
    const std::string& name = hand.joints()[static_cast<size_t>(ji)].name;
    size_t k = 0;
    while (k < record.jointNames.size() && record.jointNames[k] != name) ++k;
    if (k == record.jointNames.size()) throw FileError(context, "the grasp has no value for joint " + name + " of " + hand.name());
    values.push_back(record.joints[k]);
  }
  try {
    return hand.stateFromJoints(record.wrist, values);
  } catch (const std::exception& e) {
    throw FileError(context, e.what());
  }
}

}  // namespace semgrasp
