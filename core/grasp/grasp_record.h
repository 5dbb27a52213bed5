#pragma once
// The one stored grasp ("semgrasp-grasp", version 2). `semgrasp grasp --json` files, the grasp
// column of the database, the rows a plan or a search stores, the app's preview, the MoveIt
// export and the bags of a map's entries all write and read it here. A grasp in a map's bag is
// the same record with its semantic part set (label, map placement, DOFs). The reader also takes
// the records written before: "semgrasp-grasp" version 1 and the maps' "semgrasp-sg" version 1
// (docs/formats.md says what each gives). Frames: the object's canonical frame (z up, table
// z = 0); the wrist is the hand's root link in it; the palm frame is wrist * palm_offset and the
// approach axis is the palm's +z; tactile contacts are in the root-link frame. Units: metres,
// radians, newtons.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/common/stored_pose.h"
#include "core/geometry/view_sphere.h"
#include "core/grasp/grasp_outcome.h"
#include "core/mesh/object_model.h"

namespace semgrasp {

inline constexpr const char* kGraspFormat = "semgrasp-grasp";
inline constexpr int kGraspVersion = 2;

// Where a semantic grasp sits in its map: its entry's direction, and the palm frame in that
// direction's view frame (viewFrame, core/semantic), which is how the grasp is re-placed on
// another object of the class.
struct MapPlacement {
  ViewDirection direction;
  StoredPose palmInView;
};

struct GraspRecord {
  std::string object, objectHash, hand;
  std::string objectSource;  // how to load the object again (ObjectInfo::source); "" when not known
  bool table = true;
  StoredPose wrist;                     // the poses as the record holds them (stored_pose.h)
  std::vector<std::string> jointNames;  // the hand's reported joints, in the order the record lists them
  std::vector<double> joints;           // radians, same order; a hand takes them by name (recordState)
  Eigen::Vector3d approachAxis = Eigen::Vector3d::UnitZ();  // the palm's +z in the object frame
  std::vector<double> tactile;                  // newtons, in the cell order of the hand; empty: not recorded
  std::vector<TactileContact> tactileContacts;  // hand frame; by pad name (pad -1 until inHandOrder)
  double epsilon = 0.0, volume = 0.0;
  std::optional<bool> constraintOk;  // set by plans and searches
  // A semantic grasp (SPEC step 3), as a map's bag holds it:
  std::string label;  // its task; "" for a grasp outside a map
  std::optional<MapPlacement> placement;
  std::vector<double> dofs;     // the closed grasp's DOF values, in the order of the hand's DOFs
  std::vector<double> preDofs;  // the pre-grasp it closed from, same order (may be empty)
};

// The record of a closed, evaluated grasp (no semantic part).
GraspRecord makeGraspRecord(const GraspWorld& world, const ObjectModel& object, const GraspOutcome& g);

// The record as JSON text (the current version): the only writer of the record's keys.
std::string writeGraspRecord(const GraspRecord& record);

// The whole document of an evaluated grasp: the record's keys plus contacts, tactile cells and
// pads, finger stops, start collisions and timings.
std::string graspRecordJson(const GraspWorld& world, const ObjectModel& object, const GraspOutcome& g,
                            const GraspEvalParams& params);

// Reads every version this program knows (semgrasp-grasp 1 and 2, semgrasp-sg 1). Throws
// FileError(context, ...) naming what is wrong: not JSON, another format, an unknown version, a
// missing key, a number that is not one, a pose that is not a pose.
GraspRecord readGraspRecord(const std::string& text, const std::string& context);

// The record's hand configuration for `hand`: every reported joint is taken by name. Throws
// FileError(context, ...) naming a joint the record lacks or a value outside its limits.
HandState recordState(const GraspRecord& record, const HandModel& hand, const std::string& context);

// The record with its joints in `hand`'s reported order (each taken by name) and its tactile
// contacts' pad indices set from their names, after checking that it was recorded with this
// hand: the same hand name, one DOF value per DOF and one reading per cell. The planner uses
// its exemplars so. Throws FileError(context, ...) naming the first thing that does not fit.
GraspRecord inHandOrder(const GraspRecord& record, const HandModel& hand, const std::string& context);

}  // namespace semgrasp
