#pragma once
// The paper's Fig. 12 experiment: view a target object from every sampled direction, estimate
// each approach direction with a source map, and measure the angular error against the truth.
#include <vector>

#include "core/map/far_sensor_view.h"
#include "core/map/map_builder.h"
#include "core/map/view_estimate.h"

namespace semgrasp {

// The method under test and the experiment's own settings.
struct ApproachEvalParams : ApproachMethod {
  ApproachEvalParams(const ApproachMethod& method = {}) : ApproachMethod(method) {}  // implicit: a method with the defaults
  double yawDeg = 0;  // the target is turned about +z before viewing; truth is in its own frame
  int threads = 0;
  size_t maxTrials = 0;  // 0: every direction of the map's sampling; else about this many (trialSubset)
  FarSensor farSensor;   // distance 0: every view from the map's own camera; else as that sensor sees it (far_sensor_view.h)
};

struct ApproachTrial {
  ViewDirection truth;     // in the target's canonical frame
  ViewDirection estimate;  // map entry chosen
  double errorDeg = 0;
  double errorUpToSymmetryDeg = 0;  // the smallest error to the truth turned by any of the target's symmetries
};

// How close a set of errors came: their histogram and the shares under 10 and 20 degrees.
struct ApproachAccuracy {
  std::vector<int> histogram;  // counts per 10-degree bracket [0,10), [10,20), ... [170,180]
  double within10 = 0;         // fractions 0..1 of trials with error < 10 (< 20) degrees
  double within20 = 0;
  double meanErrorDeg = 0;
};
ApproachAccuracy accuracyOf(const std::vector<double>& errorsDeg);

// The plain figures are the base; `upToSymmetry` judges each estimate against the truth turned by
// each symmetry of the target (core/mesh/turn_symmetry.h), where an object that looks the same
// after a half turn has two correct directions. For a target with none they are the same.
struct ApproachEvalResult : ApproachAccuracy {
  std::vector<ApproachTrial> trials;
  int symmetryOrder = 1;  // the target's turns about the vertical that map it onto itself
  ApproachAccuracy upToSymmetry;
  double msPerQuery = 0;   // feature + map search + vote, per trial (rendering excluded)
  double msPerRender = 0;  // depth rendering, per view
  double seconds = 0;
};

// The angle in degrees between an estimated direction and the truth, up to the turns of an
// order-n symmetry about +z: the smallest over the truth turned by 360 k / n, k = 0 .. n - 1.
double angleUpToTurnsDeg(const Eigen::Vector3d& estimate, const Eigen::Vector3d& truth, int order);

// About `wanted` of the sampled directions, spread evenly: whole latitude rings when `wanted` is at
// least one ring (so trials share their orbit views), else every n-th direction.
std::vector<ViewDirection> trialSubset(const std::vector<ViewDirection>& dirs, size_t wanted);

ApproachEvalResult evaluateApproach(const AffordanceMap& map, const ObjectModel& target, const ApproachEvalParams& params,
                                    const Progress& progress = {});

}  // namespace semgrasp
