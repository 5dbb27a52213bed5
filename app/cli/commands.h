#pragma once
// The sub-commands of `semgrasp`. Each cmd_*.cpp registers itself with SEMGRASP_COMMAND; a
// command returns the exit code and reports bad input by throwing semgrasp::Error.
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace semgrasp::cli {

using Argv = std::vector<std::string>;

struct CommandInfo {
  std::string name;
  std::string summary;  // one line for `semgrasp help`
  std::string usage;    // full usage text for `semgrasp help NAME` / NAME --help
  std::function<int(const Argv&)> run;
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
