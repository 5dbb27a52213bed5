// semgrasp objects: the bundled objects with their class, role, size and parts; for scripts, only
// their names or their exemplar recipes, so nothing outside the tool reads object.json or
// exemplars.txt.
#include <cstdio>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/exemplar_recipes.h"
#include "app/cli/output.h"
#include "core/common/error.h"

namespace semgrasp::cli {
namespace {

void printTable(const std::vector<ObjectModel>& objects) {
  std::printf("%-22s %-7s %-7s %9s  %-22s %s\n", "name", "class", "role", "triangles", "size x*y*z (cm)", "parts");
  for (const auto& o : objects) {
    const Eigen::Vector3d s = o.mesh.bounds().sizes() * 100.0;
    std::string parts;
    for (const auto& p : o.info.parts) parts += (parts.empty() ? "" : ",") + p.name;
    char size[64];
    std::snprintf(size, sizeof size, "%.1f x %.1f x %.1f", s.x(), s.y(), s.z());
    std::printf("%-22s %-7s %-7s %9zu  %-22s %s\n", o.info.name.c_str(), o.info.objectClass.c_str(), o.info.role.c_str(),
                o.mesh.triangles.size(), size, parts.c_str());
  }
}

// One line per recipe, NAME LABEL OPTIONS..., read by the tool's own parser (comments and blank
// lines gone, each option checked), so that a script only splits words. Lines for scripts go to
// std::cout, as help's do, where the tests read them.
void printRecipes(const std::vector<ObjectModel>& objects, const std::string& models) {
  for (const auto& o : objects) {
    for (const ExemplarRecipe& r : loadExemplarRecipes(exemplarRecipePath(models, o.info.name))) {
      std::string line = o.info.name + " " + r.label;
      for (const auto& w : r.options) line += " " + w;
      std::cout << line << '\n';
    }
  }
}

nlohmann::json toJson(const ObjectModel& o) {
  const Eigen::Vector3d s = o.mesh.bounds().sizes();
  nlohmann::json pj = nlohmann::json::array();
  for (const auto& p : o.info.parts) pj.push_back(p.name);
  return {{"name", o.info.name}, {"class", o.info.objectClass}, {"role", o.info.role}, {"triangles", o.mesh.triangles.size()},
          {"size_m", {s.x(), s.y(), s.z()}}, {"content_hash", o.contentHash()}, {"parts", pj}, {"attribution", o.info.attribution}};
}

int run(const Args& args) {
  const std::string dir = modelsDirFrom(args);
  const std::string role = args.str("role", "");
  if (!role.empty() && role != "source" && role != "target")
    throw UsageError("--role must be source or target, got '" + role + "'");
  const std::vector<std::string> names = args.positionals().empty() ? listObjects(dir) : args.positionals();
  std::vector<ObjectModel> objects;
  for (const auto& name : names) {
    ObjectModel o = loadObject(name, dir);
    if (role.empty() || o.info.role == role) objects.push_back(std::move(o));
  }
  if (args.flag("names")) {
    for (const auto& o : objects) std::cout << o.info.name << '\n';
  } else if (args.flag("recipes")) {
    printRecipes(objects, dir);
  } else {
    printTable(objects);
  }
  if (args.has("json")) {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& o : objects) all.push_back(toJson(o));
    writeJson(args.str("json"), {{"objects", all}});
  }
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{
    "objects", "list the bundled objects (or describe the ones named)",
    {{Options{{"role", "ROLE", "", "only the objects of this role: source or target"},
              Option{"names", "", "", "print only their names, one per line"}.inGroup("print"),
              Option{"recipes", "", "", "print their exemplar recipes, one 'NAME LABEL OPTIONS...' per line"}.inGroup("print"),
              {"json", "FILE", "", "write the list as JSON"},
              modelsOption()},
      "[NAME...]"}},
    "--names and --recipes are for scripts: the recipes are read and checked by the tool's own parser of\n"
    "exemplars.txt, so a script only splits each line into words.",
    run});

}  // namespace
}  // namespace semgrasp::cli
