#pragma once
// Internal to core/planning (not a public header): the simulated-annealing chains of the local
// search (semantic_planner.h states the schedule). Each chain draws from its own seeded stream,
// so the chains find the same grasps whatever the thread count.
#include <vector>

#include "core/common/thread_pool.h"
#include "core/planning/search_space.h"

namespace semgrasp::planner {

// Runs S.p.chains chains of S.p.iterations each on up to `threads` threads (one task per chain),
// counting an iteration into `work` as it starts; a cancelled `work` stops every chain at its
// next iteration. The outputs are in chain order.
std::vector<ChainOutput> anneal(const Search& S, int threads, WorkCounter& work);

}  // namespace semgrasp::planner
