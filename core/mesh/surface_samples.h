#pragma once
// Points spread evenly over a mesh's surface by area (not by vertex: a scan's vertices crowd where
// it was scanned closely, a generated mesh's where it curves), seeded, so the same mesh and seed
// give the same points. Used where two surfaces are compared point by point (part_registration.h).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace semgrasp {

// `count` points on the surface, each triangle drawn with probability proportional to its area
// and the point uniform on it. Empty for an empty mesh or a count of 0.
std::vector<Eigen::Vector3d> surfaceSamples(const TriangleMesh& mesh, int count, std::uint64_t seed);

}  // namespace semgrasp
