// The map file reader (loadMap): magic, version, CRC, sections, metadata JSON, validate().
#include "core/common/error.h"
#include "core/map/map_io.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    semgrasp::loadMap(semgrasp::fuzz::writeInput(data, size, "m.sgmap"));
  } catch (const semgrasp::Error&) {
  }
  return 0;
}
