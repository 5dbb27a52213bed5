#include "core/common/thread_pool.h"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "core/common/error.h"

namespace semgrasp {

int resolveThreadCount(int threads) {
  if (threads > 0) return threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

void parallelFor(size_t n, int threads, const std::function<void(size_t, int)>& work,
                 const std::function<bool(size_t, size_t)>& progress) {
  const int nt = std::max(1, std::min(resolveThreadCount(threads), static_cast<int>(std::max<size_t>(n, 1))));
  std::atomic<size_t> next{0}, done{0};
  std::atomic<bool> stop{false}, cancelled{false};
  std::exception_ptr error;
  std::mutex mu;
  size_t reported = 0;  // the last count given to progress (under mu)
  auto body = [&](int worker) {
    for (;;) {
      if (stop.load()) return;
      const size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        work(i, worker);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        stop = true;
        return;
      }
      done.fetch_add(1);
      if (progress) {
        // The count is read under the lock, so reports only ever grow: a thread that finished
        // item 138 may reach the lock after the one that finished item 139.
        const std::lock_guard<std::mutex> lock(mu);
        const size_t d = done.load();
        if (d > reported && !stop.load()) {
          reported = d;
          if (!progress(d, n)) {
            cancelled = true;
            stop = true;
          }
        }
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < nt; ++w) pool.emplace_back(body, w);
  body(0);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (cancelled) throw Cancelled();
}

}  // namespace semgrasp
