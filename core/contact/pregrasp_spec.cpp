#include "core/contact/pregrasp_spec.h"

#include <cmath>

#include "core/common/error.h"
#include "core/contact/auto_grasp.h"
#include "core/contact/grasp_placement.h"

namespace semgrasp {

double approachStartDistance(const Eigen::AlignedBox3d& objectBounds, const Eigen::Vector3d& aim) {
  return 0.5 * objectBounds.diagonal().norm() + kApproachClearM + (aim - objectBounds.center()).norm();
}

PregraspSpec PregraspSpec::onViewSphere(const HandModel& hand, const ViewDirection& direction, const Eigen::Vector3d& aim,
                                        double rollRad, double distance, Eigen::VectorXd dofs) {
  PregraspSpec s;
  s.wrist = wristOnViewSphere(hand, aim, direction, distance, rollRad);  // checks the distance and the direction
  s.dofs = std::move(dofs);
  s.travel = distance;
  return s;
}

PregraspSpec PregraspSpec::backedOff(const HandModel& hand, const Eigen::Isometry3d& palmAtGrasp, double back, double beyond,
                                     Eigen::VectorXd dofs) {
  if (!(back >= 0.0) || !(beyond >= 0.0)) throw InvalidArgument("a pre-grasp backs off and moves in by non-negative distances");
  PregraspSpec s;
  Eigen::Isometry3d palm = palmAtGrasp;
  palm.translation() -= palm.linear().col(2) * back;
  s.wrist = palm * hand.palmFrame().inverse();
  s.dofs = std::move(dofs);
  s.travel = back + beyond;
  return s;
}

HandState PregraspSpec::start(const HandModel& hand) const {
  const Eigen::VectorXd d = dofs.size() == 0 ? Eigen::VectorXd::Zero(static_cast<Eigen::Index>(hand.dofs().size())) : dofs;
  return hand.stateFromDofs(wrist, d);
}

HandState PregraspSpec::moveIn(const GraspWorld& world, bool* touched) const {
  HandState s = start(world.hand());
  bool t = false;
  if (travel > 0.0) approachToContact(world, s, travel, gap, &t);
  if (touched) *touched = t;
  return s;
}

}  // namespace semgrasp
