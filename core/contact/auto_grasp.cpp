// autoGrasp (auto_grasp.h): the start collisions, every closing DOF closed in turn
// (finger_closing.cpp), then the contacts found (contact_detection.cpp). The approach is in
// hand_approach.cpp.
#include "core/contact/auto_grasp.h"

#include <chrono>

#include "core/contact/finger_closing.h"

namespace semgrasp {

GraspResult autoGrasp(const GraspWorld& world, const HandState& pregrasp, const AutoGraspParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  const HandModel& hand = world.hand();
  hand.validate(pregrasp);
  GraspResult r;
  r.state = pregrasp;
  r.startCollisions = world.collidingLinks(pregrasp);
  const auto startPoses = hand.linkPoses(pregrasp);
  for (const std::string& name : r.startCollisions) {
    const int l = hand.linkIndex(name);
    r.startObstacles.push_back(world.linkBelowTable(l, startPoses[static_cast<size_t>(l)]) ? "table" : "object");
  }
  for (const HandDof& dof : hand.dofs())
    if (dof.closes) r.fingers.push_back(contact::closeDof(world, r.state, dof, params, r.startCollisions));
  r.contacts = findContacts(world, r.state, params, &r.tableContacts);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace semgrasp
