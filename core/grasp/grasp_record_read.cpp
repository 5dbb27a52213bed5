// The reader of every stored grasp version (grasp_record.h) and the record taken into a hand.
#include <set>
#include <stdexcept>

#include "core/common/error.h"
#include "core/common/internal/json_int.h"
#include "core/common/internal/json_pose.h"
#include "core/common/internal/json_text.h"
#include "core/grasp/grasp_record.h"

namespace semgrasp {

using nlohmann::json;
using json_io::vec3;

namespace {

constexpr const char* kMapRecordV1 = "semgrasp-sg";  // what map format 2 stored its grasps as

double number(const json& v, const std::string& what) {
  if (!v.is_number()) throw std::runtime_error(what + " must be a number");
  return v.get<double>();
}

const json& list(const json& v, const std::string& what) {
  if (!v.is_array()) throw std::runtime_error(what + " must be a list");
  return v;
}

std::vector<double> numbers(const json& v, const std::string& what) {
  std::vector<double> out;
  for (const json& x : list(v, what)) out.push_back(number(x, what));
  return out;
}

std::string text(const json& v, const std::string& what) {
  if (!v.is_string()) throw std::runtime_error(what + " must be a string");
  return v.get<std::string>();
}

// A tactile contact as both formats write it but for the pad: its name under `padKey`.
TactileContact tactileContact(const json& t, const char* padKey) {
  TactileContact tc;
  tc.padName = text(t.at(padKey), "a tactile contact's pad");
  tc.position = vec3(t.at("position"));
  tc.normal = vec3(t.at("normal"));
  tc.force = number(t.at("force"), "a tactile contact's force");
  tc.cells = json_io::wholeNumber(t.at("cells"), "a tactile contact's cells");
  return tc;
}

MapPlacement placement(const json& j) {
  const json& d = j.at("direction");
  return {{number(d.at("lat_deg"), "direction lat_deg"), number(d.at("lon_deg"), "direction lon_deg")}, json_io::pose(j.at("palm_in_view"))};
}

void checkNamedOnce(const std::vector<std::string>& jointNames) {
  if (std::set<std::string>(jointNames.begin(), jointNames.end()).size() != jointNames.size())
    throw std::runtime_error("the record names a joint twice");
}

void checkDofs(const GraspRecord& r) {
  if (!r.preDofs.empty() && r.preDofs.size() != r.dofs.size()) throw std::runtime_error("pre_dofs and dofs differ in number");
}

// semgrasp-grasp, versions 1 and 2: version 2 adds the semantic keys, each optional.
GraspRecord readGraspKeys(const json& j) {
  GraspRecord r;
  r.object = text(j.at("object"), "object");
  r.objectHash = j.value("object_hash", "");
  r.objectSource = j.value("object_source", "");
  r.hand = j.value("hand", "");
  r.table = j.value("table", true);
  r.wrist = json_io::pose(j.at("wrist"));
  const json& joints = j.at("joints");
  if (!joints.is_object()) throw std::runtime_error("joints must be an object of name: radians");
  if (j.contains("joint_order")) {
    for (const json& n : list(j.at("joint_order"), "joint_order")) r.jointNames.push_back(text(n, "a name in joint_order"));
    checkNamedOnce(r.jointNames);
  } else {
    for (auto it = joints.begin(); it != joints.end(); ++it) r.jointNames.push_back(it.key());
  }
  for (const std::string& n : r.jointNames) {
    if (!joints.contains(n)) throw std::runtime_error("joint_order names " + n + ", which joints has no value for");
    r.joints.push_back(number(joints.at(n), "joint " + n));
  }
  if (r.jointNames.size() != joints.size()) throw std::runtime_error("joint_order and joints list different joints");
  if (j.contains("approach_axis")) r.approachAxis = vec3(j.at("approach_axis"));
  if (j.contains("tactile")) r.tactile = numbers(j.at("tactile"), "tactile");
  if (j.contains("tactile_contacts"))
    for (const json& t : list(j.at("tactile_contacts"), "tactile_contacts")) r.tactileContacts.push_back(tactileContact(t, "pad"));
  r.epsilon = j.contains("epsilon") ? number(j.at("epsilon"), "epsilon") : 0.0;
  r.volume = j.contains("volume") ? number(j.at("volume"), "volume") : 0.0;
  if (j.contains("constraint_ok")) r.constraintOk = j.at("constraint_ok").get<bool>();
  if (j.contains("label")) r.label = text(j.at("label"), "label");
  if (j.contains("direction") != j.contains("palm_in_view")) throw std::runtime_error("direction and palm_in_view go together");
  if (j.contains("direction")) r.placement = placement(j);
  if (j.contains("dofs")) r.dofs = numbers(j.at("dofs"), "dofs");
  if (j.contains("pre_dofs")) r.preDofs = numbers(j.at("pre_dofs"), "pre_dofs");
  checkDofs(r);
  return r;
}

// semgrasp-sg version 1: joints as parallel lists of names and values, pads by index and name,
// every key required but pre_dofs. It named no object (its map's metadata did) and no approach
// axis, which is the palm's +z: the view frame's rotation times palm_in_view's.
GraspRecord readMapRecordV1(const json& j) {
  GraspRecord r;
  r.label = text(j.at("label"), "label");
  r.hand = text(j.at("hand"), "hand");
  r.objectHash = text(j.at("object_hash"), "object_hash");
  r.wrist = json_io::pose(j.at("wrist"));
  for (const json& n : list(j.at("joint_names"), "joint_names")) r.jointNames.push_back(text(n, "a joint name"));
  checkNamedOnce(r.jointNames);
  r.joints = numbers(j.at("joints"), "joints");
  if (r.jointNames.size() != r.joints.size()) throw std::runtime_error("joint names and values differ in number");
  r.dofs = numbers(j.at("dofs"), "dofs");
  if (j.contains("pre_dofs")) r.preDofs = numbers(j.at("pre_dofs"), "pre_dofs");
  checkDofs(r);
  r.tactile = numbers(j.at("tactile"), "tactile");
  for (const json& t : list(j.at("tactile_contacts"), "tactile_contacts")) r.tactileContacts.push_back(tactileContact(t, "pad_name"));
  r.epsilon = number(j.at("epsilon"), "epsilon");
  r.volume = number(j.at("volume"), "volume");
  r.placement = placement(j);
  r.approachAxis = viewRotation(r.placement->direction, 0.0) * r.placement->palmInView.isometry().linear().col(2);
  return r;
}

}  // namespace

GraspRecord readGraspRecord(const std::string& text, const std::string& context) {
  const json j = json_io::parseText(text, context);
  try {
    if (!j.is_object()) throw std::runtime_error("not a grasp record (not a JSON object)");
    const std::string format = j.contains("format") && j.at("format").is_string() ? j.at("format").get<std::string>() : "";
    if (format == kMapRecordV1) {
      if (const int version = json_io::wholeNumber(j.at("version"), "version"); version != 1)
        throw std::runtime_error("semantic grasp record version " + std::to_string(version) + " is not supported (this program reads 1)");
      return readMapRecordV1(j);
    }
    if (format != kGraspFormat) throw std::runtime_error("not a SemGrasp grasp record (its format is not semgrasp-grasp)");
    const int version = json_io::wholeNumber(j.at("version"), "version");
    if (version < 1 || version > kGraspVersion)
      throw std::runtime_error("grasp record version " + std::to_string(version) + " is not supported (this program reads 1 to " +
                               std::to_string(kGraspVersion) + ")");
    return readGraspKeys(j);
  } catch (const FileError&) {
    throw;
  } catch (const std::exception& e) {
    throw FileError(context, e.what());
  }
}

namespace {

// The record's value of each of the hand's reported joints, found by name.
std::vector<double> reportedValues(const GraspRecord& record, const HandModel& hand, const std::string& context) {
  std::vector<double> values;
  for (int ji : hand.reportedJoints()) {
    const std::string& name = hand.joints()[static_cast<size_t>(ji)].name;
    size_t k = 0;
    while (k < record.jointNames.size() && record.jointNames[k] != name) ++k;
    if (k == record.jointNames.size()) throw FileError(context, "the grasp has no value for joint " + name + " of " + hand.name());
    values.push_back(record.joints[k]);
  }
  return values;
}

}  // namespace

HandState recordState(const GraspRecord& record, const HandModel& hand, const std::string& context) {
  const std::vector<double> values = reportedValues(record, hand, context);
  try {
    return hand.stateFromJoints(record.wrist.isometry(), values);
  } catch (const std::exception& e) {
    throw FileError(context, e.what());
  }
}

GraspRecord inHandOrder(const GraspRecord& record, const HandModel& hand, const std::string& context) {
  if (!record.hand.empty() && record.hand != hand.name())
    throw FileError(context, "the grasp was recorded with the hand '" + record.hand + "', not '" + hand.name() + "'");
  const auto count = [&](const std::vector<double>& v, size_t want, const char* what) {
    if (!v.empty() && v.size() != want)
      throw FileError(context, "the grasp has " + std::to_string(v.size()) + " " + what + ", " + hand.name() + " has " +
                                   std::to_string(want));
  };
  count(record.dofs, hand.dofs().size(), "DOF values");
  count(record.preDofs, hand.dofs().size(), "pre-grasp DOF values");
  count(record.tactile, hand.tactileCells().size(), "tactile readings");
  GraspRecord out = record;
  out.joints = reportedValues(record, hand, context);
  out.jointNames.clear();
  for (int ji : hand.reportedJoints()) out.jointNames.push_back(hand.joints()[static_cast<size_t>(ji)].name);
  for (TactileContact& t : out.tactileContacts) {
    t.pad = -1;
    for (size_t p = 0; p < hand.tactilePads().size(); ++p)
      if (hand.tactilePads()[p].name == t.padName) t.pad = static_cast<int>(p);
    if (t.pad < 0) throw FileError(context, "the grasp has a tactile contact on pad " + t.padName + ", which " + hand.name() + " has not");
  }
  return out;
}

}  // namespace semgrasp
