#pragma once
// Runs `work(i)` for i in [0, n) on `threads` worker threads (each with its own worker index,
// so per-thread state such as a renderer can be made once per worker), with progress and
// cancellation. The first exception thrown by any worker is rethrown after all have stopped.
#include <cstddef>
#include <functional>

namespace semgrasp {

// progress(done, total) is called from one thread at a time, with done strictly growing and
// the last call's done == total (unless cancelled or failed); return false to cancel
// (then parallelFor throws Cancelled). threads <= 0 means all hardware threads.
void parallelFor(size_t n, int threads, const std::function<void(size_t i, int worker)>& work,
                 const std::function<bool(size_t done, size_t total)>& progress = {});

int resolveThreadCount(int threads);

}  // namespace semgrasp
