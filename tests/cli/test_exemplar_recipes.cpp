// The bundled exemplar recipes (models/objects/*/exemplars.txt) and their reader.
#include <gtest/gtest.h>

#include "app/cli/exemplar_recipes.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/mesh/object_model.h"
#include "core/grasp/task_constraints.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
using cli::loadExemplarRecipes;

TEST(ExemplarRecipes, ReadsLabelsOptionsAndComments) {
  const std::string path = test::tempDir("recipes") + "/exemplars.txt";
  writeFileAtomically(path, "# header\n\npour-water --approach 5,270 --roll 90   # a side wrap\nx --no-table --aim -0.1,0,0\n");
  const auto r = loadExemplarRecipes(path);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].label, "pour-water");
  EXPECT_EQ(r[0].options, (std::vector<std::string>{"--approach", "5,270", "--roll", "90"}));
  EXPECT_EQ(r[0].comment, "a side wrap");
  EXPECT_EQ(r[0].line, 3);
  EXPECT_EQ(r[1].options, (std::vector<std::string>{"--no-table", "--aim", "-0.1,0,0"}));
  EXPECT_TRUE(loadExemplarRecipes(path + ".absent").empty()) << "no file: no exemplars";
}

TEST(ExemplarRecipes, BadLinesNameTheFileAndLine) {
  const std::string path = test::tempDir("recipes_bad") + "/exemplars.txt";
  for (const char* text : {"ok --roll 90\n--approach 5,270\n", "ok --roll 90\nx --roll\n", "ok --roll 90\nx 90\n"}) {
    writeFileAtomically(path, text);
    try {
      loadExemplarRecipes(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const FileError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
  }
}

// Every bundled recipe is on a source object and names a task of its class.
TEST(ExemplarRecipes, BundledRecipesNameTasksOfTheirClass) {
  size_t n = 0;
  for (const auto& name : listObjects(test::modelsDir())) {
    const auto recipes = loadExemplarRecipes(cli::exemplarRecipePath(test::modelsDir(), name));
    if (recipes.empty()) continue;
    const ObjectModel o = loadObject(name, test::modelsDir());
    EXPECT_EQ(o.info.role, "source") << name;
    const auto tasks = tasksOfClass(o.info.objectClass);
    for (const auto& r : recipes) {
      EXPECT_NE(std::find(tasks.begin(), tasks.end(), r.label), tasks.end()) << name << ": " << r.label;
      ++n;
    }
  }
  EXPECT_GE(n, 3u);
}

}  // namespace
}  // namespace semgrasp
