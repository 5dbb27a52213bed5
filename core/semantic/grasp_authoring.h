#pragma once
// Authoring one semantic grasp into a map, shared by `semgrasp author` and the app: the checks a
// grasp must pass (stable, starting free of collisions, fitting its task when the label is one of
// the class's tasks) and, when it passes, the record added to the bag of the map entry nearest
// its approach direction.
#include <string>

#include "core/grasp/grasp_outcome.h"
#include "core/map/affordance_map.h"
#include "core/mesh/object_model.h"

namespace semgrasp {

// Labels are 1-64 characters of [a-z0-9_-]; throws InvalidArgument saying so.
void checkGraspLabel(const std::string& label);

struct AuthoredGrasp {
  bool ok = false;
  std::string reason;      // why not, when !ok
  std::string constraint;  // the task check's detail, when the label is a task of the class
  size_t entry = 0;        // where it went (or would go)
  size_t index = 0;        // its position in that bag
};

// `pregrasp`: the state the grasp closed from (recorded so the planner closes from the same
// preshape). Leaves the map untouched unless the result is ok.
AuthoredGrasp authorGrasp(AffordanceMap& map, const ObjectModel& object, const GraspWorld& world, const GraspOutcome& grasp,
                          const HandState& pregrasp, const std::string& label);

}  // namespace semgrasp
