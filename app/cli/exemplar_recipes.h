#pragma once
// The recipes of a source object's bundled exemplar grasps: `models/objects/NAME/exemplars.txt`,
// one grasp per line, a task label then the `semgrasp author` options that make it ('#' starts a
// comment). scripts/make-maps.sh and `semgrasp demo` both read it, so there is one source of truth.
#include <string>
#include <vector>

namespace semgrasp::cli {

struct ExemplarRecipe {
  std::string label;
  std::vector<std::string> options;  // e.g. {"--approach", "5,270", "--roll", "90"}
  std::string comment;               // what the line says the grasp is
  int line = 0;
};

std::string exemplarRecipePath(const std::string& modelsDir, const std::string& objectName);

// Empty when the object has no recipe file. A line that does not start with a label or whose
// options are not `--key value` pairs is a FileError naming the file and the line.
std::vector<ExemplarRecipe> loadExemplarRecipes(const std::string& path);

}  // namespace semgrasp::cli
