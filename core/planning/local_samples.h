#pragma once
// The planner's sampled pre-grasps around an exemplar's adjusted pose: each is the exemplar's
// approach (direction, roll about it, spread and pre-flexion) moved by a seeded Gaussian step,
// aimed at a point drawn in the task's part on the target (or at the exemplar's contacts mapped
// onto it), then moved in along its approach until it touches and closed, exactly as the ceiling
// sweep closes its grid (closeSweepPose). A colliding start is never rejected: the hand starts
// outside the object and stops at first touch. Sample 0 is the centre itself; of the others, one
// in four steps near (nearDirDeg), two in four far (farDirDeg), and one in four restarts at a
// uniformly drawn direction and roll (the exemplar's direction is an estimate, and a target may
// be served only from elsewhere), each with the posture near the exemplar's, except that the
// fourth of each four draws its spread anywhere in the hand's range (anySpreadEvery).
#include <cstdint>

#include "core/hand/hand_model.h"
#include "core/planning/grasp_sweep.h"

namespace semgrasp {

struct SampleCentre {
  SweepPose pose;                                         // the exemplar's approach on the target
  Eigen::Matrix3d aimAxes = Eigen::Matrix3d::Identity();  // world from the parts frame
  Eigen::Vector3d aimHalf = Eigen::Vector3d::Zero();      // aims drawn within +- this (parts frame)
};

struct SampleSpread {
  double nearDirDeg = 12.0;  // direction and roll steps of the near samples (sigma)
  double farDirDeg = 35.0;   // ... and of the far ones
  double postureRad = 0.3;   // spread and pre-flexion steps (sigma)
  int anySpreadEvery = 1;    // of the far samples that come fourth in four, one in this many draws its spread uniformly over the hand's range (0: none)
  bool table = true;         // directions stay above the table's horizon
};

// The approach of a palm frame (world) as a view-sphere direction and a roll about it.
void approachOfPalm(const Eigen::Isometry3d& palm, ViewDirection* dir, double* rollDeg);

// Sample `index` around `centre` (index 0: the centre), drawn from its own stream of `seed`.
SweepPose localSample(const SampleCentre& centre, const HandModel& hand, const SampleSpread& spread, uint64_t seed, size_t index);

}  // namespace semgrasp
