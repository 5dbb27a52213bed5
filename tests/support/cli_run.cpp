#include "tests/support/cli_run.h"

#include <iostream>
#include <sstream>

namespace semgrasp::test {

CliRun runCli(const cli::Argv& argv) {
  std::ostringstream out, err;
  std::streambuf* oldOut = std::cout.rdbuf(out.rdbuf());
  std::streambuf* oldErr = std::cerr.rdbuf(err.rdbuf());
  CliRun r;
  try {
    r.code = cli::runSemgrasp(argv);
  } catch (...) {
    std::cout.rdbuf(oldOut);
    std::cerr.rdbuf(oldErr);
    throw;
  }
  std::cout.rdbuf(oldOut);
  std::cerr.rdbuf(oldErr);
  r.out = out.str();
  r.err = err.str();
  return r;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace semgrasp::test

namespace semgrasp::test {

::testing::AssertionResult refused(const cli::Argv& argv, int code, const std::string& says) {
  const CliRun r = runCli(argv);
  std::string line;
  for (const auto& a : argv) line += (line.empty() ? "" : " ") + a;
  if (r.code != code)
    return ::testing::AssertionFailure() << "semgrasp " << line << ": exit " << r.code << ", expected " << code << "; stderr: " << r.err;
  if (r.err.find(says) == std::string::npos)
    return ::testing::AssertionFailure() << "semgrasp " << line << ": stderr lacks \"" << says << "\": " << r.err;
  return ::testing::AssertionSuccess();
}

}  // namespace semgrasp::test
