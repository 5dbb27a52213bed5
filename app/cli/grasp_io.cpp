#include "app/cli/grasp_io.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/cli/output.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/figures.h"
#include "core/contact/grasp_placement.h"
#include "core/contact/pregrasp_spec.h"
#include "core/grasp/grasp_record.h"

namespace semgrasp::cli {

using nlohmann::json;

Option frictionOption() {
  return {"mu", "MU", numberText(GraspEvalParams{}.friction), "Coulomb friction coefficient of every hand-object contact"};
}

Options pregraspOptions() {
  return {Option("approach", "LAT,LON", "", "palm on the view sphere (degrees), moved in along its axis until the hand touches", true)
              .inGroup("wrist"),
          Option("aim", "X,Y,Z", "the bounding-box centre", "where the approach axis points (metres, object frame)").under("approach"),
          Option("distance", "M", "clear of the object", "how far from the aim point the palm starts (metres)").under("approach"),
          Option("roll", "DEG", "0", "turn of the palm about the approach axis").under("approach"),
          Option("pose", "x,y,z,qw,qx,qy,qz", "", "wrist (hand root link) pose in the object frame, used as is", true)
              .inGroup("wrist"),
          {"spread", "RAD", "0", "finger spread before closing"},
          {"flex", "RAD", "0", "finger flexion before closing"},
          {"joints", "s,f1p,f1d,f2p,f2d,f3p,f3d", "", "every joint before closing (radians); replaces --spread and --flex"},
          frictionOption(),
          {"no-table", "", "", "no table: the object floats instead of standing on z = 0"}};
}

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
  if (args.has("pose")) {  // else --approach: Args saw to exactly one of them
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
    Eigen::Vector3d aim = box.center();
    if (args.has("aim")) {
      const auto v = numbers(args.str("aim"), "--aim");
      if (v.size() != 3) throw UsageError("--aim takes 3 numbers: x,y,z in metres, object frame");
      aim = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    const double distance = args.number("distance", approachStartDistance(box, aim));
    if (!(distance > 0) || !std::isfinite(distance)) throw InvalidArgument("--distance must be a positive number of metres");
    const double rollDeg = args.number("roll", 0.0);
    const PregraspSpec spec = PregraspSpec::onViewSphere(hand, {lat, lon}, aim, rollDeg * M_PI / 180.0, distance, {});
    wrist = spec.wrist;
    pre.travel = spec.travel;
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
  if (pre.travel > 0.0) approachToContact(world, pre.state, pre.travel, kContactGapM, nullptr);  // as PregraspSpec::moveIn
  return closeAndEvaluate(world, pre.state, params);
}

json graspJson(const GraspWorld& world, const ObjectModel& object, const GraspOutcome& g,
               const GraspEvalParams& params) {
  return json::parse(graspRecordJson(world, object, g, params));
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
  std::printf("epsilon %s  volume %.6g%s%s\n", fixedFigure(g.quality.epsilon, 6).c_str(), g.quality.volume, g.quality.reason.empty() ? "" : "  -- ",
              g.quality.reason.c_str());
  std::printf("time %.1f ms (auto-grasp %.1f, tactile %.2f, quality %.2f)\n", g.seconds * 1e3, g.graspSeconds * 1e3,
              g.tactileSeconds * 1e3, g.qualitySeconds * 1e3);
}

}  // namespace semgrasp::cli
