// The grasp JSON that `grasp --json` writes and `render --grasp` and `author --grasp` read.
#include "app/cli/grasp_io.h"
#include "core/common/error.h"
#include "core/hand/hand_model.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto hand = semgrasp::HandModel::loadDefault();
  try {
    semgrasp::cli::readGraspJson(semgrasp::fuzz::writeInput(data, size, "grasp.json"), *hand);
  } catch (const semgrasp::Error&) {
  }
  return 0;
}
