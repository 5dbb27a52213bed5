#include "core/map/approach_methods.h"

#include "core/common/error.h"

namespace semgrasp {

std::vector<std::string> approachMethodNames() {
  return {"paper", "weighted", "multiview", "gravity", "multiview+gravity", "three-views", "orbit"};
}

ApproachMethod approachMethod(const std::string& name, double mapStepDeg) {
  ApproachMethod p;
  if (name == "paper") return p;
  if (name == "weighted") {
    p.estimator.weightedVote = true;
    return p;
  }
  const bool multi = name == "multiview" || name == "multiview+gravity";
  const bool gravity = name == "gravity" || name == "multiview+gravity";
  if (multi || gravity) {
    if (multi) p.extraViews = parseExtraViews(kMultiViewMotions, mapStepDeg);
    p.estimator.gravityPrior = gravity;
    return p;
  }
  if (name == "orbit" || name == "three-views") {
    p.extraViews = parseExtraViews(name == "orbit" ? kOrbitMotions : kThreeViewMotions, mapStepDeg);
    p.estimator.gravityPrior = true;
    p.estimator.latToleranceDeg = 8.0;
    p.estimator.knownElevation = true;
    if (name == "three-views") p.estimator.joint = JointScore::Relative;
    return p;
  }
  std::string known;
  for (const auto& n : approachMethodNames()) known += (known.empty() ? "" : ", ") + n;
  throw InvalidArgument("unknown approach method \"" + name + "\" (known: " + known + ")");
}

}  // namespace semgrasp
