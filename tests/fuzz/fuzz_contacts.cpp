// The contact set JSON of `semgrasp quality --contacts`, through the command itself: exit 3 is a
// refusal, exit 1 (an internal error) a finding.
#include <cstdlib>

#include "app/cli/commands.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = (semgrasp::fuzz::silence(), true);
  (void)quiet;
  const std::string path = semgrasp::fuzz::writeInput(data, size, "contacts.json");
  if (semgrasp::cli::runSemgrasp({"quality", "--contacts", path}) == semgrasp::cli::kExitFailed) std::abort();
  return 0;
}
