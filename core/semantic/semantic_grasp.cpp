#include "core/semantic/semantic_grasp.h"

#include <limits>
#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/common/internal/json_int.h"
#include "core/common/internal/json_pose.h"
#include "core/contact/grasp_placement.h"

namespace semgrasp {

using nlohmann::json;

using json_io::pose;
using json_io::poseJson;
using json_io::vec3;
using json_io::vec3Json;

Eigen::Isometry3d viewFrame(const ViewDirection& dir, const Eigen::Vector3d& centre) {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.linear() = viewRotation(dir, 0.0);
  f.translation() = centre;
  return f;
}

size_t nearestEntry(const AffordanceMap& map, const Eigen::Vector3d& unitDir) {
  size_t best = 0;
  double bestDot = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < map.size(); ++i) {
    const double d = map.entries[i].direction.unit().dot(unitDir);
    if (d > bestDot) {
      bestDot = d;
      best = i;
    }
  }
  return best;
}

SemanticGrasp makeSemanticGrasp(const std::string& label, const GraspWorld& world, const GraspOutcome& g,
                                const std::string& objectHash, const ViewDirection& entryDirection) {
  const HandModel& hand = world.hand();
  SemanticGrasp sg;
  sg.label = label;
  sg.hand = hand.name();
  sg.objectHash = objectHash;
  sg.wrist = g.grasp.state.wrist;
  for (int ji : hand.reportedJoints()) {
    const HandJoint& j = hand.joints()[static_cast<size_t>(ji)];
    sg.jointNames.push_back(j.name);
    sg.joints.push_back(g.grasp.state.joints[j.stateIndex]);
  }
  const Eigen::VectorXd d = hand.dofsOf(g.grasp.state);
  sg.dofs.assign(d.data(), d.data() + d.size());
  sg.tactile = g.tactile;
  sg.tactileContacts = g.tactileContacts;
  sg.epsilon = g.quality.epsilon;
  sg.volume = g.quality.volume;
  sg.direction = entryDirection;
  sg.palmInView = viewFrame(entryDirection, world.object().mesh().bounds().center()).inverse() * palmPose(hand, g.grasp.state);
  return sg;
}

std::string toRecord(const SemanticGrasp& sg) {
  json j;
  j["format"] = "semgrasp-sg";
  j["version"] = 1;
  j["label"] = sg.label;
  j["hand"] = sg.hand;
  j["object_hash"] = sg.objectHash;
  j["wrist"] = poseJson(sg.wrist);
  j["joint_names"] = sg.jointNames;
  j["joints"] = sg.joints;
  j["dofs"] = sg.dofs;
  j["pre_dofs"] = sg.preDofs;
  j["tactile"] = sg.tactile;
  json tcs = json::array();
  for (const auto& t : sg.tactileContacts)
    tcs.push_back({{"pad", t.pad}, {"pad_name", t.padName}, {"position", vec3Json(t.position)}, {"normal", vec3Json(t.normal)},
                   {"force", t.force}, {"cells", t.cells}});
  j["tactile_contacts"] = tcs;
  j["epsilon"] = sg.epsilon;
  j["volume"] = sg.volume;
  j["direction"] = {{"lat_deg", sg.direction.latDeg}, {"lon_deg", sg.direction.lonDeg}};
  j["palm_in_view"] = poseJson(sg.palmInView);
  return j.dump();
}

SemanticGrasp fromRecord(const std::string& record, const std::string& context) {
  try {
    const json j = json::parse(record);
    if (j.value("format", "") != "semgrasp-sg") throw std::runtime_error("not a semantic grasp record");
    if (const int version = json_io::wholeNumber(j.at("version"), "version"); version != 1)
      throw std::runtime_error("semantic grasp record version " + std::to_string(version) +
                               " is not supported (this program reads 1)");
    SemanticGrasp sg;
    sg.label = j.at("label").get<std::string>();
    sg.hand = j.at("hand").get<std::string>();
    sg.objectHash = j.at("object_hash").get<std::string>();
    sg.wrist = pose(j.at("wrist"));
    sg.jointNames = j.at("joint_names").get<std::vector<std::string>>();
    sg.joints = j.at("joints").get<std::vector<double>>();
    sg.dofs = j.at("dofs").get<std::vector<double>>();
    if (j.contains("pre_dofs")) sg.preDofs = j.at("pre_dofs").get<std::vector<double>>();
    if (!sg.preDofs.empty() && sg.preDofs.size() != sg.dofs.size()) throw std::runtime_error("pre_dofs and dofs differ in number");
    sg.tactile = j.at("tactile").get<std::vector<double>>();
    if (sg.jointNames.size() != sg.joints.size()) throw std::runtime_error("joint names and values differ in number");
    for (const auto& t : j.at("tactile_contacts")) {
      TactileContact tc;
      tc.pad = json_io::wholeNumber(t.at("pad"), "pad");
      tc.padName = t.at("pad_name").get<std::string>();
      tc.position = vec3(t.at("position"));
      tc.normal = vec3(t.at("normal"));
      tc.force = t.at("force").get<double>();
      tc.cells = json_io::wholeNumber(t.at("cells"), "cells");
      sg.tactileContacts.push_back(tc);
    }
    sg.epsilon = j.at("epsilon").get<double>();
    sg.volume = j.at("volume").get<double>();
    sg.direction = {j.at("direction").at("lat_deg").get<double>(), j.at("direction").at("lon_deg").get<double>()};
    sg.palmInView = pose(j.at("palm_in_view"));
    return sg;
  } catch (const FileError&) {
    throw;
  } catch (const std::exception& e) {
    throw FileError(context, std::string("unreadable semantic grasp: ") + e.what());
  }
}

}  // namespace semgrasp
