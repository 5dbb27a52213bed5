#pragma once
// Planning a semantic grasp on a target (SPEC step 4, the paper's three steps):
//  1. retrieve the exemplar grasps with the task's label from the source map (all of them, up to
//     maxExemplars; steps 2-3 place and search around each in turn, sharing the iterations);
//  2. from an initial hand pose, render the target, estimate the approach direction (k-NN +
//     Algorithm 1, or another estimator method), and compute the wrist pose that puts the hand at
//     the exemplar's ideal direction on the target: objects stand upright, so the estimate fixes
//     the target's unknown heading psi = lon(initial) - lon(estimate);
//  3. an eigengrasp simulated-annealing search in 8-D (spread and flexion amplitudes plus a 6-D
//     wrist offset) around that pose; promising states are closed (auto-grasp) and scored by
//     epsilon; the stable ones are ranked by the paper's eq. 1 distance to the exemplar. The
//     energy is a contact energy: with the wrist at the state and the fingers at the exemplar's
//     closed posture (moved by the amplitudes), how far the pads' virtual contacts are from the
//     surface and how well they face it; plus terms holding the amplitudes and the wrist offset
//     near zero (the search is local, around the adjusted pose).
// Annealing: T(k) = T0 exp(-cooling k / K) over K iterations per chain; a neighbour moves every
// variable by a Gaussian step of (T / T0)^(1/2) of its range (at least 2 %); a state is accepted
// with probability min(1, exp(-(E' - E) / T)); colliding states are rejected. One chain per core,
// each with its own seeded RNG (seed + chain), so the same seed gives the same result on any
// machine whatever the thread timing.
#include <atomic>
#include <string>
#include <vector>

#include "core/grasp/grasp_outcome.h"
#include "core/map/approach_eval.h"
#include "core/map/map_builder.h"
#include "core/semantic/semantic_grasp.h"

namespace semgrasp {

struct PlannerParams {
  ViewDirection initial{30.0, 45.0};  // the arbitrary initial hand direction (world, degrees)
  ApproachEvalParams estimator;       // method for step 2 (default: the paper's)
  uint64_t seed = 1;
  int chains = 2;
  int iterations = 12000;             // per chain
  double t0 = 8.0;                    // energy units (mm-like)
  double cooling = 6.0;
  double maxShiftM = 0.03;            // wrist offset range, each axis
  double maxTurnRad = 0.35;           // roll/pitch/yaw offset range
  double spreadRangeRad = 0.5;        // around the exemplar's spread
  double preshapeRad = 0.0;           // flexion before closing when the exemplar recorded no pre-grasp
  double flexRangeRad = 0.3;
  double postureWeight = 4.0;         // energy per (amplitude / range)^2: holds the posture near the exemplar's
  double offsetWeight = 2.0;          // energy per (wrist offset / range)^2, summed over the 6 axes: stays near the adjusted pose
  double closeBelowEnergy = 12.0;     // states under this are auto-grasped
  int closeEvery = 4;                 // at most one auto-grasp per this many iterations per chain
  double alpha = 0.05;                // eq. 1 joint weight, metres per radian
  int top = 2;
  int maxExemplars = 4;               // exemplars of the label searched around, in map order; they share `iterations`
  GraspEvalParams grasp;
  bool table = true;  // the target stands on the plane z = 0; the hand may not go through it
};

struct PlannedGrasp {
  GraspOutcome outcome;  // in the target's (posed) frame
  double distance = 0.0;  // eq. 1 to the exemplar
  double energy = 0.0;
  int chain = 0;
  int iteration = 0;
  size_t exemplar = 0;    // index into PlanResult::exemplars
};

struct ExemplarUse {
  size_t entry = 0, index = 0;  // where the exemplar sits in the map
  ViewDirection adjusted;       // its direction on the target, world frame
  HandState start;              // the adjusted pose, moved in to contact
};

struct PlanStats {
  long states = 0, collisions = 0, closed = 0, withContacts = 0, stable = 0;
};

struct PlanResult {
  std::vector<ExemplarUse> exemplars;  // every exemplar searched around, in map order
  size_t exemplarEntry = 0;       // the exemplar of the best grasp (the first one when none): map entry
  size_t exemplarIndex = 0;       // its index in the bag
  SemanticGrasp exemplar;
  ApproachEstimate estimate;      // step 2, in the map frame
  double headingDeg = 0.0;        // estimated heading of the target (psi)
  ViewDirection adjusted;         // the exemplar's direction on the target, world frame
  HandState start;                // the adjusted pose, moved in to contact
  std::vector<PlannedGrasp> grasps;  // best first, at most `top`
  PlanStats stats;
  double seconds = 0.0;
  std::string reason;             // when no grasp was found
};

// All exemplars with `label`; throws InvalidArgument listing the map's labels when there is none.
std::vector<std::pair<size_t, size_t>> findExemplars(const AffordanceMap& map, const std::string& label);

// `posedTarget`: the target mesh as it stands in the world (e.g. yawedMesh). `cancel`, when set,
// stops the search (throws Cancelled); `progress` receives (iterations done, total).
PlanResult planSemanticGrasp(const AffordanceMap& map, std::shared_ptr<const HandModel> hand, const TriangleMesh& posedTarget,
                             const std::string& task, const PlannerParams& params, const Progress& progress = {});

}  // namespace semgrasp
