#pragma once
// The geometric tests behind the task checks (core/grasp/task_constraints.h), exposed so the
// tests can reach them; defined in task_constraints.cpp.
#include <Eigen/Geometry>
#include <array>

namespace semgrasp::internal {

using Triangle = std::array<Eigen::Vector3d, 3>;

// True when the triangle (its surface, edges included) and the box overlap: a separating-axis
// test on the box's three face normals, the triangle's normal, and the nine cross products of
// a triangle edge with a box axis. Touching counts as overlapping.
bool triangleOverlapsBox(const Triangle& tri, const Eigen::AlignedBox3d& box);

// Whether and how far the triangle reaches into a vertical prism: `footprint`'s box from its
// bottom face upward without limit (its max z is ignored). `overlaps` by the test above on the
// prism cut just above the triangle. The depth is 0 when apart; else how far the triangle would
// have to move sideways to leave (the prism has no top, and below its bottom is the object):
// the penetration, seen from above, of its part above the bottom into the footprint, metres.
double trianglePrismDepth(const Triangle& tri, const Eigen::AlignedBox3d& footprint, bool* overlaps);

// The same for a round opening: the column over the ellipse inscribed in `footprint`'s box (its
// axes the box's half sizes), from its bottom upward. The triangle's part above the bottom is
// tested, seen from above, against the ellipse; the depth is how far inside the ellipse the part
// reaches, (1 - its least normalised distance from the centre) x the smaller half size, metres.
double triangleRoundColumnDepth(const Triangle& tri, const Eigen::AlignedBox3d& footprint, bool* overlaps);

}  // namespace semgrasp::internal
