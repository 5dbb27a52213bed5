// The grasp database under damage: a truncated file, pages overwritten in the middle, someone
// else's SQLite file, a disk that fills up mid-plan, and a writer killed with SIGKILL. Each is
// refused with the file named, or leaves every committed plan whole and no torn one.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/database/grasp_database.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
namespace fs = std::filesystem;

constexpr int kRowsPerPlan = 3;

std::vector<DbGrasp> plan(int n, size_t padding = 800) {
  std::vector<DbGrasp> out;
  for (int i = 0; i < kRowsPerPlan; ++i) {
    DbGrasp g;
    g.object = "mujoco_mug";
    g.objectHash = "0123456789abcdef";
    g.label = "pour-water";
    g.epsilon = 0.01 * (i + 1);
    g.grasp = nlohmann::json{{"n", n}, {"pad", std::string(padding, 'g')}}.dump();
    g.source = "{}";
    g.params = "{}";
    out.push_back(g);
  }
  return out;
}

std::string goodDatabase(const std::string& dir, int plans) {
  const std::string path = dir + "/good.db";
  {
    GraspDatabase db(path);
    for (int i = 0; i < plans; ++i) db.insertPlan(plan(i));
  }  // the last connection closed: the WAL is checkpointed into the file
  EXPECT_FALSE(fs::exists(path + "-wal") && fs::file_size(path + "-wal") > 0);
  return path;
}

void expectRefused(const std::string& path, const std::string& says) {
  try {
    GraspDatabase db(path);
    db.all();
    ADD_FAILURE() << path << " opened";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

// Every plan in the file has all its rows, ranked 1..kRowsPerPlan: none is torn.
void expectWholePlans(const std::string& path, size_t* plans) {
  GraspDatabase db(path);  // opening runs quick_check
  std::map<int64_t, std::vector<int>> ranks;
  for (const DbGrasp& g : db.all()) ranks[g.planId].push_back(g.rank);
  for (auto& [id, r] : ranks) {
    std::sort(r.begin(), r.end());
    EXPECT_EQ(r, (std::vector<int>{1, 2, 3})) << "plan " << id << " is torn";
  }
  *plans = ranks.size();
}

}  // namespace

TEST(DatabaseDamage, ATruncatedFileIsRefused) {
  const std::string dir = test::tempDir("db-trunc");
  const std::string good = goodDatabase(dir, 200);
  const std::string bytes = readFileBytes(good);
  ASSERT_GT(bytes.size(), 100000u);
  writeFileAtomically(dir + "/half.db", bytes.substr(0, bytes.size() / 2));
  expectRefused(dir + "/half.db", "damaged");
}

TEST(DatabaseDamage, PagesOverwrittenInTheMiddleAreFound) {
  const std::string dir = test::tempDir("db-pages");
  const std::string good = goodDatabase(dir, 200);
  std::string bytes = readFileBytes(good);
  const size_t page = 4096, mid = bytes.size() / page / 2;
  for (size_t i = (mid - 2) * page; i < (mid + 2) * page; ++i) bytes[i] = static_cast<char>(i * 131 % 251);
  writeFileAtomically(dir + "/pages.db", bytes);
  expectRefused(dir + "/pages.db", "damaged");
}

TEST(DatabaseDamage, SomeoneElsesSqliteFileIsRefusedAndNotChanged) {
  const std::string dir = test::tempDir("db-foreign"), path = dir + "/contacts.db";
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "CREATE TABLE people(name TEXT); INSERT INTO people VALUES ('ada')", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
  const std::string before = readFileBytes(path);
  expectRefused(path, "an SQLite database with other tables");
  EXPECT_EQ(readFileBytes(path), before);
  EXPECT_FALSE(fs::exists(path + "-wal"));
}

TEST(DatabaseDamage, AFullDiskFailsThePlanAndKeepsTheRest) {
  const std::string dir = test::tempDir("db-full");
  const std::string path = goodDatabase(dir, 20);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // the disk is "full" 64 KiB past what is there: RLIMIT_FSIZE, SIGXFSZ ignored
    signal(SIGXFSZ, SIG_IGN);
    const rlimit lim{fs::file_size(path) + 65536, fs::file_size(path) + 65536};
    setrlimit(RLIMIT_FSIZE, &lim);
    try {
      GraspDatabase db(path);
      for (int i = 0; i < 1000; ++i) db.insertPlan(plan(1000 + i, 20000));
      _exit(2);  // never filled
    } catch (const FileError& e) {
      const std::string m = e.what();
      _exit(m.find(path) != std::string::npos && m.find("cannot") != std::string::npos ? 0 : 3);
    } catch (...) {
      _exit(4);
    }
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: the limit never bit; 3: the error did not name the file";
  size_t plans = 0;
  expectWholePlans(path, &plans);
  EXPECT_GE(plans, 20u) << "the plans there before are all there";
}

TEST(DatabaseDamage, AWriterKilledMidPlanLeavesNoTornPlan) {
  const std::string dir = test::tempDir("db-kill");
  const std::string path = goodDatabase(dir, 5);
  for (int round = 0; round < 5; ++round) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      try {
        GraspDatabase db(path);
        for (int i = 0;; ++i) db.insertPlan(plan(i, 4000));
      } catch (...) {
        _exit(1);
      }
    }
    // Killed at a different point each round, while it writes.
    std::this_thread::sleep_for(std::chrono::milliseconds(150 + 37 * round));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer stopped by itself";
    size_t plans = 0;
    expectWholePlans(path, &plans);
    EXPECT_GT(plans, 5u) << "round " << round << ": committed plans were lost";
  }
}

}  // namespace semgrasp
