#pragma once
// A named list of object builders (the bundled catalog, the trial objects): their names in order,
// and a build by name that names the known ones when it fails.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "tools/shapes/generated_object.h"

namespace semgrasp::shapes {

using BuilderTable = std::vector<std::pair<std::string, std::function<GeneratedObject()>>>;

std::vector<std::string> namesOf(const BuilderTable& table);

// Throws InvalidArgument "no KIND named ... (known: ...)" if `name` is not in the table.
GeneratedObject buildNamed(const BuilderTable& table, const std::string& name, const std::string& kind);

}  // namespace semgrasp::shapes
