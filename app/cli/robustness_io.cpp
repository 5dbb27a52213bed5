#include "app/cli/robustness_io.h"

#include <cmath>
#include <cstdio>

#include "core/common/error.h"

namespace semgrasp::cli {

Options robustnessOptions(int defaultTries) {
  const RobustnessParams r;
  return {{"robustness", "N", std::to_string(defaultTries), "re-executions under pose error per grasp measured (0: none)"},
          {"pose-error", "MM,DEG", numberText(r.error.sigmaM * 1e3) + "," + numberText(r.error.sigmaRad * 180.0 / M_PI),
           "sigma of the wrist's shift per axis (mm) and of its turn (degrees)"},
          {"robustness-seed", "N", std::to_string(r.seed), "seed of the pose errors"}};
}

RobustnessParams robustnessParams(const Args& args, int defaultTries) {
  RobustnessParams r;
  r.tries = args.integer("robustness", defaultTries);
  if (r.tries < 0) throw UsageError("--robustness takes a number of re-executions, 0 or more");
  if (args.has("pose-error")) {
    const auto [mm, deg] = args.pair("pose-error");
    if (!(mm >= 0.0) || !(deg >= 0.0) || !std::isfinite(mm) || !std::isfinite(deg))
      throw UsageError("--pose-error takes two non-negative numbers, millimetres and degrees");
    r.error.sigmaM = mm * 1e-3;
    r.error.sigmaRad = deg * M_PI / 180.0;
  }
  const int seed = args.integer("robustness-seed", static_cast<int>(r.seed));
  if (seed < 0) throw UsageError("--robustness-seed must not be negative");
  r.seed = static_cast<uint64_t>(seed);
  return r;
}

std::string describeRobustness(const RobustnessParams& r) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%d re-executions, wrist error sigma %g mm per axis and %g deg, seed %llu", r.tries,
                r.error.sigmaM * 1e3, r.error.sigmaRad * 180.0 / M_PI, static_cast<unsigned long long>(r.seed));
  return buf;
}

}  // namespace semgrasp::cli
