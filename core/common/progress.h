#pragma once
// How long work reports its progress: progress(done, total) is called with `done` growing, and
// returning false cancels (the work then throws Cancelled). Map builds, approach experiments,
// sweeps and the planner all take one; the CLI draws a bar with it and the app a progress bar.
#include <cstddef>
#include <functional>

namespace semgrasp {

using Progress = std::function<bool(size_t done, size_t total)>;

}  // namespace semgrasp
