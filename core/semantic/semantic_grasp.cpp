#include "core/semantic/semantic_grasp.h"

#include <limits>

#include "core/contact/grasp_placement.h"

namespace semgrasp {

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

GraspRecord makeSemanticGrasp(const std::string& label, const GraspWorld& world, const ObjectModel& object,
                              const GraspOutcome& g, const ViewDirection& entryDirection) {
  const HandModel& hand = world.hand();
  GraspRecord sg = makeGraspRecord(world, object, g);
  sg.label = label;
  const Eigen::VectorXd d = hand.dofsOf(g.grasp.state);
  sg.dofs.assign(d.data(), d.data() + d.size());
  sg.placement = MapPlacement{
      .direction = entryDirection,
      .palmInView =
          StoredPose::of(viewFrame(entryDirection, world.object().mesh().bounds().center()).inverse() * palmPose(hand, g.grasp.state))};
  return sg;
}

}  // namespace semgrasp
