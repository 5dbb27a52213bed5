#include "core/common/thread_pool.h"

#include <algorithm>
#include <exception>
#include <thread>
#include <utility>
#include <vector>

#include "core/common/error.h"

namespace semgrasp {

WorkCounter::WorkCounter(size_t total, std::function<bool(size_t, size_t)> progress)
    : total_(total), progress_(std::move(progress)) {}

void WorkCounter::add(size_t n) {
  done_.fetch_add(n);
  if (!progress_) return;
  // The count is read under the lock, so reports only ever grow: a thread that finished item 138
  // may reach the lock after the one that finished item 139.
  const std::lock_guard<std::mutex> lock(mu_);
  const size_t d = std::min(done_.load(), total_);
  if (d <= reported_ || cancelled()) return;
  reported_ = d;
  if (!progress_(d, total_)) cancelled_.store(true, std::memory_order_release);
}

void WorkCounter::cancel() {
  const std::lock_guard<std::mutex> lock(mu_);  // no report starts after this returns
  cancelled_.store(true, std::memory_order_release);
}

void WorkCounter::throwIfCancelled() {
  if (!cancelled()) return;
  if (progress_) {
    const std::lock_guard<std::mutex> lock(mu_);
    progress_(std::min(done_.load(), total_), total_);
  }
  throw Cancelled();
}

int resolveThreadCount(int threads) {
  if (threads > 0) return threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

void parallelFor(size_t n, int threads, const std::function<void(size_t, int)>& work,
                 const std::function<bool(size_t, size_t)>& progress) {
  const int nt = std::max(1, std::min(resolveThreadCount(threads), static_cast<int>(std::max<size_t>(n, 1))));
  std::atomic<size_t> next{0};
  WorkCounter counter(n, progress);  // a failed worker cancels it too, so the others stop
  std::exception_ptr error;
  std::mutex mu;  // guards error
  auto body = [&](int worker) {
    for (;;) {
      if (counter.cancelled()) return;
      const size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        work(i, worker);
      } catch (...) {
        {
          const std::lock_guard<std::mutex> lock(mu);
          if (!error) error = std::current_exception();
        }
        counter.cancel();
        return;
      }
      counter.add();
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < nt; ++w) pool.emplace_back(body, w);
  body(0);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (counter.cancelled()) throw Cancelled();
}

}  // namespace semgrasp
