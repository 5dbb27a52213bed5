#pragma once
// Whether an object looks the same in a mirror: its side silhouette compared with its own mirror
// image across the plane through its box centre. The side silhouette (the surface projected onto
// the plane of `axis` and z) changes little when the heading is a few degrees off, which is all
// the planner knows of a target's frame.
#include <Eigen/Geometry>

#include "core/mesh/triangle_mesh.h"

namespace semgrasp {

// The share of the silhouette's cells whose mirror image across the box-centre plane normal to
// `axis` (0 x, 1 y) is also silhouette, within one cell; 1 for a mirror-symmetric object. Each
// vertex is taken as `frame * v`. The grid has 48 cells along the silhouette's longer side.
double mirrorAgreement(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, int axis);

// An agreement at or above this is a mirror-symmetric object: scans and tessellation are not exact,
// while a mug's handle leaves 0.79-0.89 (the bundled mugs).
constexpr double kMirrorSymmetric = 0.95;

}  // namespace semgrasp
