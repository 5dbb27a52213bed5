// semgrasp make-objects: (re)writes the generated bundled objects (mugs, handsets, handles,
// drills made by tools/shapes) into the models directory. Deterministic: same bytes every run.
#include <cstdio>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/common/error.h"
#include "core/mesh/object_model.h"
#include "tools/shapes/catalog.h"
#include "tools/shapes/object_writer.h"
#include "tools/shapes/trial_catalog.h"

namespace semgrasp::cli {
namespace {

int run(const Args& args) {
  if (!args.positionals().empty()) {
    throw UsageError("unexpected argument \"" + args.positionals().front() + "\"");
  }
  const bool trial = args.flag("trial");
  // Trial objects are not bundled: they never go into the models directory by default.
  if (trial && !args.has("out")) throw UsageError("--trial needs --out DIR: trial objects are not written into the models directory");
  const std::string out = args.str("out", defaultModelsDir() + "/objects");
  std::vector<std::string> names = trial ? shapes::trialObjectNames() : shapes::generatedObjectNames();
  if (args.has("only")) names = {args.str("only")};
  for (const auto& name : names) {
    const shapes::GeneratedObject obj = trial ? shapes::buildTrialObject(name) : shapes::buildGeneratedObject(name);  // throws if unknown
    const std::string dir = shapes::writeGeneratedObject(obj, out);
    const Eigen::Vector3d size = obj.mesh.bounds().sizes() * 100.0;
    std::printf("%-18s %-6s %-6s %6zu triangles  %5.1f x %5.1f x %5.1f cm  -> %s\n",
                obj.name.c_str(), obj.objectClass.c_str(), obj.role.c_str(),
                obj.mesh.triangles.size(), size.x(), size.y(), size.z(), dir.c_str());
  }
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{
    "make-objects",
    "write the generated bundled objects (procedural mugs, phones, handles, drills)",
    {{Options{{"out", "DIR", "the models directory's objects/", "where the object folders are written"},
              {"only", "NAME", "", "build only this generated object"},
              {"trial", "", "", "the trial objects instead (not bundled: shapes no rule was drawn from; needs --out)"}}}},
    "Builds every generated object (or only NAME) and writes DIR/NAME/{NAME.obj, object.json,\n"
    "ATTRIBUTION.md}. DIR defaults to the models directory's objects/ folder. Real (copied)\n"
    "objects there are not touched. The output is byte-identical on every run. --trial writes the trial objects\n"
    "instead (a knob, a lever on a wide rose, a cabinet pull, a long bar and lever, a mug, a handset, a drill),\n"
    "each with its part regions, for trying the planner on shapes nothing was tuned to.",
    run});

}  // namespace
}  // namespace semgrasp::cli
