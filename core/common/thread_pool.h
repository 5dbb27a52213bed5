#pragma once
// Core's one mechanism for parallel work. parallelFor runs `work(i)` for i in [0, n) on `threads`
// worker threads (each with its own worker index, so per-thread state such as a renderer can be
// made once per worker), with progress and cancellation. The first exception thrown by any worker
// is rethrown after all have stopped. WorkCounter is the progress of a job made of several such
// runs (the planner's rounds and chains): every worker counts into it, and it reports.
#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>

namespace semgrasp {

// Work done by several threads, counted in one place and reported as it grows: add() may be
// called from any thread; progress(done, total) is called under a lock, one thread at a time,
// only when done has grown, with done capped at total. A false answer cancels: cancelled() turns
// true (the workers poll it and stop) and no further report is made.
class WorkCounter {
 public:
  WorkCounter(size_t total, std::function<bool(size_t done, size_t total)> progress);
  WorkCounter(const WorkCounter&) = delete;
  WorkCounter& operator=(const WorkCounter&) = delete;

  void add(size_t n = 1);
  void cancel();  // as a false answer would (e.g. a worker failed); no report
  bool cancelled() const { return cancelled_.load(std::memory_order_acquire); }
  // After the work has stopped: when it was cancelled, one last report with the work actually
  // done (its answer ignored; done may equal the previous report's), then Cancelled is thrown.
  void throwIfCancelled();

 private:
  const size_t total_;
  const std::function<bool(size_t, size_t)> progress_;
  std::atomic<size_t> done_{0};
  std::atomic<bool> cancelled_{false};
  std::mutex mu_;
  size_t reported_ = 0;  // the last count given to progress (under mu_)
};

// progress(done, total) is called from one thread at a time, with done strictly growing and
// the last call's done == total (unless cancelled or failed); return false to cancel
// (then parallelFor throws Cancelled). threads <= 0 means all hardware threads.
void parallelFor(size_t n, int threads, const std::function<void(size_t i, int worker)>& work,
                 const std::function<bool(size_t done, size_t total)>& progress = {});

int resolveThreadCount(int threads);

}  // namespace semgrasp
