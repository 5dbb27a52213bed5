#pragma once
// An object of a class (mug, phone, handle, drill, ...) in its class's canonical frame:
// +z up, resting on z = 0, bounding-box centre on the z axis, heading by class convention
// (see models/objects/README.md). Loaded from models/objects/<name>/object.json or a bare mesh.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace semgrasp {

// A named part of the object (handle, body, opening, grip, ...): an axis-aligned box in the
// canonical frame, metres. Used to check task constraints independently of any planner.
struct PartRegion {
  std::string name;
  Eigen::AlignedBox3d box;
};

struct ObjectInfo {
  std::string name;         // unique id, e.g. "ycb_025_mug"
  std::string objectClass;  // "mug", "phone", "handle", "drill", or "" if unknown
  std::string role;         // "source", "target" or "" (bare meshes)
  std::string meshPath;     // resolved path of the mesh file
  std::string source;       // how loadObject finds it again: a bundled or own object's name, else the absolute path
  std::string attribution;  // where the geometry came from
  double scale = 1.0;       // file units -> metres
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // file axes -> canonical axes
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // applied after rotation (computed)
  std::vector<PartRegion> parts;
};

struct ObjectModel {
  ObjectInfo info;
  TriangleMesh mesh;  // canonical frame, metres

  // The object's identity, the one hash: its canonical mesh's (TriangleMesh::contentHash), which
  // a map records as the mesh it was built on. Computed, never stored, so it cannot go stale.
  std::string contentHash() const { return mesh.contentHash(); }

  const PartRegion* part(const std::string& name) const;
};

// Rotates the mesh, then translates it so it rests on z = 0 with its bounding-box centre on z.
// Returns the translation applied after the rotation.
Eigen::Vector3d makeCanonical(TriangleMesh& mesh, const Eigen::Matrix3d& rotation);

// `nameOrPath`: a directory under `modelsDir` (holding object.json), else one of the person's own
// objects (userModelsDir(), as the app saves them), a path to an object.json or its directory, or
// a bare mesh file (then metres and already canonical: no transform).
ObjectModel loadObject(const std::string& nameOrPath, const std::string& modelsDir);

// Where the app keeps a person's own objects (objects/NAME/object.json below it): the XDG data
// folder's SemGrasp/SemGrasp ($XDG_DATA_HOME, else ~/.local/share), as Qt's AppDataLocation is.
std::string userModelsDir();

// Names of the bundled objects (directories of modelsDir/objects with an object.json), sorted.
std::vector<std::string> listObjects(const std::string& modelsDir);

// The models directory: $SEMGRASP_MODELS if set, else the source tree's models/ (compile time).
std::string defaultModelsDir();

// Rotation from roll, pitch, yaw in degrees: R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d rotationFromRpyDeg(const Eigen::Vector3d& rpyDeg);

// Roll, pitch, yaw in radians with R = Rz(yaw) * Ry(pitch) * Rx(roll); at pitch +-90 degrees
// roll and yaw share an axis and roll is 0.
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r);

}  // namespace semgrasp
