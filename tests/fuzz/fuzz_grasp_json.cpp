// The grasp JSON that `grasp --json` writes and `render --grasp` and `author --grasp` read.
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/grasp/grasp_record.h"
#include "core/hand/hand_model.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto hand = semgrasp::HandModel::loadDefault();
  try {
    const std::string path = semgrasp::fuzz::writeInput(data, size, "grasp.json");
    const semgrasp::GraspRecord r = semgrasp::readGraspRecord(semgrasp::readFileBytes(path), path);
    semgrasp::recordState(r, *hand, path);
  } catch (const semgrasp::Error&) {
  }
  return 0;
}
