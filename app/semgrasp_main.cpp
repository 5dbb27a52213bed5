// The `semgrasp` command-line tool: a thin shell over the commands in app/cli.
#include "app/cli/commands.h"

int main(int argc, char** argv) {
  return semgrasp::cli::runSemgrasp(semgrasp::cli::Argv(argv + 1, argv + argc));
}
