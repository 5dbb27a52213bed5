#pragma once
// The grasp record (grasp_record.h) as a JSON value, for core's reports that add keys to it before
// writing: they build on the value instead of parsing the text back. Private to core.
#include <nlohmann/json.hpp>

#include "core/grasp/grasp_outcome.h"
#include "core/mesh/object_model.h"

namespace semgrasp::json_io {

nlohmann::json graspDocument(const GraspWorld& world, const ObjectModel& object, const GraspOutcome& g,
                             const GraspEvalParams& params);

}  // namespace semgrasp::json_io
