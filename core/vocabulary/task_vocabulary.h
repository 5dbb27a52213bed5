#pragma once
// The class -> task -> part vocabulary of the paper's Table 1, as data: which classes have which
// tasks, the parts each task's check reads, the part a grasp for it is centred on, the rule its
// check applies and that rule in one sentence. The checks (core/grasp/task_constraints.h), the
// planner's fit prediction and aim, the object set-up's class list, the app's Object panel and
// the docs read it here. Adding a task is one entry below plus, for a new rule, its check.
#include <string>
#include <vector>

namespace semgrasp {

// The geometric tests of core/grasp/task_constraints.cpp, one per kind of constraint.
enum class TaskRule {
  KeepClear,      // no part of the hand over the task's part (a mug's opening)
  HeldByPart,     // every contact on the part, from at least two sides of the hand
  PowerAtMiddle,  // the palm side and every finger touch, at the middle third of the part
  HookAtMiddle,   // two fingers curl behind the bar, the palm free, at the middle third
};

struct TaskEntry {
  std::string task;                // the grasp label, e.g. "pour-water"
  std::string objectClass;         // the class that has it, e.g. "mug"
  std::vector<std::string> parts;  // the part regions its check reads, the main one first
  std::string aimPart;             // the part a grasp is centred on; "" when the rule says where not to be
  TaskRule rule = TaskRule::HeldByPart;
  std::string sentence;            // the paper's constraint, as docs/method.md states it
};

// Every task, in Table 1's order.
const std::vector<TaskEntry>& taskVocabulary();

// The entry of `task`, or nullptr for a label that is not one of Table 1's tasks.
const TaskEntry* findTask(const std::string& task);

// The classes that have tasks, each once, in the table's order.
const std::vector<std::string>& taskClasses();

// The tasks of a class, in the table's order; empty for a class with none.
std::vector<std::string> tasksOfClass(const std::string& objectClass);

}  // namespace semgrasp
