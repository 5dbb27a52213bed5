#pragma once
// A grasp as SemGrasp stores it outside a map: `semgrasp grasp --json` files, the grasp column of
// the database, the rows a plan or a search stores, the app's preview and the MoveIt export all
// write and read it here ("semgrasp-grasp", version 1). Frames: the object's canonical frame (z up,
// table z = 0); the wrist is the hand's root link in it; the palm frame is wrist * palm_offset and
// the approach axis is the palm's +z. Units: metres, radians, newtons.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/grasp/grasp_outcome.h"
#include "core/mesh/object_model.h"

namespace semgrasp {

inline constexpr const char* kGraspFormat = "semgrasp-grasp";
inline constexpr int kGraspVersion = 1;

// What a reader gets back: enough to redraw, compare and export the grasp.
struct GraspRecord {
  std::string object, objectHash, hand;
  std::string objectSource;  // how to load the object again (ObjectInfo::source); "" in older files
  bool table = true;
  Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
  std::vector<std::string> jointNames;  // the hand's reported joints, in order
  std::vector<double> joints;           // radians, same order
  Eigen::Vector3d approachAxis = Eigen::Vector3d::UnitZ();
  double epsilon = 0.0, volume = 0.0;
  std::optional<bool> constraintOk;  // set by plans and searches
};

// The whole document of an evaluated grasp: the record's keys plus contacts, tactile cells and
// pads, finger stops, start collisions and timings.
std::string graspRecordJson(const GraspWorld& world, const ObjectModel& object, const GraspOutcome& g,
                            const GraspEvalParams& params);

// Reads any version this program knows (version 1). Throws FileError(context, ...) naming what is
// wrong: not JSON, another format, an unknown version, a missing key, a pose that is not a pose.
GraspRecord readGraspRecord(const std::string& text, const std::string& context);

// The record's hand configuration for `hand`: every reported joint must be present by name.
HandState recordState(const GraspRecord& record, const HandModel& hand, const std::string& context);

}  // namespace semgrasp
