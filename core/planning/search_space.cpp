// The search's state space (search_space.h): what an 8-D state is as a hand state, whether it
// collides, and backing a colliding state off along its approach.
#include "core/planning/search_space.h"

namespace semgrasp::planner {

namespace {
constexpr double kBackOffStepM = 0.005;  // a colliding state backs off along its approach by this much at a time
}  // namespace

HandState Search::stateOf(const Vec8& x, bool closedPosture) const {
  Eigen::Isometry3d off = Eigen::Isometry3d::Identity();
  off.translate(Eigen::Vector3d(x[5], x[6], x[7]));
  off.rotate(Eigen::AngleAxisd(x[4], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(x[3], Eigen::Vector3d::UnitY()) *
             Eigen::AngleAxisd(x[2], Eigen::Vector3d::UnitX()));
  Eigen::VectorXd dofs(static_cast<Eigen::Index>(hand.dofs().size()));
  for (size_t d = 0; d < hand.dofs().size(); ++d)
    dofs[static_cast<Eigen::Index>(d)] = hand.dofs()[d].closes ? (closedPosture ? exemplar.dofs[d] : preshape(d)) + x[1]
                                                               : exemplar.dofs[d] + x[0];
  return hand.stateFromDofs(startPalm * off * hand.palmFrame().inverse(), dofs);
}

bool Search::collides(const HandState& s) const {
  const auto poses = hand.linkPoses(s);
  for (size_t l = 0; l < poses.size(); ++l)
    if (world.linkTouches(static_cast<int>(l), poses[l])) return true;
  return false;
}

bool Search::backOff(Vec8& y, HandState& sy) const {
  while (y[7] - kBackOffStepM >= -range[7]) {
    y[7] -= kBackOffStepM;
    sy = stateOf(y);
    if (!collides(sy)) return true;
  }
  return false;
}

}  // namespace semgrasp::planner
