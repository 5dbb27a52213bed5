#pragma once
// The hand's tactile cells read through a soft-contact model (see TactileModel in hand_model.h):
// each cell is a patch of a compliant layer on the link surface; at s x s sample points a ray
// along the cell normal finds how close the object (or table) comes, the layer is compressed by
// delta = max(0, thickness - gap), and the cell reads sum(stiffness * delta * patch area / s^2)
// newtons. Readings are a pure function of the grasp: same grasp, bitwise the same numbers.
// Cell order is the sidecar's: for the Barrett, palm 0-23, then fingertips 1, 2, 3 (24 each).
#include <string>
#include <vector>

#include "core/contact/grasp_world.h"

namespace semgrasp {

std::vector<double> readTactile(const GraspWorld& world, const HandState& state);

// A contact seen by the sensors: one patch of neighbouring active cells on one pad, in the hand
// (root link) frame. These, not the simulator's contacts, are what the paper's eq. 1 compares.
struct TactileContact {
  int pad = -1;
  std::string padName;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // force-weighted cell centre, hand frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // force-weighted cell normal, out of the pad
  double force = 0.0;                                  // newtons, sum over the patch
  int cells = 0;
};

std::vector<TactileContact> tactileContacts(const HandModel& hand, const HandState& state,
                                            const std::vector<double>& readings);

}  // namespace semgrasp
