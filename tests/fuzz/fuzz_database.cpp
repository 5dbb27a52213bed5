// Opening a grasp database and reading it: SQLite's own checks, ours (schema, quick_check).
#include <filesystem>

#include "core/common/error.h"
#include "core/database/grasp_database.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = semgrasp::fuzz::workDir() + "/g.db";
  std::filesystem::remove(path + "-wal");
  std::filesystem::remove(path + "-shm");
  semgrasp::fuzz::writeInput(data, size, "g.db");
  try {
    semgrasp::GraspDatabase db(path);
    db.all();
  } catch (const semgrasp::Error&) {
  }
  return 0;
}
