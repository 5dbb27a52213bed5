#pragma once
// A semantic grasp SG = <label, kinematics, tactile> (SPEC step 3), as stored in a map entry's
// bag. Kinematics: the wrist pose in the source object's frame and the joint values; tactile: the
// 96 readings and the contacts derived from them in the hand frame. The record is JSON
// ("semgrasp-sg", version 1) inside the map file.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/grasp/grasp_outcome.h"
#include "core/map/affordance_map.h"

namespace semgrasp {

struct SemanticGrasp {
  std::string label;
  std::string hand;        // hand model name
  std::string objectHash;  // content hash of the object it was authored on
  Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();  // object-from-root-link
  std::vector<std::string> jointNames;                      // the hand's reported joints
  std::vector<double> joints;                               // radians, same order
  std::vector<double> dofs;                                 // DOF values (spread, flexions)
  std::vector<double> preDofs;                              // the pre-grasp it closed from (may be empty)
  std::vector<double> tactile;                              // newtons, the hand's cell order
  std::vector<TactileContact> tactileContacts;              // hand frame
  double epsilon = 0.0;
  double volume = 0.0;
  // The palm frame relative to the view frame of the entry's direction (view rotation at the
  // bounding-box centre): how the exemplar is re-placed on another object of the class.
  ViewDirection direction;
  Eigen::Isometry3d palmInView = Eigen::Isometry3d::Identity();
};

// From a closed, evaluated grasp on the map's object.
SemanticGrasp makeSemanticGrasp(const std::string& label, const GraspWorld& world, const GraspOutcome& g,
                                const std::string& objectHash, const ViewDirection& entryDirection);

std::string toRecord(const SemanticGrasp& sg);
// Throws FileError(context, ...) when the record is not a readable semantic grasp.
SemanticGrasp fromRecord(const std::string& record, const std::string& context);

// The entry whose direction is nearest (by angle) to `unitDir` (centre -> palm).
size_t nearestEntry(const AffordanceMap& map, const Eigen::Vector3d& unitDir);

// The view frame of a direction: viewRotation at `centre` (translation 0 at the centre).
Eigen::Isometry3d viewFrame(const ViewDirection& dir, const Eigen::Vector3d& centre);

}  // namespace semgrasp
