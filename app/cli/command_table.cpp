#include <cstdio>
#include <exception>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/usage_text.h"
#include "core/common/error.h"

namespace semgrasp::cli {
namespace {
std::map<std::string, CommandInfo>& table() {
  static std::map<std::string, CommandInfo> t;
  return t;
}

void printHelp() {
  std::cout << "semgrasp — semantic grasp planning (Dang & Allen 2014), headless tool\n\n"
               "usage: semgrasp COMMAND [options]   (semgrasp help COMMAND for details)\n\ncommands:\n";
  for (const auto& [name, info] : table()) std::printf("  %-15s %s\n", name.c_str(), info.summary.c_str());
  std::cout << "\nexit status:\n"
               "  0    done\n"
               "  1    failed (an internal error: please report it)\n"
               "  2    usage error: the command line cannot be read as the command's (an unknown command,\n"
               "       option or subcommand; a value missing, malformed, or in conflict with another)\n"
               "  3    input error: what a well-formed command line names cannot be used (a file that cannot\n"
               "       be read or trusted; an unknown object, task, label or method; a number out of range).\n"
               "       The message names the file or value and the problem; nothing was changed on disk\n"
               "  130  cancelled (Ctrl-C); a command that reports partial results says so\n";
}
}  // namespace

bool registerCommand(CommandInfo info) {
  const std::string name = info.name;
  table()[name] = std::move(info);
  return true;
}

const std::map<std::string, CommandInfo>& commands() { return table(); }

int runSemgrasp(const Argv& argv) {
  if (argv.empty() || argv[0] == "help" || argv[0] == "--help" || argv[0] == "-h") {
    if (argv.size() >= 2 && table().count(argv[1]) != 0) {
      std::cout << helpText(table().at(argv[1])) << '\n';
      return 0;
    }
    printHelp();
    return argv.empty() ? kExitUsage : kExitOk;
  }
  if (argv[0] == "--version") {
    std::cout << "semgrasp " << SEMGRASP_CLI_VERSION << '\n';
    return 0;
  }
  const auto it = table().find(argv[0]);
  if (it == table().end()) {
    std::cerr << "semgrasp: unknown command \"" << argv[0] << "\" (try: semgrasp help)\n";
    return kExitUsage;
  }
  const Argv rest(argv.begin() + 1, argv.end());
  for (const auto& a : rest) {
    if (a == "--help" || a == "-h") {
      std::cout << helpText(it->second) << '\n';
      return 0;
    }
  }
  try {
    return it->second.run(Args::inForms(rest, it->second.forms));
  } catch (const UsageError& e) {
    std::cerr << "semgrasp " << argv[0] << ": " << e.what() << "\nusage:\n" << usageText(it->second)
              << "\n(semgrasp help " << argv[0] << " lists the options with their defaults)\n";
    return kExitUsage;
  } catch (const InvalidArgument& e) {
    std::cerr << "semgrasp " << argv[0] << ": " << e.what() << '\n';
    return kExitInput;
  } catch (const FileError& e) {
    std::cerr << "semgrasp " << argv[0] << ": " << e.what() << '\n';
    return kExitInput;
  } catch (const Cancelled&) {
    std::cerr << "semgrasp " << argv[0] << ": cancelled\n";
    return kExitCancelled;
  } catch (const std::exception& e) {
    std::cerr << "semgrasp " << argv[0] << ": error: " << e.what() << '\n';
    return kExitFailed;
  }
}

}  // namespace semgrasp::cli
