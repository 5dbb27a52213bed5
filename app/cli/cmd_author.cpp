// semgrasp author: close the hand on a map's source object and, when the grasp is stable, store
// it as a semantic grasp with a task label in the map entry of its approach direction; or author
// every recipe of an exemplars.txt file at once (scripts/make-maps.sh).
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/exemplar_recipes.h"
#include "app/cli/grasp_io.h"
#include "app/cli/output.h"
#include "core/common/error.h"
#include "core/map/map_io.h"
#include "core/map/map_source.h"
#include "core/semantic/grasp_authoring.h"

namespace semgrasp::cli {
namespace {

Options graspForm() {
  return Options{{"map", "MAP", "", "the source object's map; rewritten with the grasp added", true},
                 {"label", "LABEL", "", "the task label (a task of Table 1 is also checked for its constraint)", true}} +
         pregraspOptions() +
         Options{{"json", "FILE", "", "write the grasp document, with its label and map entry"},
                 {"image", "PNG", "", "picture of the grasp"},
                 modelsOption(),
                 handOption()};
}

ObjectModel mapObject(const AffordanceMap& map, const std::string& mapPath, const Args& args) {
  ObjectModel object = loadObject(map.meta.objectName, modelsDirFrom(args));
  requireBuiltOn(map.meta, object, mapPath);
  return object;
}

// Closes the grasp `args` describe and adds it to `map` (in memory); returns where it went. Throws,
// naming `what`, when it may not be authored; the map is then as it was.
std::string authorOne(const Args& args, AffordanceMap& map, const ObjectModel& object, std::shared_ptr<const HandModel> hand,
                      const std::string& what) {
  const std::string label = args.required("label");
  checkGraspLabel(label);
  const GraspWorld world(hand, object.mesh, worldOptions(args));
  const GraspEvalParams params = graspEvalParams(args);
  const Pregrasp pre = pregraspFromArgs(args, *hand, object);
  const GraspOutcome g = runGrasp(world, pre, params);
  std::printf("%s, %s\n", object.info.name.c_str(), pre.description.c_str());
  printGrasp(world, g);
  const AuthoredGrasp a = authorGrasp(map, object, world, g, pre.state, label);
  if (!a.constraint.empty()) std::printf("task %s: %s (%s)\n", label.c_str(), a.ok ? "constraint holds" : "constraint FAILS", a.constraint.c_str());
  if (!a.ok) throw InvalidArgument(what + "not authored: " + a.reason + "; the map is unchanged");
  const ViewDirection dir = map.entries[a.entry].direction;
  char where[160];
  std::snprintf(where, sizeof where, "at entry %zu (lat %g, lon %g)", a.entry, dir.latDeg, dir.lonDeg);
  if (args.has("json")) {
    nlohmann::json j = graspJson(world, object, g, params);
    j["label"] = label;
    j["entry"] = a.entry;
    j["entry_direction"] = {{"lat_deg", dir.latDeg}, {"lon_deg", dir.lonDeg}};
    writeJson(args.str("json"), j);
  }
  if (args.has("image")) saveGraspImage(world, g, args.str("image"));
  return "authored '" + label + "' " + where;
}

std::string holds(const AffordanceMap& map, const std::string& mapPath) {
  size_t total = 0;
  for (const auto& e : map.entries) total += e.grasps.size();
  return mapPath + " now holds " + std::to_string(total) + " semantic grasps";
}

// Every recipe of the file, in order, into the map, which is saved once, when all are authored.
void authorRecipes(const Args& args, AffordanceMap& map, const ObjectModel& object, const std::shared_ptr<const HandModel>& hand,
                   const std::string& mapPath) {
  const std::string file = args.required("recipes");
  const std::vector<ExemplarRecipe> recipes = loadExemplarRecipes(file);
  if (recipes.empty()) throw FileError(file, "holds no recipes (or does not exist)");
  for (const ExemplarRecipe& r : recipes) {
    Argv argv{"author", "--map", mapPath, "--label", r.label};
    argv.insert(argv.end(), r.options.begin(), r.options.end());
    for (const char* key : {"models"})
      if (args.has(key)) argv.insert(argv.end(), {std::string("--") + key, args.str(key)});
    const std::string where = file + ", line " + std::to_string(r.line) + ": ";
    std::printf("== %s: semgrasp author --label %s", object.info.name.c_str(), r.label.c_str());
    for (const auto& o : r.options) std::printf(" %s", o.c_str());
    std::printf("\n");
    try {
      std::printf("%s\n", authorOne(Args(argv, graspForm()), map, object, hand, where).c_str());
    } catch (const UsageError& e) {
      throw FileError(file, "line " + std::to_string(r.line) + ": " + e.what());
    }
  }
}

int run(const Args& args) {
  const std::string mapPath = args.required("map");
  AffordanceMap map = loadMap(mapPath);
  const ObjectModel object = mapObject(map, mapPath, args);
  const std::shared_ptr<const HandModel> hand = HandModel::load(args.str("hand", HandModel::defaultPath()));  // once for every recipe
  if (args.form() == "--recipes") {
    authorRecipes(args, map, object, hand, mapPath);
    saveMap(map, mapPath);
    std::printf("%s\n", holds(map, mapPath).c_str());
  } else {
    const std::string done = authorOne(args, map, object, hand, "");
    saveMap(map, mapPath);
    std::printf("%s; %s\n", done.c_str(), holds(map, mapPath).c_str());
  }
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{
    "author", "author a semantic grasp: close the hand on the map's object and store it with a task label",
    {{graspForm()},
     {Options{{"map", "MAP", "", "the source object's map; rewritten with the grasps added", true},
              {"recipes", "FILE", "", "author every recipe of this exemplars.txt file, in order", true},
              modelsOption(),
              handOption()},
      "", "--recipes"}},
    "The grasp must be stable (epsilon > 0) and start free of collisions; it joins the bag of the map\n"
    "entry nearest its approach direction, and the map is rewritten atomically. With --recipes, each\n"
    "line is LABEL then the options above (formats.md); the map is saved once, only when every one is\n"
    "authored.",
    run});

}  // namespace
}  // namespace semgrasp::cli
