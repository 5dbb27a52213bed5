#pragma once
// Robustness on the command line (core/grasp/grasp_robustness.h): the options `grasp`, `plan`,
// `search` and `eval-plan` share, and the one line that names the error model and the seed.
#include <string>

#include "app/cli/args.h"
#include "app/cli/options.h"
#include "core/grasp/grasp_robustness.h"

namespace semgrasp::cli {

// --robustness N, --pose-error MM,DEG, --robustness-seed N; `defaultTries` is what applies when
// --robustness is not given (0: not measured).
Options robustnessOptions(int defaultTries);
RobustnessParams robustnessParams(const Args& args, int defaultTries);

// "16 re-executions, wrist error sigma 3 mm per axis and 3 deg, seed 7"
std::string describeRobustness(const RobustnessParams& seeded);

}  // namespace semgrasp::cli
