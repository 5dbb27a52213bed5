#include "core/contact/view_sphere_approach.h"

#include "core/contact/auto_grasp.h"
#include "core/contact/grasp_placement.h"

namespace semgrasp {

double approachStartDistance(const Eigen::AlignedBox3d& objectBounds, const Eigen::Vector3d& aim) {
  return 0.5 * objectBounds.diagonal().norm() + kApproachClearM + (aim - objectBounds.center()).norm();
}

HandState approachFromViewSphere(const GraspWorld& world, const ViewSphereApproach& a, const Eigen::VectorXd& dofs,
                                 double gap, bool* touched) {
  const HandModel& hand = world.hand();
  HandState s = hand.stateFromDofs(wristOnViewSphere(hand, a.aim, a.direction, a.distance, a.rollRad), dofs);
  bool t = false;
  approachToContact(world, s, a.distance, gap, &t);
  if (touched) *touched = t;
  return s;
}

}  // namespace semgrasp
