#pragma once
// A semantic grasp SG = <label, kinematics, tactile> (SPEC step 3), as stored in a map entry's
// bag: the one grasp record (core/grasp/grasp_record.h) with its semantic part set. Kinematics:
// the wrist pose in the source object's frame and the joint values; tactile: the 96 readings and
// the contacts derived from them in the hand frame.
#include <Eigen/Geometry>
#include <string>

#include "core/grasp/grasp_record.h"
#include "core/map/affordance_map.h"

namespace semgrasp {

// From a closed, evaluated grasp on the map's object, for the entry of `entryDirection`.
GraspRecord makeSemanticGrasp(const std::string& label, const GraspWorld& world, const ObjectModel& object,
                              const GraspOutcome& g, const ViewDirection& entryDirection);

// The entry whose direction is nearest (by angle) to `unitDir` (centre -> palm).
size_t nearestEntry(const AffordanceMap& map, const Eigen::Vector3d& unitDir);

// The view frame of a direction: viewRotation at `centre` (translation 0 at the centre).
Eigen::Isometry3d viewFrame(const ViewDirection& dir, const Eigen::Vector3d& centre);

}  // namespace semgrasp
