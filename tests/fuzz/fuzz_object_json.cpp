// object.json (loadObject on a folder): the fuzzed object.json beside a small valid mesh.
#include <fstream>

#include "core/common/error.h"
#include "core/mesh/object_model.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool ready = [] {
    std::ofstream(semgrasp::fuzz::workDir() + "/box.obj") << "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    return true;
  }();
  (void)ready;
  const std::string json = semgrasp::fuzz::writeInput(data, size, "object.json");
  try {
    semgrasp::loadObject(json, semgrasp::fuzz::workDir());
  } catch (const semgrasp::Error&) {
  }
  return 0;
}
