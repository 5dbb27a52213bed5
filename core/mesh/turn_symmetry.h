#pragma once
// Whether an object looks the same after a turn about the vertical: a bar on two posts after a
// half turn, a can after any turn. Such an object has several correct approach directions (the
// truth turned by each symmetry), so an approach estimate is also judged up to them.
// The axis is the vertical through the surface's centroid; the table (z = 0) allows no other.
#include <Eigen/Geometry>

#include "core/mesh/triangle_mesh.h"

namespace semgrasp {

// The share of the surface's grid cells whose image under a turn by `angleRad` about the vertical
// through the surface's centroid is also surface, within two cells; 1 for an object
// that turn maps onto itself. Each vertex is taken as `frame * v`. The grid has 48 cells along the
// box's longest side.
double turnAgreement(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, double angleRad);

// An agreement at or above this is a symmetry. A mug's handle is a few per cent of its surface
// and its body turns onto itself, so the bar is high: the bundled mugs' turns leave 0.84-0.95
// (tests/unit/test_turn_symmetry.cpp), while a symmetric shape's slanted faces reach 1.
constexpr double kTurnSymmetric = 0.98;

// A body of revolution (a can, a knob): every turn maps it onto itself. turnSymmetryOrder gives it
// this order, one correct direction per degree, so that an error up to its symmetry is its
// latitude's to within half a degree of heading: with maxOrder's ring of 8 a knob's estimates
// read 67 % under 10 degrees, for a target whose every heading is right.
constexpr int kAnyTurnOrder = 360;

// The largest n in 2..maxOrder whose turn by 360 / n degrees is a symmetry, or 1 (none). An object
// that the turn by 360 / maxOrder and turns no order up to 12 has (37, 83 and 151 degrees) all map
// onto itself is a body of revolution: kAnyTurnOrder.
int turnSymmetryOrder(const TriangleMesh& mesh, const Eigen::Isometry3d& frame = Eigen::Isometry3d::Identity(),
                      int maxOrder = 8);

}  // namespace semgrasp
