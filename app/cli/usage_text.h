#pragma once
// The usage of a command, generated from its declared options: the lines `semgrasp help NAME`,
// `NAME --help` and a usage error print, and the list of options with their defaults.
#include <string>

#include "app/cli/commands.h"

namespace semgrasp::cli {

constexpr size_t kUsageWidth = 110;  // columns; continuation lines are indented under the command

// "semgrasp plan --map MAP --target OBJECT --task LABEL [--yaw DEG] ...", wrapped.
std::string usageLines(const std::string& command, const UsageForm& form, size_t width = kUsageWidth);

// Every form's usage lines, then the command's notes (indented by two spaces).
std::string usageText(const CommandInfo& info);

// usageText, then every option: its value, what it does and its default.
std::string helpText(const CommandInfo& info);

}  // namespace semgrasp::cli
