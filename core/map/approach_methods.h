#pragma once
#include <string>
#include <vector>

#include "core/map/view_estimate.h"

namespace semgrasp {

// Named estimation methods, so the demo, the table in docs/method.md and the app compare the same
// things:
//   "paper"     one view, k = 5, Algorithm 1 (Dang & Allen)
//   "weighted"  one view, k = 5, Algorithm 1 weighted by feature similarity
//   "multiview" the paper's vote over the joint chi-squared of five views: the current one and
//               four after orbiting the hand by -60, -30, +30, +60 degrees about the vertical axis
//   "gravity"   one view, candidates restricted to the camera's known elevation (+-4 deg)
//   "multiview+gravity" both
//   "three-views" the current view and two after orbiting the hand by 120 and 240 degrees about
//               the vertical (the fewest views that see every side), gravity prior at +-8 deg, the
//               elevation known (the map gives the heading), each view's chi-squared relative to its
//               best (JointScore::Relative)
//   "orbit"     a full circle: twelve views 30 degrees apart about the vertical, with the gravity
//               prior at +-8 deg (the most views and the widest prior: the hand explores), the
//               elevation known
// Unknown names throw InvalidArgument listing the known ones.
constexpr const char* kMultiViewMotions = "lon:-60,-30,30,60";
constexpr const char* kThreeViewMotions = "lon:120,240";
constexpr const char* kOrbitMotions = "lon:-150,-120,-90,-60,-30,30,60,90,120,150,180";
ApproachMethod approachMethod(const std::string& name, double mapStepDeg);
std::vector<std::string> approachMethodNames();

}  // namespace semgrasp
