#pragma once
// Small operations and checks on triangle meshes that the procedural builders share: welding
// coincident vertices, and the closedness / orientation checks their tests rely on.
#include <Eigen/Geometry>

#include "core/mesh/triangle_mesh.h"

namespace semgrasp::shapes {

// Merges vertices with bit-identical coordinates (the builders compute shared seam vertices
// with the same arithmetic, so exact equality is enough) and drops triangles that collapse.
void weldVertices(TriangleMesh& mesh);

// Volume enclosed by the surface (divergence theorem). Positive when a closed mesh's triangles
// are counter-clockwise seen from outside.
double signedVolume(const TriangleMesh& mesh);

// Directed edges (a -> b) of the mesh that are not matched by exactly one opposite edge
// (b -> a). Zero means closed, two-manifold along every edge and consistently oriented.
size_t unmatchedEdgeCount(const TriangleMesh& mesh);
inline bool isClosed(const TriangleMesh& mesh) { return unmatchedEdgeCount(mesh) == 0; }

// A copy of `mesh` moved by `pose`.
TriangleMesh transformed(TriangleMesh mesh, const Eigen::Isometry3d& pose);

// Pose helpers for placing pieces: a translation, and a rotation about a unit axis (radians).
Eigen::Isometry3d translation(const Eigen::Vector3d& t);
Eigen::Isometry3d rotation(const Eigen::Vector3d& axis, double angleRad);

}  // namespace semgrasp::shapes
