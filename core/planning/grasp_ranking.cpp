// How the planner orders its grasps (grasp_ranking.h).
#include "core/planning/grasp_ranking.h"

#include "core/planning/grasp_family.h"

#include <cmath>

namespace semgrasp::planner {

void judge(const FitPrediction& fit, PlannedGrasp& g) {
  const FitVerdict v = fit.judge(g.outcome.grasp.state, g.outcome.grasp.contacts);
  g.partOffset = v.partOffset;
  g.predictable = v.predictable;
  g.predictedFit = v.fits;
  g.predicted = v.detail;
  g.shortfall = v.shortfall;
}

bool leadsRound(const PlannedGrasp& a, const PlannedGrasp& b, bool byMargin) {
  if (a.predictedFit != b.predictedFit) return a.predictedFit;
  if (a.shortfall != b.shortfall) return a.shortfall < b.shortfall;
  if (byMargin && a.outcome.quality.epsilon != b.outcome.quality.epsilon) return a.outcome.quality.epsilon > b.outcome.quality.epsilon;
  if (a.distance != b.distance) return a.distance < b.distance;
  return a.iteration < b.iteration;
}

bool ranksBefore(const PlannedGrasp& a, const PlannedGrasp& b, bool fitFirst) {
  if (fitFirst && a.predictedFit != b.predictedFit) return a.predictedFit;
  if (fitFirst && !a.predictedFit && a.shortfall != b.shortfall) return a.shortfall < b.shortfall;  // nearer to fitting first
  if (a.score != b.score) return a.score < b.score;
  if (a.exemplar != b.exemplar) return a.exemplar < b.exemplar;
  if (a.chain != b.chain) return a.chain < b.chain;
  return a.iteration < b.iteration;
}

bool nearlySame(const HandModel& hand, const PlannedGrasp& a, const PlannedGrasp& b) {
  return nearlySameState(hand, a.outcome.grasp.state, b.outcome.grasp.state);
}

}  // namespace semgrasp::planner
