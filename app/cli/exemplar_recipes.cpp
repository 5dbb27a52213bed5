#include "app/cli/exemplar_recipes.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/cli/grasp_io.h"
#include "core/common/error.h"

namespace semgrasp::cli {

std::string exemplarRecipePath(const std::string& modelsDir, const std::string& objectName) {
  return modelsDir + "/objects/" + objectName + "/exemplars.txt";
}

std::vector<ExemplarRecipe> loadExemplarRecipes(const std::string& path) {
  std::vector<ExemplarRecipe> out;
  if (!std::filesystem::exists(path)) return out;
  std::ifstream in(path);
  if (!in) throw FileError(path, "cannot be read");
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    ExemplarRecipe r;
    r.line = n;
    if (const auto hash = text.find('#'); hash != std::string::npos) {
      r.comment = text.substr(hash + 1);
      r.comment.erase(0, r.comment.find_first_not_of(' '));
      text.erase(hash);
    }
    std::stringstream words(text);
    if (!(words >> r.label)) continue;  // blank or comment-only line
    const std::string where = "line " + std::to_string(n) + ": ";
    if (r.label.rfind("--", 0) == 0) throw FileError(path, where + "starts with an option; a line is LABEL then options");
    for (std::string w; words >> w;) r.options.push_back(w);
    // Every option takes a value except the pre-grasp flags (such as --no-table).
    const Options pregrasp = pregraspOptions();
    for (size_t i = 0; i < r.options.size(); ++i) {
      const std::string& o = r.options[i];
      if (o.rfind("--", 0) != 0) throw FileError(path, where + "'" + o + "' is not an option (expected --key)");
      const Option* declared = findOption(pregrasp, o.substr(2));
      if (declared != nullptr && declared->isFlag()) continue;
      if (i + 1 >= r.options.size() || r.options[i + 1].rfind("--", 0) == 0)
        throw FileError(path, where + o + " needs a value");
      ++i;
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace semgrasp::cli
