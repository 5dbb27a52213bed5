#pragma once
// Internal to core/planning (not a public header): step 3 around one exemplar. The hand is placed
// at the exemplar's direction on the target (the adjusted pose) and moved in to contact; then the
// sampled pre-grasps are closed in rounds (sample_rounds.h) and the annealing chains run
// (annealer.h). The caller gives the grasps found their exemplar's index.
#include <vector>

#include "core/common/thread_pool.h"
#include "core/planning/fit_prediction.h"
#include "core/planning/semantic_planner.h"

namespace semgrasp::planner {

struct ExemplarSearch {
  ExemplarUse use;
  std::vector<PlannedGrasp> grasps;  // the sampled ones judged, the annealed ones not yet
  PlanStats stats;
};

struct Budget {
  int samples = 0, iterations = 0;  // per exemplar; no annealing at 0 iterations
  size_t stream = 0;                // the seeds' stream: the exemplar's index, another for its restart
};

// `use` names the exemplar in the map; `headingDeg` is the target's estimated heading. Samples
// and iterations are counted into `work`; when it is cancelled the search stops early and what it
// returns is incomplete (the caller throws).
ExemplarSearch searchAroundExemplar(const GraspWorld& world, const HandModel& hand, const TriangleMesh& posedTarget,
                                    const GraspRecord& exemplar, ExemplarUse use, double headingDeg,
                                    const PlannerParams& p, const Budget& budget, const FitPrediction& fit, const PlacedParts& placed,
                                    const PartPrior& prior, WorkCounter& work);

}  // namespace semgrasp::planner
