// Whole numbers in outside files: a number that does not fit an int, or has a fraction, is refused
// with the file named instead of being cast (a cast of 1e35 to int is undefined; fuzz_grasp_json
// found it). A whole number written as 1.0 is still read.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/grasp/grasp_record.h"
#include "core/mesh/object_model.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
namespace fs = std::filesystem;

std::string withVersion(const std::string& text, const std::string& version) {
  const std::string from = "\"version\": 1";
  std::string out = text;
  const size_t at = out.find(from);
  EXPECT_NE(at, std::string::npos);
  out.replace(at, from.size(), "\"version\": " + version);
  return out;
}

TEST(WholeNumbers, AGraspFileVersionMustFitAnInt) {
  const std::string v1 = readFileBytes(test::dataDir() + "/v1/grasp_v1.json");
  EXPECT_EQ(readGraspRecord(withVersion(v1, "1.0"), "grasp.json").object, readGraspRecord(v1, "grasp.json").object);
  for (const std::string bad : {"1e35", "-1e35", "1.5", "2147483648", "\"1\""}) {
    try {
      readGraspRecord(withVersion(v1, bad), "grasp.json");
      ADD_FAILURE() << "version " << bad << " was read";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("grasp.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("version must be a whole number"), std::string::npos) << e.what();
    }
  }
}

TEST(WholeNumbers, AnObjectVersionMustFitAnInt) {
  const fs::path dir = fs::path(test::tempDir("whole-object")) / "my_mug";
  fs::copy(fs::path(test::modelsDir()) / "objects" / "mujoco_mug", dir);
  const std::string file = (dir / "object.json").string();
  writeFileAtomically(file, withVersion(readFileBytes(file), "1e35"));
  try {
    loadObject(dir.string(), test::modelsDir());
    ADD_FAILURE() << "an object with version 1e35 was read";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("version must be a whole number"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace semgrasp
