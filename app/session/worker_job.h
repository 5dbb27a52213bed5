#pragma once
// The app's one way to run work off the GUI thread (a map build, a plan or search, a grasp's
// volume): on its own thread, watched from the GUI thread. Its owner may ask it to stop (the work
// sees `false` from its progress callback at its next report and throws Cancelled), and takes the
// result or the error once done. Nothing polls: `onFinished` is called on the job's thread as it
// ends, and `onProgress` each time the done fraction moves by a thousandth or more (at most 1000
// calls, however often the work reports); both post a wake-up to the owner's thread.
#include <atomic>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "core/common/error.h"
#include "core/common/progress.h"

namespace semgrasp::app {

template <class T>
class WorkerJob {
 public:
  explicit WorkerJob(std::function<T(const Progress&)> work, std::function<void()> onFinished = {},
                     std::function<void()> onProgress = {}) {
    thread_ = std::thread([this, work = std::move(work), notify = std::move(onFinished), moved = std::move(onProgress)] {
      const Progress progress = [this, &moved](size_t done, size_t total) {
        done_.store(done);
        total_.store(total > 0 ? total : 1);
        const long permille = static_cast<long>(1000.0 * fraction());
        if (moved && lastPermille_.exchange(permille) != permille) moved();  // a planner may report from several threads
        return !cancel_.load();
      };
      try {
        result_.emplace(work(progress));
      } catch (const Cancelled&) {
        cancelled_ = true;
        error_ = "cancelled";
      } catch (const std::exception& e) {
        error_ = e.what();
      }
      finished_.store(true);
      if (notify) notify();
    });
  }
  ~WorkerJob() {
    cancel();
    join();
  }
  WorkerJob(const WorkerJob&) = delete;
  WorkerJob& operator=(const WorkerJob&) = delete;

  void cancel() { cancel_.store(true); }
  bool finished() const { return finished_.load(); }
  double fraction() const { return static_cast<double>(done_.load()) / static_cast<double>(total_.load()); }
  // After finished(): the result if the work returned one; otherwise error() says why.
  std::optional<T>& result() {
    join();
    return result_;
  }
  const std::string& error() const { return error_; }
  bool cancelled() const { return cancelled_; }

 private:
  void join() {
    if (thread_.joinable()) thread_.join();
  }
  std::thread thread_;
  std::atomic<bool> cancel_{false}, finished_{false};
  std::atomic<size_t> done_{0}, total_{1};
  std::atomic<long> lastPermille_{-1};
  std::optional<T> result_;  // written by the worker before finished_, read after
  std::string error_;
  bool cancelled_ = false;
};

}  // namespace semgrasp::app
