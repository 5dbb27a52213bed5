#pragma once
// Grasps on the command line: the pre-grasp options shared by `grasp` and `author`, and the
// grasp document as JSON.
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/args.h"
#include "app/cli/options.h"
#include "core/grasp/grasp_outcome.h"
#include "core/grasp/grasp_picture.h"
#include "core/mesh/object_model.h"

namespace semgrasp::cli {

// (--approach LAT,LON [--aim X,Y,Z] [--distance M] [--roll DEG] | --pose x,y,z,qw,qx,qy,qz) [--spread RAD]
// [--flex RAD] [--joints ...] [--mu MU] [--no-table]: what pregraspFromArgs, worldOptions and
// graspEvalParams read. (Groups are functions: commands declare them from static initialisers.)
Options pregraspOptions();
Option frictionOption();  // --mu, read by graspEvalParams

struct Pregrasp {
  HandState state;
  double travel = 0.0;       // approach along +z until touching, at most this far (--approach: a PregraspSpec's)
  std::string description;  // "approach lat 20 lon 180, roll 90 deg, from 0.21 m"
};

WorldOptions worldOptions(const Args& args);
GraspEvalParams graspEvalParams(const Args& args);
Pregrasp pregraspFromArgs(const Args& args, const HandModel& hand, const ObjectModel& object);

// Closes the hand from the pre-grasp (moving in first when asked) and evaluates it.
GraspOutcome runGrasp(const GraspWorld& world, Pregrasp pre, const GraspEvalParams& params);

// The grasp document (core/grasp/grasp_record.h) as JSON, for commands that add their own keys.
nlohmann::json graspJson(const GraspWorld& world, const ObjectModel& object, const GraspOutcome& g,
                         const GraspEvalParams& params);
void printGrasp(const GraspWorld& world, const GraspOutcome& g);

}  // namespace semgrasp::cli
