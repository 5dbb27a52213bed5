// The hand: its sidecar JSON and the URDF it names. The first byte picks which of the two is
// fuzzed; the other is the bundled Barrett's, with its meshes linked beside.
#include <filesystem>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/hand/hand_model.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fs = std::filesystem;
  static const fs::path bundled = fs::path(semgrasp::HandModel::defaultPath()).parent_path();
  static const bool ready = [] {
    std::error_code ec;
    fs::create_directory_symlink(bundled / "meshes", semgrasp::fuzz::workDir() + "/meshes", ec);
    return true;
  }();
  (void)ready;
  if (size == 0) return 0;
  const bool urdf = data[0] % 2 == 1;
  const std::string dir = semgrasp::fuzz::workDir();
  if (urdf) {
    semgrasp::writeFileAtomically(dir + "/hand.json", semgrasp::readFileBytes(bundled / "bh282.hand.json"));
    semgrasp::fuzz::writeInput(data + 1, size - 1, "bh282.urdf");
  } else {
    semgrasp::writeFileAtomically(dir + "/bh282.urdf", semgrasp::readFileBytes(bundled / "bh282.urdf"));
    semgrasp::fuzz::writeInput(data + 1, size - 1, "hand.json");
  }
  try {
    semgrasp::HandModel::load(dir + "/hand.json");
  } catch (const semgrasp::Error&) {
  }
  return 0;
}
