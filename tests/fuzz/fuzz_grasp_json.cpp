// The grasp record in every version it is read in (grasp --json files, database rows, a map bag's
// records, the maps' semgrasp-sg before them), then taken into the hand as render --grasp and the
// planner take it.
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
    try {
      semgrasp::recordState(r, *hand, path);
    } catch (const semgrasp::Error&) {
    }
    semgrasp::inHandOrder(r, *hand, path);
  } catch (const semgrasp::Error&) {
  }
  return 0;
}
