#pragma once
// The paper's Fig. 12 experiment: view a target object from every sampled direction, estimate
// each approach direction with a source map, and measure the angular error against the truth.
#include <vector>

#include "core/map/approach_estimator.h"
#include "core/map/map_builder.h"

namespace semgrasp {

struct ApproachEvalParams {
  double yawDeg = 0;  // the target is turned about +z before viewing; truth is in its own frame
  EstimatorParams estimator;
  std::vector<std::pair<int, int>> extraViews;  // (dLatSteps, dLonSteps) hand motions, see estimator
  RendererKind renderer = RendererKind::Embree;
  int threads = 0;
  size_t maxTrials = 0;  // 0: every direction of the map's sampling; else an even subset
};

struct ApproachTrial {
  ViewDirection truth;     // in the target's canonical frame
  ViewDirection estimate;  // map entry chosen
  double errorDeg = 0;
};

struct ApproachEvalResult {
  std::vector<ApproachTrial> trials;
  std::vector<int> histogram;  // counts per 10-degree bracket [0,10), [10,20), ... [170,180]
  double within10 = 0;         // fractions 0..1 of trials with error < 10 (< 20) degrees
  double within20 = 0;
  double meanErrorDeg = 0;
  double msPerQuery = 0;   // feature + map search + vote, per trial (rendering excluded)
  double msPerRender = 0;  // depth rendering, per view
  double seconds = 0;
};

// The camera looking at the mesh (already posed) from `dir`, as the map's sampling does it.
DepthImage renderView(DepthRenderer& renderer, const TriangleMesh& mesh, const ViewDirection& dir, const CameraParams& cam);

// A copy of the target turned by yaw about +z (the robot does not know the object's heading).
TriangleMesh yawedMesh(const TriangleMesh& mesh, double yawDeg);

// Estimate the approach from one world direction of the (yawed) target, with the extra views.
ApproachEstimate estimateFromView(const AffordanceMap& map, DepthRenderer& renderer, const TriangleMesh& posedTarget,
                                  const ViewDirection& worldDir, const ApproachEvalParams& params,
                                  double* queryMs = nullptr, double* renderMs = nullptr);

ApproachEvalResult evaluateApproach(const AffordanceMap& map, const ObjectModel& target, const ApproachEvalParams& params,
                                    const Progress& progress = {});

}  // namespace semgrasp

namespace semgrasp {

// Named estimation methods, so the demo, the README table and the app compare the same things:
//   "paper"     one view, k = 5, Algorithm 1 (Dang & Allen)
//   "weighted"  one view, k = 5, Algorithm 1 weighted by feature similarity
//   "multiview" the paper's vote over the joint chi-squared of five views: the current one and
//               four after orbiting the hand by -60, -30, +30, +60 degrees about the vertical axis
//   "gravity"   one view, candidates restricted to the camera's known elevation (+-4 deg)
//   "multiview+gravity" both
//   "orbit"     a full circle: twelve views 30 degrees apart about the vertical, with the gravity
//               prior at +-8 deg (the most views and the widest prior: the hand explores)
// Unknown names throw InvalidArgument listing the known ones.
constexpr const char* kMultiViewMotions = "lon:-60,-30,30,60";
constexpr const char* kOrbitMotions = "lon:-150,-120,-90,-60,-30,30,60,90,120,150,180";
ApproachEvalParams approachMethod(const std::string& name, double mapStepDeg);
std::vector<std::string> approachMethodNames();

}  // namespace semgrasp
