#include "core/database/grasp_database.h"

#include <sqlite3.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/common/program_info.h"
#include "core/grasp/grasp_record.h"

namespace semgrasp {

namespace {

constexpr int kBusyTimeoutMs = 30000;  // how long a writer waits for another's lock
constexpr int kWalRetryMs = 10;        // ... asking again this often where SQLite will not wait

const char* kSchema =
    "CREATE TABLE IF NOT EXISTS plans (id INTEGER PRIMARY KEY, created_utc TEXT NOT NULL);"
    "CREATE TABLE IF NOT EXISTS grasps ("
    " id INTEGER PRIMARY KEY, plan_id INTEGER NOT NULL REFERENCES plans(id), object TEXT NOT NULL,"
    " object_hash TEXT NOT NULL, label TEXT NOT NULL, rank INTEGER NOT NULL, epsilon REAL NOT NULL,"
    " volume REAL NOT NULL, distance REAL NOT NULL, grasp TEXT NOT NULL, source TEXT NOT NULL,"
    " params TEXT NOT NULL, created_utc TEXT NOT NULL, robustness REAL);"
    "CREATE INDEX IF NOT EXISTS grasps_by_task ON grasps(object, label, rank);";

// A file: URI opening `path` in SQLite's immutable mode; '%', '?' and '#' would end or escape the path.
std::string immutableUri(const std::string& path) {
  std::string uri = "file:";
  for (const char c : path) {
    if (c == '%' || c == '?' || c == '#') {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", static_cast<unsigned char>(c));
      uri += hex;
    } else {
      uri += c;
    }
  }
  return uri + "?immutable=1";
}

const char* kColumns =
    "id, plan_id, object, object_hash, label, rank, epsilon, volume, distance, grasp, source, params, created_utc";
// Schema 2 added the robustness column (NULL: not measured); a schema-1 file read as it stands has none.
const char* kRobustnessColumn = ", robustness";
const char* kNoRobustnessColumn = ", NULL";

}  // namespace

struct GraspDatabase::Impl {
  sqlite3* db = nullptr;
  std::string path;
  int schema = kDatabaseSchemaVersion;  // of the file as opened (a read-only schema-1 file stays 1)
  // Closing here, not in ~GraspDatabase, also closes a connection whose opening threw.
  ~Impl() { sqlite3_close_v2(db); }

  [[noreturn]] void fail(const std::string& what) const {
    throw FileError(path, what + ": " + (db ? sqlite3_errmsg(db) : "cannot open"));
  }
  void exec(const char* sql, const char* what) const {
    char* err = nullptr;
    if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
      const std::string msg = err ? err : "unknown error";
      sqlite3_free(err);
      throw FileError(path, std::string(what) + ": " + msg);
    }
  }
  struct Stmt {
    sqlite3_stmt* s = nullptr;
    ~Stmt() { sqlite3_finalize(s); }
  };
  void prepare(Stmt& st, const char* sql) const {
    if (sqlite3_prepare_v2(db, sql, -1, &st.s, nullptr) != SQLITE_OK) fail("cannot prepare a query");
  }
  void open(const std::string& name, int flags) {
    sqlite3_close_v2(db);
    db = nullptr;
    if (sqlite3_open_v2(name.c_str(), &db, flags | SQLITE_OPEN_FULLMUTEX, nullptr) != SQLITE_OK)
      fail("cannot open the grasp database");
    sqlite3_busy_timeout(db, kBusyTimeoutMs);  // concurrent writers wait for each other
  }
  void readHeader(int* version, std::string* tables) const {
    exec("BEGIN", "cannot read the grasp database");
    *version = std::atoi(scalar("PRAGMA user_version", "not a SemGrasp grasp database, or damaged (not readable as SQLite)").c_str());
    *tables = scalar("SELECT count(*) FROM sqlite_master", "cannot read the database's tables");
    exec("COMMIT", "cannot read the grasp database");
  }
  // Creates the schema in a new file; then takes the write lock once, so that a file this process
  // may not write is refused now, before anything is computed to be stored in it.
  // An older schema is brought up to date in the same transaction (schema 1 -> 2: the robustness
  // column, NULL for the grasps stored before it), so a crash leaves the old file or the new one.
  void createOrCheckWritable(bool create) {
    setWal();
    exec("PRAGMA foreign_keys=ON", "cannot enable foreign keys");
    exec("BEGIN IMMEDIATE", "cannot take the write lock (grasps cannot be stored in it)");
    // Another process may have created or upgraded the schema since the first read: then it is there, whole.
    const int now = std::atoi(scalar("PRAGMA user_version", "cannot read the schema version").c_str());
    if (create && now == 0) exec(kSchema, "cannot create the schema");
    if (now == 1) exec("ALTER TABLE grasps ADD COLUMN robustness REAL", "cannot upgrade the schema from version 1");
    if (now < kDatabaseSchemaVersion)
      exec(("PRAGMA user_version=" + std::to_string(kDatabaseSchemaVersion)).c_str(), "cannot set the schema version");
    exec("COMMIT", create ? "cannot create the schema" : "cannot write (grasps cannot be stored in it)");
    schema = kDatabaseSchemaVersion;
  }
  // WAL needs the write lock. Asked while this connection holds a read lock and another holds the
  // write lock (two processes creating one file), SQLite answers "locked" at once, without the
  // busy handler, to avoid a deadlock: the statement has then released its lock, so ask again.
  void setWal() const {
    for (int waitedMs = 0;; waitedMs += kWalRetryMs) {
      const int rc = sqlite3_exec(db, "PRAGMA journal_mode=WAL", nullptr, nullptr, nullptr);
      if (rc == SQLITE_OK) return;
      if ((rc != SQLITE_BUSY && rc != SQLITE_LOCKED) || waitedMs >= kBusyTimeoutMs) fail("cannot set the journal mode");
      sqlite3_sleep(kWalRetryMs);
    }
  }
  // The first column of the first row of `sql` as text ("" for no row or NULL); `what` names a failure.
  std::string scalar(const char* sql, const std::string& what) const {
    Stmt st;  // finalised on return: no read transaction left open
    if (sqlite3_prepare_v2(db, sql, -1, &st.s, nullptr) != SQLITE_OK) throw FileError(path, what);
    const int rc = sqlite3_step(st.s);
    if (rc == SQLITE_DONE) return "";
    if (rc != SQLITE_ROW) throw FileError(path, what + " (" + sqlite3_errmsg(db) + ")");
    const unsigned char* t = sqlite3_column_text(st.s, 0);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  std::vector<DbGrasp> rows(const std::string& where, const std::vector<std::string>& binds) const {
    Stmt st;
    const std::string sql =
        std::string("SELECT ") + kColumns + (schema >= 2 ? kRobustnessColumn : kNoRobustnessColumn) + " FROM grasps " + where;
    prepare(st, sql.c_str());
    for (size_t i = 0; i < binds.size(); ++i)
      sqlite3_bind_text(st.s, static_cast<int>(i + 1), binds[i].c_str(), -1, SQLITE_TRANSIENT);
    std::vector<DbGrasp> out;
    auto text = [&](int c) { return std::string(reinterpret_cast<const char*>(sqlite3_column_text(st.s, c))); };
    for (int rc; (rc = sqlite3_step(st.s)) != SQLITE_DONE;) {
      if (rc != SQLITE_ROW) fail("cannot read the grasps");
      DbGrasp g;
      g.id = sqlite3_column_int64(st.s, 0);
      g.planId = sqlite3_column_int64(st.s, 1);
      g.object = text(2);
      g.objectHash = text(3);
      g.label = text(4);
      g.rank = sqlite3_column_int(st.s, 5);
      g.epsilon = sqlite3_column_double(st.s, 6);
      g.volume = sqlite3_column_double(st.s, 7);
      g.distance = sqlite3_column_double(st.s, 8);
      g.grasp = text(9);
      g.source = text(10);
      g.params = text(11);
      g.createdUtc = text(12);
      g.robustness = sqlite3_column_type(st.s, 13) == SQLITE_NULL ? -1.0 : sqlite3_column_double(st.s, 13);
      out.push_back(std::move(g));
    }
    return out;
  }
};

GraspDatabase::GraspDatabase(const std::string& path, DbAccess access) : impl_(std::make_unique<Impl>()), path_(path) {
  impl_->path = path;
  const bool readOnly = access == DbAccess::ReadOnly;
  std::error_code ec;
  if (readOnly && !std::filesystem::exists(path, ec)) throw FileError(path, "no such grasp database");
  // A file this process may not write is read as it stands: a WAL reader would otherwise create
  // -wal and -shm files beside it that it could not remove again.
  if (readOnly && ::access(path.c_str(), W_OK) != 0)
    impl_->open(immutableUri(path), SQLITE_OPEN_READONLY | SQLITE_OPEN_URI);
  else
    impl_->open(path, readOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  // SQLite opens a file it may not write read-only without a word; refused before any read, which
  // would leave -wal and -shm files that this connection could not remove.
  if (!readOnly && sqlite3_db_readonly(impl_->db, "main") == 1)
    throw FileError(path, "is read-only (no permission to write it): grasps cannot be stored in it");
  // The first read tells a foreign or corrupt file apart. The version and the table count are read
  // in one transaction: another process creating the schema meanwhile is then seen whole or not at all.
  int version = 0;
  std::string tables;
  try {
    impl_->readHeader(&version, &tables);
  } catch (const FileError&) {
    const int code = sqlite3_errcode(impl_->db);
    if (code != SQLITE_CANTOPEN && code != SQLITE_READONLY) throw;
    if (!readOnly)
      throw FileError(path, "cannot be written here: SQLite cannot create its journal files beside it (" +
                                std::string(sqlite3_errmsg(impl_->db)) + "; is the folder writable?)");
    // A WAL database in a folder this process cannot write: its readers cannot create the -shm
    // file, so it is read as it stands.
    impl_->open(immutableUri(path), SQLITE_OPEN_READONLY | SQLITE_OPEN_URI);
    impl_->readHeader(&version, &tables);
  }
  if (version > kDatabaseSchemaVersion)
    throw FileError(path, "grasp database schema " + std::to_string(version) + " is newer than this program's (" +
                              std::to_string(kDatabaseSchemaVersion) + ")");
  // Someone else's SQLite file (version 0 with tables of its own) is refused, not written into.
  if (version == 0 && tables != "0")
    throw FileError(path, "not a SemGrasp grasp database (an SQLite database with other tables; it was not changed)");
  // Damaged pages are found now, with their file named, not halfway through a query.
  const std::string pages = impl_->scalar("PRAGMA quick_check", "grasp database is damaged (its pages cannot be checked)");
  if (pages != "ok") throw FileError(path, "grasp database is damaged (SQLite quick_check: " + pages + ")");
  impl_->schema = version;
  if (readOnly) {
    if (version == 0) throw FileError(path, "not a SemGrasp grasp database (an empty file: no plan was ever stored in it)");
  } else {
    impl_->createOrCheckWritable(version == 0);
  }
  // A file that has our version number must have our tables.
  {
    Impl::Stmt check;
    if (sqlite3_prepare_v2(impl_->db, "SELECT count(*) FROM grasps", -1, &check.s, nullptr) != SQLITE_OK)
      throw FileError(path, "not a SemGrasp grasp database (no grasps table)");
  }
}

GraspDatabase::~GraspDatabase() = default;

int64_t GraspDatabase::insertPlan(std::vector<DbGrasp> grasps) {
  const std::string now = utcTimestamp();
  impl_->exec("BEGIN IMMEDIATE", "cannot lock the database for writing");
  try {
    Impl::Stmt plan;
    impl_->prepare(plan, "INSERT INTO plans(created_utc) VALUES (?)");
    sqlite3_bind_text(plan.s, 1, now.c_str(), -1, SQLITE_TRANSIENT);
    if (sqlite3_step(plan.s) != SQLITE_DONE) impl_->fail("cannot store the plan");
    const int64_t planId = sqlite3_last_insert_rowid(impl_->db);
    Impl::Stmt ins;
    impl_->prepare(ins,
                   "INSERT INTO grasps(plan_id, object, object_hash, label, rank, epsilon, volume, distance, grasp, source,"
                   " params, created_utc, robustness) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?)");
    for (size_t i = 0; i < grasps.size(); ++i) {
      const DbGrasp& g = grasps[i];
      sqlite3_reset(ins.s);
      sqlite3_bind_int64(ins.s, 1, planId);
      sqlite3_bind_text(ins.s, 2, g.object.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(ins.s, 3, g.objectHash.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(ins.s, 4, g.label.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_int(ins.s, 5, static_cast<int>(i + 1));
      sqlite3_bind_double(ins.s, 6, g.epsilon);
      sqlite3_bind_double(ins.s, 7, g.volume);
      sqlite3_bind_double(ins.s, 8, g.distance);
      sqlite3_bind_text(ins.s, 9, g.grasp.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(ins.s, 10, g.source.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(ins.s, 11, g.params.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(ins.s, 12, now.c_str(), -1, SQLITE_TRANSIENT);
      if (g.robustness >= 0.0 && g.robustness <= 1.0)
        sqlite3_bind_double(ins.s, 13, g.robustness);
      else
        sqlite3_bind_null(ins.s, 13);  // not measured
      if (sqlite3_step(ins.s) != SQLITE_DONE) impl_->fail("cannot store a grasp");
    }
    impl_->exec("COMMIT", "cannot commit the plan");
    return planId;
  } catch (...) {
    sqlite3_exec(impl_->db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<DbGrasp> GraspDatabase::find(const std::string& object, const std::string& label) const {
  return impl_->rows("WHERE object = ?1 AND label = ?2 ORDER BY rank, epsilon DESC, id", {object, label});
}

std::vector<DbGrasp> GraspDatabase::all() const { return impl_->rows("ORDER BY object, label, rank, id", {}); }

DbGrasp GraspDatabase::get(int64_t id) const {
  const auto r = impl_->rows("WHERE id = ?1", {std::to_string(id)});
  if (r.empty()) throw InvalidArgument("the grasp database " + path_ + " has no grasp with id " + std::to_string(id));
  return r.front();
}

std::string exportMoveItGrasp(const DbGrasp& g) {
  using nlohmann::json;
  const GraspRecord r = readGraspRecord(g.grasp, "grasp " + std::to_string(g.id) + " of the database");
  const Eigen::Isometry3d wrist = r.wrist.isometry();
  const Eigen::Vector3d p = wrist.translation();
  const Eigen::Quaterniond q(wrist.linear());
  json names = json::array(), closed = json::array(), open = json::array();
  for (size_t k = 0; k < r.jointNames.size(); ++k) {
    names.push_back(r.jointNames[k]);
    closed.push_back(r.joints[k]);
    // Pre-grasp: the same spread (the first reported joint), fingers open (flexion 0).
    open.push_back(k == 0 ? r.joints[k] : 0.0);
  }
  const Eigen::Vector3d a = r.approachAxis;
  json out = {
      {"format", "semgrasp-moveit-grasp"},
      {"version", 1},
      {"units", "metres, radians; quaternion x, y, z, w as in geometry_msgs"},
      {"frames",
       "grasp_pose: the hand root link (bh_base_link) in the object frame named in header.frame_id; approach direction in "
       "that object frame"},
      {"id", std::to_string(g.id)},
      {"grasp_pose",
       {{"header", {{"frame_id", g.object}}},
        {"pose", {{"position", {{"x", p.x()}, {"y", p.y()}, {"z", p.z()}}},
                  {"orientation", {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}}}}}}},
      {"pre_grasp_posture", {{"joint_names", names}, {"points", json::array({{{"positions", open}}})}}},
      {"grasp_posture", {{"joint_names", names}, {"points", json::array({{{"positions", closed}}})}}},
      {"grasp_quality", g.epsilon},
      {"pre_grasp_approach",
       {{"direction", {{"header", {{"frame_id", g.object}}}, {"vector", {{"x", a.x()}, {"y", a.y()}, {"z", a.z()}}}}},
        {"desired_distance", 0.10},
        {"min_distance", 0.05}}},
      {"semgrasp", {{"label", g.label}, {"rank", g.rank}, {"volume", g.volume}, {"distance", g.distance},
                    {"robustness", g.robustness >= 0.0 ? json(g.robustness) : json()}}}};
  return out.dump(2);
}

}  // namespace semgrasp
