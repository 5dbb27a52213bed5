#pragma once
// One grasp, closed and judged: auto-grasp, the 96 tactile readings and the contacts derived
// from them, and the epsilon/volume quality of the object contacts. The unit of work that the
// `grasp` command, authoring and the planner all share.
#include <string>
#include <vector>

#include "core/contact/auto_grasp.h"
#include "core/quality/grasp_quality.h"
#include "core/tactile/tactile_sensor.h"

namespace semgrasp {

struct GraspEvalParams {
  AutoGraspParams autoGrasp;
  QualityParams quality;
  double friction = 0.5;  // Coulomb mu of every hand-object contact
};

struct GraspOutcome {
  GraspResult grasp;
  std::vector<double> tactile;                   // newtons, the hand's cell order
  std::vector<TactileContact> tactileContacts;   // hand frame
  GraspQuality quality;
  double graspSeconds = 0.0, tactileSeconds = 0.0, qualitySeconds = 0.0, seconds = 0.0;
};

GraspOutcome closeAndEvaluate(const GraspWorld& world, const HandState& pregrasp, const GraspEvalParams& params = {});

// The hand judged as it stands, without closing (what the app shows while a person moves it):
// contacts, tactile readings and quality at `state`. A penetrating hand gets epsilon 0 and a reason.
GraspOutcome evaluateState(const GraspWorld& world, const HandState& state, const GraspEvalParams& params = {});

// Quality of a closed grasp's object contacts (table contacts do not hold the object).
GraspQuality contactQuality(const GraspWorld& world, const std::vector<Contact>& contacts,
                            const GraspEvalParams& params);

}  // namespace semgrasp
