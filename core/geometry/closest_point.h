#pragma once
// Closest point on a triangle (Ericson, Real-Time Collision Detection, 5.1.5) and a brute-force
// closest point on a small mesh, for load-time work such as snapping tactile cells to a link.
#include <Eigen/Core>

#include "core/mesh/triangle_mesh.h"

namespace semgrasp {

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c);

struct MeshPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d faceNormal = Eigen::Vector3d::UnitZ();  // unit, from the triangle's winding
  int triangle = -1;
  double distance = 0.0;
};

// Linear in the triangle count: meant for meshes of a few thousand triangles, not per-step queries.
MeshPoint closestPointOnMesh(const TriangleMesh& mesh, const Eigen::Vector3d& p);

}  // namespace semgrasp
