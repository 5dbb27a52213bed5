// The task vocabulary (core/vocabulary/task_vocabulary.h): one table that the checks, the
// planner, the object set-up and the docs read. These tests hold its readers to it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/grasp/task_constraints.h"
#include "core/mesh/object_setup.h"
#include "core/vocabulary/task_vocabulary.h"

namespace semgrasp {
namespace {
namespace fs = std::filesystem;

TEST(TaskVocabulary, EveryEntryNamesItsPartsItsAimAndARule) {
  ASSERT_EQ(taskVocabulary().size(), 5u) << "the paper's Table 1 has five tasks";
  for (const TaskEntry& e : taskVocabulary()) {
    EXPECT_EQ(findTask(e.task), &e) << e.task;
    EXPECT_FALSE(e.parts.empty()) << e.task;
    EXPECT_EQ(partsOfTask(e.task), e.parts) << e.task;
    EXPECT_EQ(taskTargetPart(e.task), e.aimPart) << e.task;
    // A rule that says where not to be has nothing to aim at; every other aims at one of its parts.
    if (e.rule == TaskRule::KeepClear) {
      EXPECT_EQ(e.aimPart, "") << e.task;
    } else {
      EXPECT_NE(std::find(e.parts.begin(), e.parts.end(), e.aimPart), e.parts.end()) << e.task;
    }
    if (e.rule == TaskRule::PowerAtMiddle || e.rule == TaskRule::HookAtMiddle) {
      EXPECT_EQ(e.parts.size(), 2u) << e.task << ": the part and its middle";
    }
    const auto tasks = tasksOfClass(e.objectClass);
    EXPECT_NE(std::find(tasks.begin(), tasks.end(), e.task), tasks.end()) << e.task;
    ASSERT_FALSE(e.sentence.empty());
    EXPECT_EQ(e.sentence.back(), '.') << e.task << ": one sentence";
  }
  EXPECT_EQ(findTask("rim-hook"), nullptr) << "a free-form label is not a task";
  EXPECT_TRUE(partsOfTask("rim-hook").empty());
  EXPECT_TRUE(tasksOfClass("chair").empty());
  EXPECT_EQ(tasksOfClass("handle"), (std::vector<std::string>{"pull-push", "push-sideways"}));
}

TEST(TaskVocabulary, TheObjectClassesAreTheTablesClasses) {
  EXPECT_EQ(taskClasses(), (std::vector<std::string>{"mug", "phone", "handle", "drill"}));
  // The object set-up accepts exactly these (and none).
  const std::string mesh = (fs::path(SEMGRASP_TEST_DATA_DIR).parent_path().parent_path() / "models" / "objects" /
                            "mug_wide" / "mug_wide.obj").string();
  for (const std::string& c : taskClasses()) EXPECT_NO_THROW(setUpObject(mesh, {"a", c, 1.0, Eigen::Vector3d::Zero()})) << c;
  EXPECT_NO_THROW(setUpObject(mesh, {"a", "", 1.0, Eigen::Vector3d::Zero()}));
  EXPECT_THROW(setUpObject(mesh, {"a", "chair", 1.0, Eigen::Vector3d::Zero()}), InvalidArgument);
}

// docs/method.md states each task's rule as the table does, so the two cannot drift apart.
TEST(TaskVocabulary, MethodDocsStateEachRuleAsTheTableDoes) {
  const fs::path root = fs::path(SEMGRASP_TEST_DATA_DIR).parent_path().parent_path();
  const std::string doc = readFileBytes((root / "docs" / "method.md").string());
  for (const TaskEntry& e : taskVocabulary()) {
    const std::string line = "  - " + e.task + " (" + e.objectClass + "): " + e.sentence;
    EXPECT_NE(doc.find(line), std::string::npos) << "docs/method.md lacks: " << line;
  }
}

}  // namespace
}  // namespace semgrasp
