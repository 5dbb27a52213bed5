#pragma once
// How far a mesh's surface reaches along one axis inside a slab: the box `slab` with its range on
// `axis` ignored. Triangles are clipped to the slab, so a long bar whose vertices lie only at its
// ends and on its faces counts in full. Used to find where a part (a grip) ends on an object.
#include <Eigen/Geometry>
#include <optional>

#include "core/mesh/triangle_mesh.h"

namespace semgrasp {

struct Extent {
  double min = 0.0, max = 0.0;
};

// The extent along `axis` (0 x, 1 y, 2 z) of the surface inside `slab` on the other two axes,
// each vertex taken as `frame * v`; none when no surface is there.
std::optional<Extent> surfaceExtent(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, const Eigen::AlignedBox3d& slab,
                                    int axis);

// The bounding box of the surface clipped to `box` on all three axes; none when no surface is in it.
std::optional<Eigen::AlignedBox3d> surfaceBox(const TriangleMesh& mesh, const Eigen::Isometry3d& frame,
                                              const Eigen::AlignedBox3d& box);

}  // namespace semgrasp
