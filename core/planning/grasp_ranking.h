#pragma once
// Internal to core/planning (not a public header): how the planner orders its grasps. A kept
// grasp is judged by the part prior; the sampled rounds are centred on the best so far; the
// results are ranked, and a grasp nearly the same as a better one is dropped.
#include "core/planning/fit_prediction.h"
#include "core/planning/semantic_planner.h"

namespace semgrasp::planner {

// The part prior's verdict on a kept grasp, in the grasp's own fields.
void judge(const FitPrediction& fit, PlannedGrasp& g);

// The order of a round's centres: predicted to fit first, then nearest to fitting, then (with
// `byMargin`) the higher epsilon, else eq. 1, then the sample's index.
bool leadsRound(const PlannedGrasp& a, const PlannedGrasp& b, bool byMargin);

// The ranking: predicted to fit first (when asked), of the others the nearest to fitting, then the
// score, then a fixed order.
bool ranksBefore(const PlannedGrasp& a, const PlannedGrasp& b, bool fitFirst);

// nearlySameState (grasp_family.h) of their closed states.
bool nearlySame(const HandModel& hand, const PlannedGrasp& a, const PlannedGrasp& b);

}  // namespace semgrasp::planner
