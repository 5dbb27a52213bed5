#pragma once
// Planning a semantic grasp on a target (SPEC step 4, the paper's three steps):
//  1. retrieve the exemplar grasps with the task's label from the source map (all of them, up to
//     maxExemplars; steps 2-3 place and search around each in turn, sharing the iterations);
//  2. from an initial hand pose, render the target, estimate the approach direction (k-NN +
//     Algorithm 1, or another estimator method), and compute the wrist pose that puts the hand at
//     the exemplar's ideal direction on the target: objects stand upright, so the estimate fixes
//     the target's unknown heading psi = lon(initial) - lon(estimate);
//  3. a local search around that pose, in two parts sharing one budget: seeded pre-grasps sampled
//     around the exemplar's approach (local_samples.h: direction, roll, spread and pre-flexion
//     moved by Gaussian steps, aimed into the task's part as the part prior places it, moved in
//     until they touch and closed) in rounds, each after the first centred on the best grasps so
//     far (predicted to fit first, then nearest to fitting: the prior's shortfall), until enough
//     are predicted to fit or the samples are spent, then an
//     eigengrasp simulated-annealing search in 8-D (spread and flexion amplitudes plus a 6-D
//     wrist offset) around that pose; promising states are closed (auto-grasp) and scored by
//     epsilon; the stable ones are ranked by the paper's eq. 1 distance to the exemplar. The
//     energy is a contact energy: with the wrist at the state and the fingers at the exemplar's
//     closed posture (moved by the amplitudes), how far the pads' virtual contacts are from the
//     surface and how well they face it; plus terms holding the amplitudes and the wrist offset
//     near zero (the search is local, around the adjusted pose).
// Annealing: T(k) = T0 exp(-cooling k / K) over K iterations per chain; a neighbour moves every
// variable by a Gaussian step of (T / T0)^(1/2) of its range (at least 2 %); a state is accepted
// with probability min(1, exp(-(E' - E) / T)); a colliding state backs off along its approach
// axis in 5 mm steps (within the offset range) until it is free, and is rejected only when it
// cannot. Chains and samples each draw from their own seeded stream (seed + chain, seed + sample)
// and are merged in a fixed order, so the same seed gives the same grasps with any thread count.
// The planner's coordinate frames: everything in the posed target's world frame (z up, table
// z = 0); the palm's approach axis is its +z (see hand_model.h).
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/grasp/grasp_outcome.h"
#include "core/grasp/grasp_robustness.h"
#include "core/common/progress.h"
#include "core/map/view_estimate.h"
#include "core/planning/local_samples.h"
#include "core/planning/part_prior.h"
#include "core/semantic/semantic_grasp.h"

namespace semgrasp {

struct PlannerParams {
  ViewDirection initial{30.0, 45.0};  // the arbitrary initial hand direction (world, degrees)
  ApproachMethod estimator;           // method for step 2 (default: the paper's)
  // Step 2 already taken, from a sensor's frame (core/map/frame_estimate.h): used as it is, with
  // `initial` the frame's view direction (world), instead of rendering the target from `initial`.
  std::optional<ApproachEstimate> givenEstimate;
  uint64_t seed = 1;
  int chains = 2;                     // annealing chains (independent of the thread count)
  int threads = 0;                    // worker threads; 0: all cores
  int iterations = 3000;              // per chain, shared by the exemplars
  int samples = 3200;                 // sampled pre-grasps at most, shared by the exemplars
  SampleSpread spread;                // how far the samples reach from the exemplar's approach
  int roundSize = 400;                // the samples come in rounds of this many; after the first, each is centred on the best so far
  int elites = 4;                     // ... that many of them
  int enoughFit = 8;                  // after two rounds, stop sampling once this many stable grasps are predicted to fit
  double partWeight = 3.0;            // ranking: eq. 1 metres per metre of partOffset
  bool fitFirst = true;               // grasps the part prior predicts to fit rank first
  double predictMargin = 0.15;        // carried-over parts are judged conservatively, by up to this fraction of a part's size
  double fitClearanceM = 0.0;         // ... and by this much more (metres), so a fit survives a few millimetres of pose error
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
  // Margin (grasp_margin.h): refinement around the strongest grasps predicted to fit, then
  // robustness measured on the strongest candidates, which rank by margin and robustness.
  bool centreOnMargin = true;         // the sampled rounds centre on the highest epsilon of those predicted to fit (else eq. 1)
  int refineRounds = 3;               // rounds of small moves around the strongest fitting grasps
  int refineSize = 48;                // samples per refinement round
  RobustnessParams robustness;        // the re-executions (robustness.seed is offset by the planner's seed)
  int robustCandidates = 8;           // the best of this many families whose robustness is measured (0: none)
  double similarityWeight = 0.5;      // ranking: margin-and-robustness units per metre of score (eq. 1 + part term)
  int robustRounds = 6;               // at most this many rounds of the robustness climb (grasp_margin.h)
  int robustLeaders = 2;              // ... the measured grasps moved in each
  int robustMoves = 6;                // ... the moves of each
  double marginBar = 0.5;             // candidates with at least this margin (of the best predicted to fit) ...
  // ... and this robustness rank first: about one standard error of a 16-try figure (0.1 at
  // 0.8) above the 0.75 that an independent check applies, so that what the planner calls solid
  // is still solid on the check's own draws (docs/method.md, "The planner's bar").
  double robustnessBar = 0.85;
  // A grasp about to be returned as solid is first re-executed this many more times (its draws
  // continued), so that one lucky on its first tries does not lead: the best of several noisy
  // figures reads high. At most maxConfirmations grasps per plan. 0: none.
  int confirmTries = 16;
  int maxConfirmations = 6;
  // The restart: a search around an exemplar that ends with fewer than two distinct solid grasps
  // settled in too few basins, so it runs once more from another stream (its samples, moves and
  // climb; no annealing; the same pose errors) and the two are merged. Only when the first cost
  // at most this much collision work (GraspWorld::collisionWork, FCL's tests): the restart costs
  // about as much again, and at about 60-80 ns a test on 2 cores this keeps a restarted plan
  // within about 10 s (docs/method.md, "The restart"). 0: never.
  uint64_t restartWork = 60'000'000;
};

struct PlannedGrasp {
  GraspOutcome outcome;  // in the target's (posed) frame
  double distance = 0.0;  // eq. 1 to the exemplar
  double energy = 0.0;
  double partOffset = 0.0;   // metres: the farthest contact from the task part's centre along its long axis (0 without one)
  double score = 0.0;        // distance + partWeight * partOffset: the ranking key after the predicted fit
  bool predictable = false;  // the part prior could judge the task
  bool predictedFit = false; // ... and says it fits
  double shortfall = 0.0;    // ... or how far from fitting it is (ConstraintCheck::shortfall)
  std::string predicted;     // the prior's check detail
  int chain = 0;             // annealing chain, or -1 for a sampled pre-grasp
  int iteration = 0;         // iteration, or the sample's index
  size_t exemplar = 0;    // index into PlanResult::exemplars
  Eigen::VectorXd openDofs;  // the pre-grasp posture it closed from (HandModel::dofsOf order)
  double robustness = -1.0;  // fraction of re-executions under pose error that held and fit; -1: not measured
  int robustnessTries = 0;   // ... out of this many
  double margin = 0.0;       // epsilon over the best epsilon among the candidates predicted to fit
};

struct ExemplarUse {
  size_t entry = 0, index = 0;  // where the exemplar sits in the map
  ViewDirection adjusted;       // its direction on the target, world frame
  HandState start;              // the adjusted pose, moved in to contact
};

struct PlanStats {
  long states = 0, collisions = 0, backedOff = 0, closed = 0, withContacts = 0, stable = 0;
  long samples = 0;          // sampled pre-grasps closed
  long predictedFit = 0;     // stable grasps the part prior predicts to fit
  long refined = 0;          // refinement samples closed
  long reexecuted = 0;       // robustness re-executions
  long restarts = 0;         // searches run again (PlannerParams::restartWork)
  uint64_t collisionWork = 0;  // GraspWorld::collisionWork of the search

  void add(const PlanStats& o) {
    states += o.states;
    collisions += o.collisions;
    backedOff += o.backedOff;
    closed += o.closed;
    withContacts += o.withContacts;
    stable += o.stable;
    samples += o.samples;
    predictedFit += o.predictedFit;
    refined += o.refined;
    reexecuted += o.reexecuted;
    restarts += o.restarts;
    collisionWork += o.collisionWork;
  }
};

struct PlanResult {
  std::vector<ExemplarUse> exemplars;  // every exemplar searched around, in map order
  size_t exemplarEntry = 0;       // the exemplar of the best grasp (the first one when none): map entry
  size_t exemplarIndex = 0;       // its index in the bag
  GraspRecord exemplar;           // its record, in the hand's order (inHandOrder), placed in its map
  ApproachEstimate estimate;      // step 2, in the map frame
  double headingDeg = 0.0;        // estimated heading of the target (psi)
  ViewDirection adjusted;         // the exemplar's direction on the target, world frame
  HandState start;                // the adjusted pose, moved in to contact
  std::vector<PlannedGrasp> grasps;  // best first, at most `top`
  PlanStats stats;
  double seconds = 0.0;
  std::string reason;             // when no grasp was found
  PlacedParts parts;              // the part prior on the posed target (empty without one)
  bool partsOnTarget = false;     // the target's own parts were used (--target-parts)
};

// All exemplars with `label`; throws InvalidArgument listing the map's labels when there is none.
std::vector<std::pair<size_t, size_t>> findExemplars(const AffordanceMap& map, const std::string& label);

// `posedTarget`: the target mesh as it stands in the world (e.g. yawedMesh). `progress` receives
// (work done, total): samples closed plus annealing iterations, from the search's threads one at a
// time, as the count grows (a WorkCounter). When it returns false the search stops; progress is
// then called once more with the work actually done (its answer ignored) and Cancelled is thrown. `prior`: where the task's parts are (empty: the planner ranks by eq. 1 alone).
PlanResult planSemanticGrasp(const AffordanceMap& map, std::shared_ptr<const HandModel> hand, const TriangleMesh& posedTarget,
                             const std::string& task, const PlannerParams& params, const Progress& progress = {},
                             const PartPrior& prior = {});

}  // namespace semgrasp
