#pragma once
// Internal to core/planning (not a public header): the first part of the local search, the
// sampled pre-grasps around the exemplar's approach (local_samples.h), in rounds. Each round's
// grasps are merged in sample order and judged by the part prior, and the best so far centre the
// next round, so the thread count changes nothing.
#include <optional>
#include <vector>

#include "core/common/thread_pool.h"
#include "core/planning/fit_prediction.h"
#include "core/planning/search_space.h"

namespace semgrasp::planner {

// The centre of the samples: the exemplar's approach on the target (`palm`: its palm frame at the
// adjusted pose), aimed at the task's part (PlacedParts::aims) when the prior places one, else at
// the exemplar's own contacts carried over by proportions, else where its approach line passes
// the centre of the target's bounding box `box`.
SampleCentre sampleCentre(const Search& S, const Eigen::Isometry3d& palm, const FitPrediction& fit, const PlacedParts& placed,
                          const PartPrior& prior, const Eigen::AlignedBox3d& box);

// Closes up to `samples` pre-grasps drawn around `first` (seeded by the exemplar's index), one
// count into `work` each; sampling stops early once enough are predicted to fit (the skipped
// samples are counted too). Returns the per-worker outputs of every round (their stats), then one
// holding the stable grasps in sample order, judged; nothing when `work` was cancelled.
std::optional<std::vector<ChainOutput>> sampleInRounds(const Search& S, const SampleCentre& first, const FitPrediction& fit,
                                                       size_t exemplarIndex, int samples, WorkCounter& work);

}  // namespace semgrasp::planner
