#pragma once
// One indexed triangle mesh in metres: the form every object and hand link takes in the core.
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace semgrasp {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;   // metres
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices, counter-clockwise outward

  bool empty() const { return triangles.empty(); }
  Eigen::AlignedBox3d bounds() const;
  double surfaceArea() const;
  // Stable identity of the geometry (FNV-1a over vertex coordinates and indices), 16 hex digits.
  std::string contentHash() const;
  void transform(const Eigen::Isometry3d& pose);
  void scale(double factor);
  void append(const TriangleMesh& other);
};

// A copy turned by yaw about +z (the robot does not know the object's heading).
TriangleMesh yawedMesh(const TriangleMesh& mesh, double yawDeg);

// Checks that a mesh can be used: non-empty, finite, not degenerate, not absurdly large.
// Removes zero-area triangles and unused vertices. Throws FileError naming `label`.
void validateMesh(TriangleMesh& mesh, const std::string& label);

}  // namespace semgrasp
