// The exemplar recipes (models/objects/*/exemplars.txt).
#include "app/cli/exemplar_recipes.h"
#include "core/common/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    semgrasp::cli::loadExemplarRecipes(semgrasp::fuzz::writeInput(data, size, "exemplars.txt"));
  } catch (const semgrasp::Error&) {
  }
  return 0;
}
