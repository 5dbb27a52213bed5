#include "core/vocabulary/task_vocabulary.h"

#include <algorithm>

namespace semgrasp {

const std::vector<TaskEntry>& taskVocabulary() {
  static const std::vector<TaskEntry> table = {
      {"pour-water", "mug", {"opening"}, "", TaskRule::KeepClear, "No part of the hand is over the mug's opening."},
      {"answer-call", "phone", {"grip"}, "grip", TaskRule::HeldByPart, "The hand holds the handset by its grip."},
      {"pull-push", "handle", {"grip", "grip_mid"}, "grip_mid", TaskRule::PowerAtMiddle,
       "A power grasp at the middle of the grip: the palm and all three fingers hold it."},
      {"push-sideways", "handle", {"grip", "grip_mid"}, "grip_mid", TaskRule::HookAtMiddle,
       "A hook: at least two fingers hold the bar in their curl, and the palm is free."},
      {"hold-and-drill", "drill", {"grip"}, "grip", TaskRule::HeldByPart, "The hand holds the drill by its grip."},
  };
  return table;
}

const TaskEntry* findTask(const std::string& task) {
  for (const TaskEntry& e : taskVocabulary())
    if (e.task == task) return &e;
  return nullptr;
}

const std::vector<std::string>& taskClasses() {
  static const std::vector<std::string> classes = [] {
    std::vector<std::string> out;
    for (const TaskEntry& e : taskVocabulary())
      if (std::find(out.begin(), out.end(), e.objectClass) == out.end()) out.push_back(e.objectClass);
    return out;
  }();
  return classes;
}

std::vector<std::string> tasksOfClass(const std::string& objectClass) {
  std::vector<std::string> out;
  for (const TaskEntry& e : taskVocabulary())
    if (e.objectClass == objectClass) out.push_back(e.task);
  return out;
}

}  // namespace semgrasp
