// semgrasp objects: the bundled objects with their class, role, size and parts.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/output.h"

namespace semgrasp::cli {
namespace {

int run(const Args& args) {
  const std::string dir = modelsDirFrom(args);
  nlohmann::json all = nlohmann::json::array();
  std::printf("%-22s %-7s %-7s %9s  %-22s %s\n", "name", "class", "role", "triangles", "size x*y*z (cm)", "parts");
  const std::vector<std::string> names = args.positionals().empty() ? listObjects(dir) : args.positionals();
  for (const auto& name : names) {
    const ObjectModel o = loadObject(name, dir);
    const Eigen::Vector3d s = o.mesh.bounds().sizes() * 100.0;
    std::string parts;
    nlohmann::json pj = nlohmann::json::array();
    for (const auto& p : o.info.parts) {
      parts += (parts.empty() ? "" : ",") + p.name;
      pj.push_back(p.name);
    }
    char size[64];
    std::snprintf(size, sizeof size, "%.1f x %.1f x %.1f", s.x(), s.y(), s.z());
    std::printf("%-22s %-7s %-7s %9zu  %-22s %s\n", o.info.name.c_str(), o.info.objectClass.c_str(), o.info.role.c_str(),
                o.mesh.triangles.size(), size, parts.c_str());
    all.push_back({{"name", o.info.name}, {"class", o.info.objectClass}, {"role", o.info.role},
                   {"triangles", o.mesh.triangles.size()}, {"size_m", {s.x() / 100, s.y() / 100, s.z() / 100}},
                   {"content_hash", o.contentHash}, {"parts", pj}, {"attribution", o.info.attribution}});
  }
  if (args.has("json")) writeJson(args.str("json"), {{"objects", all}});
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{"objects", "list the bundled objects (or describe the ones named)",
                             {{Options{{"json", "FILE", "", "write the list as JSON"}, modelsOption()}, "[NAME...]"}}, "",
                             run});

}  // namespace
}  // namespace semgrasp::cli
