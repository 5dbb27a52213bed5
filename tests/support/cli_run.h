#pragma once
// Runs a `semgrasp` command in-process and keeps what it printed, so that a refusal test can
// assert the message as well as the exit status.
#include <string>
#include <vector>

#include "app/cli/commands.h"

namespace semgrasp::test {

struct CliRun {
  int code = 0;
  std::string out, err;  // what went to std::cout and std::cerr
};

CliRun runCli(const cli::Argv& argv);

// What a command printed, a line each (without the newlines).
std::vector<std::string> lines(const std::string& text);

}  // namespace semgrasp::test

#include <gtest/gtest.h>

namespace semgrasp::test {

// Success when the command exits with `code` and its stderr holds `says` (a refusal must name
// its problem: an exit status alone would also pass for a renamed option).
::testing::AssertionResult refused(const cli::Argv& argv, int code, const std::string& says);

}  // namespace semgrasp::test
