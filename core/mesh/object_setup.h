#pragma once
// Turning a bare mesh file into an object: a person states its class, its scale and its upright
// rotation, the mesh is re-canonicalised, and saveObject writes it as an object directory that
// loadObject reopens with the same canonical mesh and content hash (so maps built on it find it).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/mesh/object_model.h"

namespace semgrasp {

struct ObjectSetup {
  std::string name;         // the object's id and directory name: [A-Za-z0-9_.-]+
  std::string objectClass;  // "" (unknown) or one of taskClasses() (core/vocabulary)
  double scale = 1.0;       // file units -> metres
  Eigen::Vector3d rpyDeg = Eigen::Vector3d::Zero();  // file axes -> canonical, as rotationFromRpyDeg
};

// Whether `name` can be a directory name on its own: non-empty, [A-Za-z0-9_.-], not "." or "..".
bool isSafeObjectName(const std::string& name);

// Roll, pitch, yaw in degrees with rotationFromRpyDeg(rpy) == r: bitwise when a short decimal
// (up to 12 places) does it, so typed angles come back as typed, else to rounding. At pitch
// +-90 degrees roll and yaw share an axis and roll is 0.
Eigen::Vector3d rpyDegFromRotation(const Eigen::Matrix3d& r);

// Loads `meshPath` with setup.scale, turns it by setup.rpyDeg and makes it canonical; role and
// attribution are empty, parts none. Throws InvalidArgument (naming the file) for a bad setup,
// FileError for a mesh that cannot be read.
ObjectModel setUpObject(const std::string& meshPath, const ObjectSetup& setup);

// Writes dir/<name>/object.json (format "semgrasp-object" version 1) and a copy of the mesh file
// beside it, each atomically, then reloads it to check that loadObject gives the same content
// hash. A directory already holding another object (another content hash, or anything that is
// not a readable object) is only replaced when `overwrite`. Throws InvalidArgument / FileError.
void saveObject(const ObjectModel& object, const std::string& dir, bool overwrite = false);

// The one path from metadata to canonical mesh, shared by loadObject and setUpObject (defined in
// object_model.cpp): loads info.meshPath scaled by info.scale, turns it by info.rotation, makes
// it canonical, and sets info.translation and the content hash.
ObjectModel canonicalObject(ObjectInfo info);

}  // namespace semgrasp
