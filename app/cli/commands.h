#pragma once
// The sub-commands of `semgrasp`. Each cmd_*.cpp registers itself with SEMGRASP_COMMAND,
// declaring its options once (app/cli/options.h); the command line reaches it already read
// against them. A command returns the exit code and reports bad input by throwing semgrasp::Error.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/options.h"

namespace semgrasp::cli {

using Argv = std::vector<std::string>;

struct CommandInfo {
  std::string name;
  std::string summary;           // one line for `semgrasp help`
  std::vector<UsageForm> forms;  // its options; the usage lines are generated from them
  std::string notes;             // what the usage lines cannot say, printed after them
  std::function<int(const Args&)> run;
};

bool registerCommand(CommandInfo info);
const std::map<std::string, CommandInfo>& commands();

// Exit statuses (listed by `semgrasp help`): a usage error is the command line's own fault, an
// input error that of a file or value it names, so scripts and tests can tell them apart.
constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;     // an internal error
constexpr int kExitUsage = 2;      // UsageError
constexpr int kExitInput = 3;      // InvalidArgument, FileError
constexpr int kExitCancelled = 130;

// Runs `semgrasp ARGV...` in-process (used by main and by the CLI tests). Prints errors to stderr.
int runSemgrasp(const Argv& argv);

}  // namespace semgrasp::cli

#define SEMGRASP_CONCAT_INNER(a, b) a##b
#define SEMGRASP_CONCAT(a, b) SEMGRASP_CONCAT_INNER(a, b)
#define SEMGRASP_COMMAND(...) \
  static const bool SEMGRASP_CONCAT(semgrasp_command_registered_, __LINE__) = ::semgrasp::cli::registerCommand(__VA_ARGS__)
