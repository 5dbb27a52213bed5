// Opening a grasp database and reading it: SQLite's own checks, ours (schema, quick_check), first
// as `db list` reads (never writing), then as `plan --db` opens it to store a plan.
#include <filesystem>

#include "core/common/error.h"
#include "core/database/grasp_database.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = semgrasp::fuzz::workDir() + "/g.db";
  std::filesystem::remove(path + "-wal");
  std::filesystem::remove(path + "-shm");
  semgrasp::fuzz::writeInput(data, size, "g.db");
  for (const auto access : {semgrasp::DbAccess::ReadOnly, semgrasp::DbAccess::ReadWrite}) {
    try {
      const semgrasp::GraspDatabase db(path, access);
      db.all();
    } catch (const semgrasp::Error&) {
    }
  }
  return 0;
}
