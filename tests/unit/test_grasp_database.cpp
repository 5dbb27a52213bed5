// The semantic grasp database: created with its schema version, round trip, best-first queries,
// concurrent writers on one file, and corrupt or newer files refused with a clear error.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/database/grasp_database.h"
#include "tests/support/test_support.h"

using namespace semgrasp;

namespace {
DbGrasp row(const std::string& object, const std::string& label, double eps) {
  DbGrasp g;
  g.object = object;
  g.objectHash = "0123456789abcdef";
  g.label = label;
  g.epsilon = eps;
  g.volume = 2 * eps;
  g.distance = 0.01;
  g.grasp = nlohmann::json{{"format", "semgrasp-grasp"}, {"version", 1}, {"object", object}, {"wrist", {{"position", {0.1, 0.2, 0.3}}, {"quaternion_wxyz", {1, 0, 0, 0}}}},
                           {"joint_order", {"bh_j11_joint", "bh_j12_joint"}},
                           {"joints", {{"bh_j11_joint", 0.5}, {"bh_j12_joint", 1.2}}},
                           {"approach_axis", {0, 0, -1}}}
                .dump();
  g.source = "{}";
  g.params = "{\"seed\": 1}";
  return g;
}
}  // namespace

TEST(GraspDatabase, CreatedWithItsSchemaAndRoundTrips) {
  const std::string path = test::tempDir("db-rt") + "/g.db";
  {
    GraspDatabase db(path);
    const int64_t plan = db.insertPlan({row("mujoco_mug", "pour-water", 0.05), row("mujoco_mug", "pour-water", 0.08)});
    EXPECT_GT(plan, 0);
    db.insertPlan({row("handle_bar", "pull-push", 0.02)});
  }
  GraspDatabase db(path);  // reopened
  const auto mugs = db.find("mujoco_mug", "pour-water");
  ASSERT_EQ(mugs.size(), 2u);
  EXPECT_EQ(mugs[0].rank, 1);  // the planner's order, best first
  EXPECT_DOUBLE_EQ(mugs[0].epsilon, 0.05);
  EXPECT_EQ(mugs[0].grasp, row("mujoco_mug", "", 0).grasp);
  EXPECT_EQ(db.all().size(), 3u);
  EXPECT_TRUE(db.find("mujoco_mug", "answer-call").empty());
  EXPECT_EQ(db.get(mugs[1].id).epsilon, 0.08);
  EXPECT_THROW(db.get(999), InvalidArgument);
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(raw, "PRAGMA user_version", -1, &st, nullptr);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(st, 0), kDatabaseSchemaVersion);
  sqlite3_finalize(st);
  sqlite3_close(raw);
  const auto j = nlohmann::json::parse(exportMoveItGrasp(mugs[0]));
  EXPECT_EQ(j.at("grasp_pose").at("header").at("frame_id"), "mujoco_mug");
  EXPECT_EQ(j.at("grasp_posture").at("joint_names").size(), 2u);
  EXPECT_EQ(j.at("pre_grasp_posture").at("points")[0].at("positions")[1], 0.0);  // fingers open before the grasp
  EXPECT_DOUBLE_EQ(j.at("grasp_quality").get<double>(), 0.05);
}

TEST(GraspDatabase, ConcurrentWritersLoseNothing) {
  const std::string path = test::tempDir("db-conc") + "/g.db";
  { GraspDatabase init(path); }
  auto writer = [&](const std::string& object) {
    GraspDatabase db(path);  // its own connection, as a second process would have
    for (int i = 0; i < 40; ++i) db.insertPlan({row(object, "pour-water", 0.01 * i), row(object, "pour-water", 0.02)});
  };
  std::thread a(writer, "mug_a"), b(writer, "mug_b");
  a.join();
  b.join();
  GraspDatabase db(path);
  EXPECT_EQ(db.find("mug_a", "pour-water").size(), 80u);
  EXPECT_EQ(db.find("mug_b", "pour-water").size(), 80u);
}

// Two processes creating one new file at once: each switches it to WAL, which needs the write
// lock. SQLite answers "locked" at once, without its busy handler, to a connection that asks for
// the lock while holding a read lock and another holds the write lock (a deadlock it avoids), so
// the busy timeout alone did not help: `plan --db` failed under load with "cannot set the journal
// mode: database is locked" (PlanCli.TwoPlanProcessesShareOneDatabase, 2026-12-24). Here a
// second connection holds the write lock of a fresh rollback-journal file for 300 ms.
TEST(GraspDatabase, OpensWhileAnotherConnectionHoldsTheWriteLockOfANewFile) {
  const std::string path = test::tempDir("db-wal-race") + "/g.db";
  sqlite3* other = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &other), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(other, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr), SQLITE_OK);
  std::thread release([other] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    sqlite3_exec(other, "COMMIT", nullptr, nullptr, nullptr);
  });
  try {
    GraspDatabase db(path);
    db.insertPlan({row("mug", "pour-water", 0.1)});
    EXPECT_EQ(db.find("mug", "pour-water").size(), 1u);
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what();
  }
  release.join();
  sqlite3_close(other);
}

TEST(GraspDatabase, ForeignCorruptOrNewerFilesAreRefused) {
  const std::string dir = test::tempDir("db-bad");
  writeFileAtomically(dir + "/text.db", "this is not a database at all, just some text that is long enough");
  EXPECT_THROW(GraspDatabase(dir + "/text.db"), FileError);
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open((dir + "/newer.db").c_str(), &raw), SQLITE_OK);
    sqlite3_exec(raw, "PRAGMA user_version=99", nullptr, nullptr, nullptr);
    sqlite3_close(raw);
  }
  try {
    GraspDatabase db(dir + "/newer.db");
    FAIL() << "opened a database of a newer schema";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos) << e.what();
  }
  // A real database whose header was overwritten (damaged pages: test_database_damage.cpp).
  const std::string good = dir + "/good.db";
  {
    GraspDatabase db(good);
    for (int i = 0; i < 50; ++i) db.insertPlan({row("mug", "pour-water", 0.1)});
  }
  std::string bytes = readFileBytes(good);
  for (size_t i = 0; i < 16; ++i) bytes[i] = 'X';  // the header
  writeFileAtomically(good, bytes);
  std::filesystem::remove(good + "-wal");
  std::filesystem::remove(good + "-shm");
  EXPECT_THROW(GraspDatabase{good}, FileError);
}
