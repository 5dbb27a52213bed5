#pragma once
// Internal to core/planning (not a public header): the local search around one exemplar's
// adjusted pose. Its state is 8-D (spread and flexion amplitudes, then a 6-D wrist offset); a
// state maps to a pre-grasp, or to the closed posture the energy reads (search_space.cpp), and is
// scored by the contact energy (search_energy.cpp). A closed grasp is kept when stable, with its
// eq. 1 distance to the exemplar. The sampled rounds and the annealing chains both keep grasps so.
#include <array>
#include <vector>

#include "core/contact/grasp_world.h"
#include "core/planning/semantic_planner.h"

namespace semgrasp::planner {

constexpr int kDims = 8;  // spread, flexion, roll, pitch, yaw, x, y, z
using Vec8 = std::array<double, kDims>;

struct Search {
  const GraspWorld& world;
  const HandModel& hand;
  const PlannerParams& p;
  const GraspRecord& exemplar;  // in the hand's order (inHandOrder), placed in its map
  HandState start;
  Eigen::Isometry3d startPalm;
  std::vector<int> vcs;  // the virtual contacts (tactile cells) the energy pulls onto the surface
  std::vector<Eigen::Vector3d> exemplarContacts;
  std::vector<int> freeCells;  // cells of the pads the exemplar did not press
  Vec8 range;

  // Flexion before closing: the exemplar's own pre-grasp when it recorded one.
  double preshape(size_t d) const { return exemplar.preDofs.empty() ? p.preshapeRad : exemplar.preDofs[d]; }

  // The pre-grasp (fingers at the preshape) and, for the energy, the same wrist with the posture
  // the exemplar closed to, moved by the amplitudes: where the pads would land.
  HandState stateOf(const Vec8& x, bool closedPosture = false) const;
  bool collides(const HandState& s) const;
  // A colliding state backs off along the approach axis (the offset's z) until it is free; false
  // when the offset range ends first.
  bool backOff(Vec8& y, HandState& sy) const;
  double energy(const Vec8& x) const;
};

// The virtual contacts: the cells pressed in the exemplar, thinned; with none, a few of every pad.
std::vector<int> virtualContacts(const HandModel& hand, const std::vector<double>& exemplarTactile);
// The middle cell of every pad the exemplar did not press.
std::vector<int> freePadCells(const HandModel& hand, const std::vector<double>& exemplarTactile);

// What a chain, or one worker of a round of samples, found.
struct ChainOutput {
  std::vector<PlannedGrasp> grasps;
  PlanStats stats;
};

// Counts the closed grasp `g` in out.stats and keeps it when stable (epsilon > 0), with its eq. 1
// distance to the exemplar; `open` (the pre-grasp DOFs it closed from), `e`, `chain` and `k` are
// recorded with it.
void keepIfStable(const Search& S, GraspOutcome g, const Eigen::VectorXd& open, double e, int chain, int k, ChainOutput& out);
// Closes `s` (auto-grasp) and keeps it when stable.
void closeState(const Search& S, const HandState& s, double e, int chain, int k, const GraspEvalParams& gp, ChainOutput& out);

}  // namespace semgrasp::planner
