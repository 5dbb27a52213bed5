#include "tools/shapes/builder_table.h"

#include "core/common/error.h"

namespace semgrasp::shapes {

std::vector<std::string> namesOf(const BuilderTable& table) {
  std::vector<std::string> names;
  for (const auto& [name, build] : table) names.push_back(name);
  return names;
}

GeneratedObject buildNamed(const BuilderTable& table, const std::string& name, const std::string& kind) {
  std::string known;
  for (const auto& [n, build] : table) {
    if (n == name) return build();
    known += (known.empty() ? "" : ", ") + n;
  }
  throw InvalidArgument("no " + kind + " named \"" + name + "\" (known: " + known + ")");
}

}  // namespace semgrasp::shapes
