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
#include <functional>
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

namespace {

// Runs `check` ("" when it passed, else what failed) as the user nobody in a child process when
// this test runs as root, since root ignores file permissions; otherwise in this process.
std::string asAnotherUser(const std::function<std::string()>& check) {
  if (::geteuid() != 0) return check();
  int fds[2];
  if (::pipe(fds) != 0) return "no pipe";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    std::string out;
    if (::setgid(65534) != 0 || ::setuid(65534) != 0) {
      out = "cannot become the user nobody";
    } else {
      try {
        out = check();
      } catch (const std::exception& e) {
        out = std::string("threw: ") + e.what();
      }
    }
    if (out.empty()) out = "ok";
    if (::write(fds[1], out.data(), out.size()) < 0) ::_exit(2);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string got;
  char buf[512];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) got.append(buf, static_cast<size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return got == "ok" ? "" : got.empty() ? "the child died" : got;
}

// The checks of a database that may not be written: it reads whole, it refuses to store a plan
// with its file named, and it is left as it was, with no journal files beside it.
void expectReadOnlyWorks(const std::string& path, size_t rows) {
  const std::string before = readFileBytes(path);
  const std::string failed = asAnotherUser([&]() -> std::string {
    if (const size_t n = GraspDatabase(path, DbAccess::ReadOnly).all().size(); n != rows)
      return "read " + std::to_string(n) + " rows, not " + std::to_string(rows);
    try {
      GraspDatabase(path).insertPlan(plan(99));
      return "a plan was stored";
    } catch (const FileError& e) {
      const std::string what = e.what();
      if (what.find(path) == std::string::npos || what.find("cannot be") == std::string::npos)
        return "refused without the file or the reason: " + what;
    }
    return "";
  });
  EXPECT_EQ(failed, "");
  EXPECT_EQ(readFileBytes(path), before) << "the file changed";
  EXPECT_FALSE(fs::exists(path + "-wal")) << "a journal was left";
  EXPECT_FALSE(fs::exists(path + "-shm")) << "a journal was left";
}

}  // namespace

TEST(DatabaseDamage, AReadOnlyFileIsReadAndRefusedForWriting) {
  const std::string dir = test::tempDir("db-rofile");
  const std::string path = goodDatabase(dir, 2);
  fs::permissions(dir, fs::perms::all);  // the folder may be written, not the file
  fs::permissions(path, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  expectReadOnlyWorks(path, 2 * kRowsPerPlan);
  fs::permissions(path, fs::perms::owner_all);
}

TEST(DatabaseDamage, ADatabaseInAReadOnlyFolderIsReadAndRefusedForWriting) {
  const std::string dir = test::tempDir("db-rodir");
  const std::string path = goodDatabase(dir, 2);
  // The file itself may be written: SQLite still cannot make its -wal and -shm files beside it.
  fs::permissions(path, fs::perms::all & ~(fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec));
  const auto readable = fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read;
  fs::permissions(dir, readable | fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec);
  expectReadOnlyWorks(path, 2 * kRowsPerPlan);
  fs::permissions(dir, fs::perms::owner_all);
}

TEST(DatabaseDamage, ReadingNeverCreatesADatabase) {
  const std::string dir = test::tempDir("db-nocreate");
  try {
    GraspDatabase(dir + "/typo.db", DbAccess::ReadOnly);
    ADD_FAILURE() << "opened a file that is not there";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("no such grasp database"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir + "/typo.db"));
  writeFileAtomically(dir + "/empty.db", "");
  try {
    GraspDatabase(dir + "/empty.db", DbAccess::ReadOnly);
    ADD_FAILURE() << "read an empty file as a database";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("an empty file"), std::string::npos) << e.what();
  }
  EXPECT_EQ(fs::file_size(dir + "/empty.db"), 0u);
}

}  // namespace semgrasp
