// The layering, checked on every source file: the stages of core/ in the order core/layers.txt
// gives, and the arrows between core, widgets, the app and the CLI. An include against them fails
// here, naming the file, the line and the rule (Layering.AnUpwardIncludeIsCaught shows it).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kRoot = fs::path(SEMGRASP_TEST_DATA_DIR).parent_path().parent_path();

struct Source {
  std::string path;  // relative to the root, e.g. "core/mesh/mesh_loader.cpp"
  std::string text;
};

std::vector<std::string> readStages() {
  std::ifstream in(kRoot / "core" / "layers.txt");
  std::vector<std::string> stages;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') stages.push_back(line.substr(0, line.find_first_of(" \t")));
  return stages;
}

std::vector<Source> readTree() {
  std::vector<Source> out;
  for (const char* top : {"core", "widgets", "app", "tools"}) {
    if (!fs::exists(kRoot / top)) continue;
    for (const auto& e : fs::recursive_directory_iterator(kRoot / top)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
      std::ifstream in(e.path());
      std::ostringstream ss;
      ss << in.rdbuf();
      out.push_back({fs::relative(e.path(), kRoot).generic_string(), ss.str()});
    }
  }
  return out;
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// Every broken rule, one line each: "core/mesh/a.cpp:3 includes core/planning/b.h: ...".
std::vector<std::string> violations(const std::vector<Source>& tree, const std::vector<std::string>& stages) {
  std::map<std::string, size_t> rank;
  for (size_t i = 0; i < stages.size(); ++i) rank[stages[i]] = i;
  const std::regex include(R"(^\s*#\s*include\s*([<"])([^">]+)[">])");
  std::vector<std::string> found;
  for (const Source& s : tree) {
    const bool inCore = startsWith(s.path, "core/");
    const bool header = s.path.size() > 2 && s.path.substr(s.path.size() - 2) == ".h";
    const bool internal = s.path.find("/internal/") != std::string::npos;
    std::string stage;
    if (inCore) stage = s.path.substr(5, s.path.find('/', 5) - 5);
    if (inCore && !rank.count(stage)) found.push_back(s.path + ": stage '" + stage + "' is not in core/layers.txt");
    std::istringstream lines(s.text);
    int n = 0;
    for (std::string line; std::getline(lines, line);) {
      ++n;
      std::smatch m;
      if (!std::regex_search(line, m, include)) continue;
      const std::string target = m[2];
      const bool quoted = m[1] == "\"";
      auto fail = [&](const std::string& why) {
        found.push_back(s.path + ":" + std::to_string(n) + " includes " + target + ": " + why);
      };
      const bool qtOrVtk = startsWith(target, "Q") || startsWith(target, "vtk") || startsWith(target, "qt");
      if (inCore && !quoted && qtOrVtk) fail("core has no Qt and no VTK");
      if (inCore && header && !internal && startsWith(target, "nlohmann/"))
        fail("a public core header exposes Eigen and the standard library only (internal/ headers may use JSON)");
      if (target.find("/internal/") != std::string::npos && (!inCore || header) && !internal)
        fail("internal/ headers are for core's .cpp files");
      if (!quoted) continue;
      if (inCore) {
        if (!startsWith(target, "core/")) {
          fail("core includes only core");
          continue;
        }
        const std::string to = target.substr(5, target.find('/', 5) - 5);
        if (rank.count(stage) && rank.count(to) && rank[to] > rank[stage])
          fail("stage " + stage + " is below " + to + " in core/layers.txt");
      } else if (startsWith(s.path, "widgets/")) {
        if (startsWith(target, "app/")) fail("widgets do not know the app");
      } else if (startsWith(s.path, "app/session/")) {
        if (startsWith(target, "widgets/") || startsWith(target, "app/gui/") || startsWith(target, "app/cli/"))
          fail("the session has no window and no CLI");
      } else if (startsWith(s.path, "app/gui/")) {
        if (startsWith(target, "app/cli/")) fail("the app does not contain the CLI");
      } else if (startsWith(s.path, "app/cli/")) {
        if (startsWith(target, "widgets/") || startsWith(target, "app/gui/")) fail("the CLI has no widgets");
      } else if (startsWith(s.path, "tools/")) {
        if (startsWith(target, "widgets/") || startsWith(target, "app/")) fail("tools use core only");
      }
    }
  }
  return found;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

}  // namespace

TEST(Layering, EveryIncludeFollowsTheArrows) {
  const auto stages = readStages();
  ASSERT_GE(stages.size(), 10u) << "core/layers.txt is missing or short";
  const auto tree = readTree();
  ASSERT_GT(tree.size(), 150u);
  const auto bad = violations(tree, stages);
  EXPECT_TRUE(bad.empty()) << joined(bad);
}

TEST(Layering, AnUpwardIncludeIsCaught) {
  const auto stages = readStages();
  auto tree = readTree();
  const size_t before = violations(tree, stages).size();
  // The cycle this layering removed (authoring reading planning's task checks), a window reaching
  // into the CLI, JSON in a public header, and Qt in core: each is one more finding.
  tree.push_back({"core/semantic/extra.cpp", "#include \"core/planning/semantic_planner.h\"\n"});
  tree.push_back({"app/gui/extra.cpp", "#include <QWidget>\n#include \"app/cli/plan_io.h\"\n"});
  tree.push_back({"core/mesh/extra.h", "#pragma once\n#include <nlohmann/json.hpp>\n"});
  tree.push_back({"core/map/extra.cpp", "#include <QString>\n"});
  tree.push_back({"widgets/extra.cpp", "#include \"core/common/internal/json_pose.h\"\n"});
  const auto bad = violations(tree, stages);
  ASSERT_EQ(bad.size(), before + 5) << joined(bad);
  EXPECT_NE(joined(bad).find("core/semantic/extra.cpp:1 includes core/planning/semantic_planner.h: stage semantic is below planning"),
            std::string::npos)
      << joined(bad);
  EXPECT_NE(joined(bad).find("app/gui/extra.cpp:2 includes app/cli/plan_io.h: the app does not contain the CLI"), std::string::npos);
}
