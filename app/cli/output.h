#pragma once
// What every command shares: a progress bar on a terminal, JSON written atomically, and the
// option groups that several commands take (view sphere, camera, renderer, estimator).
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/args.h"
#include "core/map/approach_eval.h"
#include "core/map/approach_methods.h"
#include "core/map/map_builder.h"

namespace semgrasp::cli {

// Draws "label [#####     ] 41% 3300/8100" on stderr when stderr is a terminal; silent otherwise.
class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  bool update(size_t done, size_t total);  // always true (no cancellation from the terminal)
  Progress callback();

 private:
  std::string label_;
  bool tty_;
  int lastPercent_ = -1;
  bool drawn_ = false;
};

void writeJson(const std::string& path, const nlohmann::json& j);  // atomic, pretty-printed

nlohmann::json toJson(const MapMetadata& meta);
nlohmann::json toJson(const ApproachEvalResult& r, bool withTrials);

// --step-deg --lat-min --lat-max --lon-min --lon-max --resolution --fov-x --fov-y --renderer --threads
MapBuildParams mapBuildParams(const Args& args);
extern const std::set<std::string> kMapBuildOptions;
// --k --vote --extra-views (needs the map for its step)
ApproachEvalParams approachParams(const Args& args, const AffordanceMap& map);
extern const std::set<std::string> kApproachOptions;

// "5 views (extra at dlon -60 ...), k = 5, paper vote, gravity prior +-4 deg"
std::string describeMethod(const ApproachEvalParams& params, double stepDeg);

// The models directory: --models DIR or the default.
std::string modelsDirFrom(const Args& args);

}  // namespace semgrasp::cli
