#pragma once
// Where an object's solid is inside a box: the mean of the grid points in the box that lie inside
// the mesh. A part region carried over by proportions may hold empty space (a bar's box mapped
// from a lever's, sized for the lever's curled tip); the solid inside it is where the part is.
#include <Eigen/Geometry>
#include <optional>

#include "core/geometry/mesh_query.h"

namespace semgrasp {

// The centroid, in the box's frame, of the solid inside `box` (`worldFromBox` places the box on
// the mesh), sampled on a grid of `cells`^3 points; none when no point is inside.
std::optional<Eigen::Vector3d> solidCentroidIn(const MeshQuery& mesh, const Eigen::Isometry3d& worldFromBox,
                                               const Eigen::AlignedBox3d& box, int cells = 12);

}  // namespace semgrasp
