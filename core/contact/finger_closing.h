#pragma once
// Internal to core/contact (not a public header): closing one finger of the hand (one closing
// DOF) from its current joint values, as auto_grasp.h describes: steps bounded by how far any
// point of a moving link can travel, checked for collision, the first touch bisected; breakaway
// hands the motion to the distal joint when the proximal link stops.
#include <string>
#include <vector>

#include "core/contact/auto_grasp.h"

namespace semgrasp::contact {

// Closes `dof` in `s` (its joints only) until it stops; a finger with a link in startCollisions
// does not move.
FingerOutcome closeDof(const GraspWorld& world, HandState& s, const HandDof& dof, const AutoGraspParams& p,
                       const std::vector<std::string>& startCollisions);

}  // namespace semgrasp::contact
