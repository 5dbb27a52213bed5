#pragma once
// Internal to core/planning (not a public header): the part prior's opening rule. A part whose box
// reaches the top of the source and under whose centre the source is hollow from above (a mug's
// mouth) is measured on the target instead of carried by proportions: downward rays on a grid over
// the target's footprint find where it is hollow (the first hit lies over 3 mm below the top),
// and the part's footprint becomes that of the hollow region under its mapped centre.
#include <Eigen/Geometry>
#include <optional>

#include "core/mesh/triangle_mesh.h"

namespace semgrasp::planner {

// True when `part` (source frame) reaches the source's top and the source is hollow under its centre.
bool isHollowOpening(const TriangleMesh& source, const Eigen::AlignedBox3d& part);

// The footprint (x, y of the returned box; z copied from `mapped`) of the hollow region of the
// target under `mapped`'s centre; `frame` is world from parts frame, `target` in the world. None
// when the target is not hollow there.
std::optional<Eigen::AlignedBox3d> measureHollowOpening(const TriangleMesh& target, const Eigen::Isometry3d& frame,
                                                        const Eigen::AlignedBox3d& mapped);

}  // namespace semgrasp::planner
