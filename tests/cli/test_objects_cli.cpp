// `semgrasp objects --names` and `--recipes`: what the scripts ask the tool instead of reading
// object.json and exemplars.txt themselves (scripts/make-maps.sh, make-readme-grasps.sh).
#include <gtest/gtest.h>


#include "app/cli/exemplar_recipes.h"
#include "core/mesh/object_model.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
using test::lines;

TEST(ObjectsCli, NamesOfARoleAreThoseWhoseObjectFileSaysSo) {
  std::vector<std::string> sources, targets;
  for (const auto& name : listObjects(test::modelsDir()))
    (loadObject(name, test::modelsDir()).info.role == "source" ? sources : targets).push_back(name);
  ASSERT_GE(sources.size(), 4u);
  ASSERT_GE(targets.size(), 4u);
  const test::CliRun s = test::runCli({"objects", "--role", "source", "--names", "--models", test::modelsDir()});
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(lines(s.out), sources);
  const test::CliRun t = test::runCli({"objects", "--role", "target", "--names", "--models", test::modelsDir()});
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_EQ(lines(t.out), targets);
  EXPECT_TRUE(test::refused({"objects", "--role", "sauce", "--names"}, cli::kExitUsage, "--role must be source or target, got 'sauce'"));
  EXPECT_TRUE(test::refused({"objects", "--names", "--recipes"}, cli::kExitUsage, "--recipes"));
}

TEST(ObjectsCli, RecipesArePrintedAsTheToolReadsThem) {
  std::vector<std::string> want;
  for (const auto& name : listObjects(test::modelsDir())) {
    for (const auto& r : cli::loadExemplarRecipes(cli::exemplarRecipePath(test::modelsDir(), name))) {
      std::string line = name + " " + r.label;
      for (const auto& o : r.options) line += " " + o;
      want.push_back(line);
    }
  }
  ASSERT_GE(want.size(), 5u);
  const test::CliRun all = test::runCli({"objects", "--recipes", "--models", test::modelsDir()});
  ASSERT_EQ(all.code, 0) << all.err;
  EXPECT_EQ(lines(all.out), want);
  for (const auto& l : lines(all.out)) EXPECT_EQ(l.find('#'), std::string::npos) << "comments are the parser's: " << l;
  const test::CliRun mug = test::runCli({"objects", "ycb_025_mug", "--recipes", "--models", test::modelsDir()});
  ASSERT_EQ(mug.code, 0) << mug.err;
  ASSERT_EQ(lines(mug.out).size(), 1u);
  EXPECT_EQ(lines(mug.out)[0].rfind("ycb_025_mug pour-water --", 0), 0u) << mug.out;
}

}  // namespace
}  // namespace semgrasp
