// semgrasp db list | show | export: the semantic grasp database, as a robot would query it.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/figures.h"
#include "core/database/grasp_database.h"

namespace semgrasp::cli {
namespace {

void printRow(const DbGrasp& g) {
  const std::string robust = measuredFigure(g.robustness, 2);
  std::printf("  id %-5lld %-22s %-15s rank %d  epsilon %s  robustness %s  volume %.4g  distance %.4f  plan %lld  %s\n",
              static_cast<long long>(g.id), g.object.c_str(), g.label.c_str(), g.rank, fixedFigure(g.epsilon, 4).c_str(),
              robust.c_str(), g.volume, g.distance,
              static_cast<long long>(g.planId), g.createdUtc.c_str());
}

int run(const Args& args) {
  const std::string& sub = subcommandOf(args, "db", "list, show, export", "DB");
  const std::string& path = args.positionals()[1];
  const GraspDatabase db(path, DbAccess::ReadOnly);
  if (sub == "list") {
    const auto rows = db.all();
    std::printf("%s: %zu grasps\n", path.c_str(), rows.size());
    for (const auto& g : rows) printRow(g);
    return 0;
  }
  if (sub == "show") {
    if (args.has("id")) {
      const DbGrasp g = db.get(args.integer("id", 0));
      printRow(g);
      std::printf("%s\n", nlohmann::json::parse(g.grasp).dump(2).c_str());
      return 0;
    }
    const auto rows = db.find(args.required("object"), args.required("label"));
    std::printf("%zu grasps for %s / %s, best first\n", rows.size(), args.str("object").c_str(), args.str("label").c_str());
    for (const auto& g : rows) printRow(g);
    return 0;
  }
  const DbGrasp g = db.get(args.integer("id", 0));
  writeFileAtomically(args.required("output"), exportMoveItGrasp(g) + "\n");
  std::printf("grasp %lld (%s, %s) -> %s (moveit_msgs/Grasp fields)\n", static_cast<long long>(g.id), g.object.c_str(),
              g.label.c_str(), args.str("output").c_str());
  return 0;
}

Option idOption() { return {"id", "N", "", "a grasp's id (db list shows them)", true}; }

SEMGRASP_COMMAND(CommandInfo{
    "db", "the semantic grasp database: list, show by object and task, export for MoveIt",
    {{Options{}, "DB", "list"},
     {Options{Option("object", "OBJECT", "", "the target the grasps were planned on", true).inGroup("which"),
              Option("label", "TASK", "", "their task", true).under("object"), idOption().inGroup("which")},
      "DB", "show"},
     {Options{idOption(), {"output", "FILE.json", "", "where to write it", true}}, "DB", "export",
      "(fields of moveit_msgs/Grasp)"}},
    "", run});

}  // namespace
}  // namespace semgrasp::cli
