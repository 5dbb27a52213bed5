#pragma once
// Grasps of one family: palms within kFamilyShiftM of each other whose approach axes are within
// kFamilyTurnRad. Local searches and the robustness candidates take the best of several families
// rather than several near-copies of one grasp, so one fragile optimum cannot fill the list.
// Near-copies themselves (nearlySameState) are dropped from every list of results.
#include "core/hand/hand_model.h"

namespace semgrasp {

constexpr double kFamilyShiftM = 0.015;
constexpr double kFamilyTurnRad = 15.0 * 3.14159265358979323846 / 180.0;

bool sameFamily(const HandModel& hand, const HandState& a, const HandState& b);

// One grasp twice: wrists within 3 mm and 3 degrees and every reported joint within 0.02 rad.
bool nearlySameState(const HandModel& hand, const HandState& a, const HandState& b);

}  // namespace semgrasp
