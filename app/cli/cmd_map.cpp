// semgrasp map show | remove-grasp: what a map holds, and taking one semantic grasp out.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "core/common/error.h"
#include "core/common/figures.h"
#include "core/map/map_io.h"

namespace semgrasp::cli {
namespace {

int show(const Args& args, const std::string& path) {
  const AffordanceMap map = loadMap(path);
  std::printf("%s: %s (%s), %zu entries, built %s by SemGrasp %s\n", path.c_str(), map.meta.objectName.c_str(),
              map.meta.objectClass.c_str(), map.size(), map.meta.createdUtc.c_str(), map.meta.programVersion.c_str());
  nlohmann::json grasps = nlohmann::json::array();
  for (size_t i = 0; i < map.size(); ++i) {
    const MapEntry& e = map.entries[i];
    for (size_t k = 0; k < e.grasps.size(); ++k) {
      const GraspRecord& sg = e.grasps[k];
      std::printf("  entry %5zu (lat %4g, lon %5g) #%zu  %-16s epsilon %s  volume %.4g  %zu tactile contacts\n", i,
                  e.direction.latDeg, e.direction.lonDeg, k, sg.label.c_str(), fixedFigure(sg.epsilon, 4).c_str(), sg.volume,
                  sg.tactileContacts.size());
      nlohmann::json joints = nlohmann::json::object();
      for (size_t j = 0; j < sg.joints.size(); ++j) joints[sg.jointNames[j]] = sg.joints[j];  // name -> radians
      grasps.push_back({{"entry", i}, {"index", k}, {"label", sg.label}, {"lat_deg", e.direction.latDeg},
                        {"lon_deg", e.direction.lonDeg}, {"epsilon", sg.epsilon}, {"volume", sg.volume}, {"joints", joints}});
    }
  }
  if (grasps.empty()) std::printf("  no semantic grasps yet (semgrasp author adds them)\n");
  if (args.has("json")) writeJson(args.str("json"), {{"map", path}, {"object", map.meta.objectName}, {"grasps", grasps}});
  return 0;
}

int removeGrasp(const Args& args, const std::string& path) {
  AffordanceMap map = loadMap(path);
  const int entry = args.integer("entry", -1);
  const std::string label = removeGrasp(map, entry, args.integer("index", 0)).label;
  saveMap(map, path);
  std::printf("removed '%s' from entry %d of %s\n", label.c_str(), entry, path.c_str());
  return 0;
}

int run(const Args& args) {
  subcommandOf(args, "map", "show, remove-grasp", "MAP");
  const std::string& path = args.positionals()[1];
  return args.form() == "show" ? show(args, path) : removeGrasp(args, path);
}

SEMGRASP_COMMAND(CommandInfo{
    "map", "list a map's semantic grasps, or remove one",
    {{Options{{"json", "FILE", "", "write the grasps as JSON"}}, "MAP", "show"},
     {Options{{"entry", "I", "", "the map entry holding the grasp (map show lists them)", true},
              {"index", "K", "0", "the grasp's place in the entry's bag"}},
      "MAP", "remove-grasp"}},
    "", run});

}  // namespace
}  // namespace semgrasp::cli
