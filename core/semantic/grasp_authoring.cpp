#include "core/semantic/grasp_authoring.h"

#include <algorithm>
#include <cctype>

#include "core/common/error.h"
#include "core/contact/grasp_placement.h"
#include "core/grasp/task_constraints.h"
#include "core/map/map_source.h"
#include "core/semantic/semantic_grasp.h"

namespace semgrasp {

void checkGraspLabel(const std::string& label) {
  if (label.empty() || label.size() > 64) throw InvalidArgument("a grasp label must be 1 to 64 characters");
  for (char c : label)
    if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
      throw InvalidArgument("grasp label '" + label + "': use lower-case letters, digits, '-' and '_' (e.g. pour-water)");
}

AuthoredGrasp authorGrasp(AffordanceMap& map, const ObjectModel& object, const GraspWorld& world, const GraspOutcome& g,
                          const HandState& pregrasp, const std::string& label) {
  checkGraspLabel(label);
  if (const std::string why = notBuiltOn(map.meta, object); !why.empty()) throw InvalidArgument("the map " + why);
  AuthoredGrasp out;
  const HandModel& hand = world.hand();
  const Eigen::Vector3d towardPalm = -palmPose(hand, g.grasp.state).linear().col(2);
  out.entry = nearestEntry(map, towardPalm);
  if (!g.grasp.startCollisions.empty()) {
    out.reason = "the hand starts in collision (" + g.grasp.startCollisions.front() + ")";
    return out;
  }
  if (!(g.quality.epsilon > 0.0)) {
    out.reason = "the grasp is not stable (" + (g.quality.reason.empty() ? std::string("epsilon 0") : g.quality.reason) + ")";
    return out;
  }
  const auto tasks = tasksOfClass(object.info.objectClass);
  if (std::find(tasks.begin(), tasks.end(), label) != tasks.end()) {
    const ConstraintCheck c = checkTaskConstraint(label, object, hand, g.grasp.state, g.grasp.contacts);
    out.constraint = c.detail;
    if (!c.ok) {
      out.reason = "the grasp does not fit the task " + label + " (" + c.detail + ")";
      return out;
    }
  }
  GraspRecord sg = makeSemanticGrasp(label, world, object, g, map.entries[out.entry].direction);
  const Eigen::VectorXd pre = hand.dofsOf(pregrasp);
  sg.preDofs.assign(pre.data(), pre.data() + pre.size());
  map.entries[out.entry].grasps.push_back(std::move(sg));
  out.index = map.entries[out.entry].grasps.size() - 1;
  out.ok = true;
  return out;
}

}  // namespace semgrasp
