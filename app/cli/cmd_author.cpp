// semgrasp author: close the hand on a map's source object and, when the grasp is stable, store
// it as a semantic grasp with a task label in the map entry of its approach direction.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/grasp_io.h"
#include "app/cli/output.h"
#include "core/common/error.h"
#include "core/map/map_io.h"
#include "core/semantic/grasp_authoring.h"

namespace semgrasp::cli {
namespace {

int run(const Args& args) {
  const std::string mapPath = args.required("map");
  const std::string label = args.required("label");
  checkGraspLabel(label);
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
  const AuthoredGrasp a = authorGrasp(map, object, world, g, pre.state, label);
  if (!a.constraint.empty()) std::printf("task %s: %s (%s)\n", label.c_str(), a.ok ? "constraint holds" : "constraint FAILS", a.constraint.c_str());
  if (!a.ok) throw InvalidArgument("not authored: " + a.reason + "; the map is unchanged");
  const size_t entry = a.entry;
  const ViewDirection dir = map.entries[entry].direction;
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
    {{Options{{"map", "MAP", "", "the source object's map; rewritten with the grasp added", true},
              {"label", "LABEL", "", "the task label (a task of Table 1 is also checked for its constraint)", true}} +
      pregraspOptions() +
      Options{{"json", "FILE", "", "write the grasp document, with its label and map entry"},
              {"image", "PNG", "", "picture of the grasp"},
              modelsOption(),
              handOption()}}},
    "The grasp must be stable (epsilon > 0) and start free of collisions; it joins the bag of the map\n"
    "entry nearest its approach direction, and the map is rewritten atomically.",
    run});

}  // namespace
}  // namespace semgrasp::cli
