#include "app/cli/grasp_io.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/cli/output.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/contact/grasp_placement.h"
#include "core/grasp/grasp_scene.h"

namespace semgrasp::cli {

using nlohmann::json;

const std::set<std::string> kPregraspOptions = {"approach", "aim", "distance", "roll", "pose", "spread", "flex", "joints", "mu"};
const std::set<std::string> kPregraspFlags = {"no-table"};

namespace {

std::vector<double> numbers(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    try {
      size_t used = 0;
      out.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw UsageError(what + ": '" + item + "' is not a number");
    }
  }
  for (double v : out)
    if (!std::isfinite(v)) throw InvalidArgument(what + " holds a value that is not finite (NaN or infinity)");
  return out;
}

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

}  // namespace

WorldOptions worldOptions(const Args& args) {
  WorldOptions w;
  w.table = !args.flag("no-table");
  return w;
}

GraspEvalParams graspEvalParams(const Args& args) {
  GraspEvalParams p;
  p.friction = args.number("mu", p.friction);
  if (!(p.friction >= 0) || !std::isfinite(p.friction)) throw InvalidArgument("--mu must be a non-negative number");
  return p;
}

Pregrasp pregraspFromArgs(const Args& args, const HandModel& hand, const ObjectModel& object) {
  Pregrasp pre;
  Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
  std::ostringstream desc;
  if (args.has("pose") == args.has("approach"))
    throw UsageError("give exactly one of --approach LAT,LON and --pose x,y,z,qw,qx,qy,qz");
  if (args.has("pose")) {
    const auto v = numbers(args.str("pose"), "--pose");
    if (v.size() != 7) throw UsageError("--pose takes 7 numbers: x,y,z,qw,qx,qy,qz (metres, unit quaternion)");
    const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-3) throw InvalidArgument("--pose quaternion is not unit length");
    wrist.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    wrist.linear() = q.normalized().toRotationMatrix();
    desc << "wrist pose given";
  } else {
    const auto [lat, lon] = args.pair("approach");
    const Eigen::AlignedBox3d box = object.mesh.bounds();
    const double radius = 0.5 * box.diagonal().norm();
    Eigen::Vector3d aim = box.center();
    if (args.has("aim")) {
      const auto v = numbers(args.str("aim"), "--aim");
      if (v.size() != 3) throw UsageError("--aim takes 3 numbers: x,y,z in metres, object frame");
      aim = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    const double distance = args.number("distance", radius + 0.12 + (aim - box.center()).norm());
    if (!(distance > 0) || !std::isfinite(distance)) throw InvalidArgument("--distance must be a positive number of metres");
    const double rollDeg = args.number("roll", 0.0);
    wrist = wristOnViewSphere(hand, aim, {lat, lon}, distance, rollDeg * M_PI / 180.0);
    pre.moveIn = true;
    pre.maxTravel = distance;
    desc << "approach lat " << lat << " lon " << lon << ", roll " << rollDeg << " deg, palm from " << distance << " m";
    if (args.has("aim")) desc << " aimed at (" << aim.x() << ", " << aim.y() << ", " << aim.z() << ")";
  }
  if (args.has("joints")) {
    if (args.has("spread") || args.has("flex")) throw UsageError("--joints replaces --spread and --flex");
    pre.state = hand.stateFromJoints(wrist, numbers(args.str("joints"), "--joints"));
  } else {
    Eigen::VectorXd dofs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(hand.dofs().size()));
    for (size_t d = 0; d < hand.dofs().size(); ++d) {
      const HandDof& dof = hand.dofs()[d];
      const double v = dof.closes ? args.number("flex", 0.0) : args.number("spread", 0.0);
      if (!std::isfinite(v) || v < dof.lower - 1e-9 || v > dof.upper + 1e-9) {
        std::ostringstream os;
        os << (dof.closes ? "--flex" : "--spread") << " " << v << " rad is outside [" << dof.lower << ", " << dof.upper
           << "]";
        throw InvalidArgument(os.str());
      }
      dofs[static_cast<Eigen::Index>(d)] = v;
    }
    pre.state = hand.stateFromDofs(wrist, dofs);
  }
  hand.validate(pre.state);
  pre.description = desc.str();
  return pre;
}

GraspOutcome runGrasp(const GraspWorld& world, Pregrasp pre, const GraspEvalParams& params) {
  if (pre.moveIn) {
    bool touched = false;
    approachToContact(world, pre.state, pre.maxTravel, params.autoGrasp.contactDistance, &touched);
  }
  return closeAndEvaluate(world, pre.state, params);
}

json graspJson(const GraspWorld& world, const ObjectModel& object, const GraspOutcome& g,
               const GraspEvalParams& params) {
  const HandModel& hand = world.hand();
  json j;
  j["format"] = "semgrasp-grasp";
  j["version"] = 1;
  j["units"] = "metres, radians, newtons";
  j["frames"] =
      "object frame (canonical, z up, table z = 0); wrist = hand root link in the object frame; palm frame = wrist * "
      "palm_offset, approach axis = palm +z; tactile contacts in the hand root frame";
  j["object"] = object.info.name;
  j["object_hash"] = object.mesh.contentHash();
  j["hand"] = hand.name();
  j["table"] = world.options().table;
  const Eigen::Quaterniond q(g.grasp.state.wrist.linear());
  j["wrist"] = {{"position", vec(g.grasp.state.wrist.translation())}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
  const Eigen::Isometry3d palm = palmPose(hand, g.grasp.state);
  j["approach_axis"] = vec(palm.linear().col(2));
  j["palm_position"] = vec(palm.translation());
  json joints = json::object();
  for (int ji : hand.reportedJoints())
    joints[hand.joints()[static_cast<size_t>(ji)].name] = g.grasp.state.joints[hand.joints()[static_cast<size_t>(ji)].stateIndex];
  j["joints"] = joints;
  j["joint_order"] = json::array();
  for (int ji : hand.reportedJoints()) j["joint_order"].push_back(hand.joints()[static_cast<size_t>(ji)].name);
  json contacts = json::array();
  for (const Contact& c : g.grasp.contacts)
    contacts.push_back({{"position", vec(c.position)}, {"normal", vec(c.normal)}, {"link", c.linkName}, {"gap", c.gap}});
  j["contacts"] = contacts;
  j["table_contacts"] = g.grasp.tableContacts.size();
  j["tactile"] = g.tactile;
  json pads = json::array();
  for (const TactilePad& p : hand.tactilePads()) pads.push_back({{"name", p.name}, {"first", p.firstCell}, {"count", p.cellCount}});
  j["tactile_pads"] = pads;
  json tcs = json::array();
  for (const TactileContact& t : g.tactileContacts)
    tcs.push_back({{"pad", t.padName}, {"position", vec(t.position)}, {"normal", vec(t.normal)}, {"force", t.force}, {"cells", t.cells}});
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

StoredGraspPose readGraspJson(const std::string& path, const HandModel& hand) {
  json j;
  try {
    j = json::parse(readFileBytes(path));
  } catch (const FileError&) {
    throw;
  } catch (const std::exception& e) {
    throw FileError(path, std::string("not valid JSON: ") + e.what());
  }
  try {
    if (j.value("format", "") != "semgrasp-grasp") throw std::runtime_error("not a grasp file from semgrasp grasp --json");
    if (j.at("version").get<int>() != 1) throw std::runtime_error("grasp file version is not 1");
    StoredGraspPose s;
    s.object = j.at("object").get<std::string>();
    s.table = j.value("table", true);
    const auto& p = j.at("wrist").at("position");
    const auto& q = j.at("wrist").at("quaternion_wxyz");
    Eigen::Isometry3d w = Eigen::Isometry3d::Identity();
    w.translation() = Eigen::Vector3d(p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>());
    w.linear() = Eigen::Quaterniond(q.at(0).get<double>(), q.at(1).get<double>(), q.at(2).get<double>(), q.at(3).get<double>())
                     .normalized()
                     .toRotationMatrix();
    std::vector<double> values;
    for (int ji : hand.reportedJoints()) values.push_back(j.at("joints").at(hand.joints()[static_cast<size_t>(ji)].name).get<double>());
    s.state = hand.stateFromJoints(w, values);
    return s;
  } catch (const std::exception& e) {
    throw FileError(path, e.what());
  }
}

void saveGraspImage(const GraspWorld& world, const GraspOutcome& g, const std::string& path, int width, int height) {
  const Scene scene = graspScene(world, g.grasp.state, g.grasp.contacts, g.tactile);
  const Camera cam = frameScene(scene, graspViewDirection(scene), width, height);
  RgbImage img = renderScene(scene, cam);
  char line[160];
  std::snprintf(line, sizeof line, "EPS %.4f  VOL %.3g  CONTACTS %zu", g.quality.epsilon, g.quality.volume,
                g.grasp.contacts.size());
  img.drawText(10, 10, line, 2, 20, 20, 20);
  img.savePng(path);
}

void printGrasp(const GraspWorld& world, const GraspOutcome& g) {
  const HandModel& hand = world.hand();
  std::printf("joints (rad):");
  for (int ji : hand.reportedJoints())
    std::printf(" %s %.3f", hand.joints()[static_cast<size_t>(ji)].name.c_str(),
                g.grasp.state.joints[hand.joints()[static_cast<size_t>(ji)].stateIndex]);
  std::printf("\n");
  for (const FingerOutcome& f : g.grasp.fingers) std::printf("  %s stopped by %s (%d steps)\n", f.dof.c_str(), f.stoppedBy.c_str(), f.steps);
  if (!g.grasp.startCollisions.empty()) {
    std::printf("start pose collides:");
    for (size_t i = 0; i < g.grasp.startCollisions.size(); ++i)
      std::printf(" %s (%s)", g.grasp.startCollisions[i].c_str(), g.grasp.startObstacles[i].c_str());
    std::printf("\n");
  }
  std::printf("contacts: %zu on the object, %zu on the table\n", g.grasp.contacts.size(), g.grasp.tableContacts.size());
  for (const Contact& c : g.grasp.contacts)
    std::printf("  %-18s at (%.4f, %.4f, %.4f) normal (%.2f, %.2f, %.2f) gap %.2f mm\n", c.linkName.c_str(), c.position.x(),
                c.position.y(), c.position.z(), c.normal.x(), c.normal.y(), c.normal.z(), c.gap * 1e3);
  for (const TactilePad& p : hand.tactilePads()) {
    int active = 0;
    double total = 0;
    for (int i = 0; i < p.cellCount; ++i) {
      const double f = g.tactile[static_cast<size_t>(p.firstCell + i)];
      active += f > 0;
      total += f;
    }
    std::printf("tactile %-12s %2d of %d cells active, %.2f N\n", p.name.c_str(), active, p.cellCount, total);
  }
  std::printf("epsilon %.6f  volume %.6g%s%s\n", g.quality.epsilon, g.quality.volume, g.quality.reason.empty() ? "" : "  -- ",
              g.quality.reason.c_str());
  std::printf("time %.1f ms (auto-grasp %.1f, tactile %.2f, quality %.2f)\n", g.seconds * 1e3, g.graspSeconds * 1e3,
              g.tactileSeconds * 1e3, g.qualitySeconds * 1e3);
}

}  // namespace semgrasp::cli
