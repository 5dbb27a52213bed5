#pragma once
// Internal to core/planning (not a public header): what puts the strong grasps first.
//  - Refinement: after the samples and the chains, rounds of small seeded moves (wrist 2 mm and
//    2 degrees, spread and pre-flexion 0.08 rad, all sigma) around the strongest distinct grasps
//    predicted to fit, each re-executed as a robot would (reexecutionStart: backed off, moved in
//    to contact, closed). The epsilon of a grasp is a rough function of the pose; climbing it
//    locally keeps the fit and raises the margin.
//  - Ranking: of the grasps predicted to fit, the robustness of the best of the strongest
//    families is measured, and those rank first: the ones that meet both bars (marginBar of the
//    best epsilon, robustnessBar) before the others, each by margin x robustness -
//    similarityWeight x score, so eq. 1 and the part term stay a term of the order, not the whole.
#include <vector>

#include "core/common/thread_pool.h"
#include "core/planning/fit_prediction.h"
#include "core/planning/search_space.h"

namespace semgrasp::planner {

// Appends the refined grasps (chain -2, iteration: round * refineSize + k) to `grasps`, judged;
// every grasp in `grasps` must be judged. Closes are counted into `work` and `stats`.
void refineStrongest(const Search& S, const FitPrediction& fit, size_t exemplarIndex, std::vector<PlannedGrasp>& grasps,
                     PlanStats& stats, WorkCounter& work);

// The robustness climb, after the refinement: the robustness of the best grasp of each of the
// strongest families predicted to fit is measured; then, until two distinct grasps meet both
// bars (whatever p.top asks) or p.robustRounds rounds have passed, the
// p.robustLeaders best of the measured (ranksFirst) are moved a little (kClimbStep) p.robustMoves
// times each and closed, and the strongest of their children that fit with margin are measured
// too. The children join `grasps` (chain -2), judged, with their robustness set.
void climbRobustness(const Search& S, const FitPrediction& fit, size_t exemplarIndex, std::vector<PlannedGrasp>& grasps,
                     PlanStats& stats, WorkCounter& work);

// Whether `grasps` hold as many distinct grasps meeting both of the planner's bars as the climb
// looks for, on the margins and robustness it set (the restart's test, semantic_planner.cpp).
bool enoughSolid(const HandModel& hand, const PlannerParams& p, const std::vector<PlannedGrasp>& grasps);

// The robustness seed the planner uses (the same errors for every candidate of a plan).
RobustnessParams plannerRobustness(const PlannerParams& p);

// `ranked`: every kept grasp in ranksBefore order. Drops near-duplicates, sets each grasp's margin,
// measures the robustness of up to p.robustCandidates of the strongest predicted to fit, and puts
// those first by their key; the solid among the first two are confirmed. Returns the first p.top.
std::vector<PlannedGrasp> rankByMargin(const GraspWorld& world, const FitPrediction& fit, const PlannerParams& p,
                                       std::vector<PlannedGrasp> ranked, PlanStats& stats);

}  // namespace semgrasp::planner
