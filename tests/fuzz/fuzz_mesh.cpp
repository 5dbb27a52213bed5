// The mesh loader: our checks over assimp. The first byte picks the format by file extension.
#include "core/common/error.h"
#include "core/mesh/mesh_loader.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const kExt[] = {"obj", "stl", "ply", "off"};
  const std::string name = std::string("mesh.") + kExt[data[0] % 4];
  try {
    semgrasp::loadMesh(semgrasp::fuzz::writeInput(data + 1, size - 1, name));
  } catch (const semgrasp::Error&) {
  }
  return 0;
}
