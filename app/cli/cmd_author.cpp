// semgrasp author: close the hand on a map's source object and, when the grasp is stable, store
// it as a semantic grasp with a task label in the map entry of its approach direction.
#include <algorithm>
#include <cctype>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/grasp_io.h"
#include "app/cli/output.h"
#include "core/common/error.h"
#include "core/contact/grasp_placement.h"
#include "core/map/map_io.h"
#include "core/planning/task_constraints.h"
#include "core/semantic/semantic_grasp.h"

namespace semgrasp::cli {
namespace {

void checkLabel(const std::string& label) {
  if (label.empty() || label.size() > 64) throw InvalidArgument("--label must be 1 to 64 characters");
  for (char c : label)
    if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
      throw InvalidArgument("--label '" + label + "': use lower-case letters, digits, '-' and '_' (e.g. pour-water)");
}

int run(const Argv& argv) {
  const Args args(argv, kPregraspFlags);
  std::set<std::string> known = kPregraspOptions;
  known.insert(kPregraspFlags.begin(), kPregraspFlags.end());
  known.insert({"map", "label", "json", "image", "models", "hand"});
  args.allowOnly(known);
  const std::string mapPath = args.required("map");
  const std::string label = args.required("label");
  checkLabel(label);
  AffordanceMap map = loadMap(mapPath);
  const ObjectModel object = loadObject(map.meta.objectName, modelsDirFrom(args));
  if (object.mesh.contentHash() != map.meta.objectHash)
    throw FileError(mapPath, "was built on a different mesh of " + map.meta.objectName + " (hash " + map.meta.objectHash +
                                 ", the bundled one is " + object.mesh.contentHash() + "); rebuild the map");
  const auto hand = HandModel::load(args.str("hand", HandModel::defaultPath()));
  const GraspWorld world(hand, object.mesh, worldOptions(args));
  const GraspEvalParams params = graspEvalParams(args);
  const Pregrasp pre = pregraspFromArgs(args, *hand, object);
  const GraspOutcome g = runGrasp(world, pre, params);
  std::printf("%s, %s\n", object.info.name.c_str(), pre.description.c_str());
  printGrasp(world, g);
  if (!g.grasp.startCollisions.empty() || !(g.quality.epsilon > 0.0))
    throw InvalidArgument("not authored: the grasp is not stable (" + g.quality.reason + "); the map is unchanged");
  // A label that is a known task of this class must also satisfy that task's constraint.
  const auto tasks = tasksOfClass(object.info.objectClass);
  if (std::find(tasks.begin(), tasks.end(), label) != tasks.end()) {
    const ConstraintCheck c = checkTaskConstraint(label, object, *hand, g.grasp.state, g.grasp.contacts);
    std::printf("task %s: %s (%s)\n", label.c_str(), c.ok ? "constraint holds" : "constraint FAILS", c.detail.c_str());
    if (!c.ok) throw InvalidArgument("not authored: the grasp does not fit the task " + label + "; the map is unchanged");
  }
  const Eigen::Vector3d towardPalm = -palmPose(*hand, g.grasp.state).linear().col(2);
  const size_t entry = nearestEntry(map, towardPalm);
  const ViewDirection dir = map.entries[entry].direction;
  SemanticGrasp sg = makeSemanticGrasp(label, world, g, map.meta.objectHash, dir);
  const Eigen::VectorXd pre0 = hand->dofsOf(pre.state);
  sg.preDofs.assign(pre0.data(), pre0.data() + pre0.size());  // the planner closes from the same preshape
  map.entries[entry].grasps.push_back({label, toRecord(sg)});
  saveMap(map, mapPath);
  size_t total = 0;
  for (const auto& e : map.entries) total += e.grasps.size();
  std::printf("authored '%s' at entry %zu (lat %g, lon %g); %s now holds %zu semantic grasps\n", label.c_str(), entry,
              dir.latDeg, dir.lonDeg, mapPath.c_str(), total);
  if (args.has("json")) {
    nlohmann::json j = graspJson(world, object, g, params);
    j["label"] = label;
    j["entry"] = entry;
    j["entry_direction"] = {{"lat_deg", dir.latDeg}, {"lon_deg", dir.lonDeg}};
    writeJson(args.str("json"), j);
  }
  if (args.has("image")) saveGraspImage(world, g, args.str("image"));
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{
    "author", "author a semantic grasp: close the hand on the map's object and store it with a task label",
    "semgrasp author --map MAP --label LABEL (--approach LAT,LON [--aim X,Y,Z] [--distance M] [--roll DEG] | --pose x,y,z,qw,qx,qy,qz)\n"
    "                [--spread RAD] [--flex RAD] [--joints ...] [--mu 0.5] [--no-table] [--json FILE] [--image PNG]\n"
    "  The grasp must be stable (epsilon > 0) and start free of collisions; it joins the bag of the map\n"
    "  entry nearest its approach direction, and the map is rewritten atomically.",
    run});

}  // namespace
}  // namespace semgrasp::cli
