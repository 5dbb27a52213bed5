// The hand: its sidecar JSON and the URDF it names. The first byte picks which of the two is
// fuzzed; the other is the bundled Barrett's, with its meshes linked beside. Each of the two has
// a folder of its own under the work folder, set up once, so that an input costs one plain write
// of the fuzzed file.
#include <filesystem>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/hand/hand_model.h"
#include "tests/fuzz/fuzz_support.h"

namespace {
namespace fs = std::filesystem;

// A folder holding the bundled `fixed` file (hand.json or bh282.urdf) and a link to the meshes.
std::string folderWith(const std::string& name, const std::string& fixed) {
  const fs::path bundled = fs::path(semgrasp::HandModel::defaultPath()).parent_path();
  const fs::path dir = fs::path(semgrasp::fuzz::workDir()) / name;
  fs::create_directories(dir);
  std::error_code ec;
  fs::create_directory_symlink(bundled / "meshes", dir / "meshes", ec);
  const fs::path from = bundled / (fixed == "hand.json" ? "bh282.hand.json" : fixed);
  semgrasp::writeFileAtomically((dir / fixed).string(), semgrasp::readFileBytes(from.string()));
  return dir.string();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string urdfDir = folderWith("urdf", "hand.json"), sidecarDir = folderWith("sidecar", "bh282.urdf");
  if (size == 0) return 0;
  const bool urdf = data[0] % 2 == 1;
  semgrasp::fuzz::writeInput(data + 1, size - 1, urdf ? "urdf/bh282.urdf" : "sidecar/hand.json");
  try {
    semgrasp::HandModel::load((urdf ? urdfDir : sidecarDir) + "/hand.json");
  } catch (const semgrasp::Error&) {
  }
  return 0;
}
