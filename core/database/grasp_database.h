#pragma once
// The semantic grasp database: planned grasps per (target object, task label), best first, the
// execution-time query of the paper. One SQLite file, created on first use, schema version in
// PRAGMA user_version (readers refuse a newer one). Writers take the write lock up front
// (BEGIN IMMEDIATE) and wait for each other (busy timeout), so concurrent `semgrasp plan`
// processes on one file are safe; every plan is one transaction, so a crash mid-write loses
// nothing already committed. WAL journal.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace semgrasp {

constexpr int kDatabaseSchemaVersion = 2;  // 2: the robustness column; a schema-1 file is upgraded when opened to write

struct DbGrasp {
  int64_t id = 0;
  std::string object;      // target object name
  std::string objectHash;  // its content hash
  std::string label;       // task
  int rank = 0;            // 1 = best of its plan
  double epsilon = 0.0;
  double volume = 0.0;
  double distance = 0.0;   // eq. 1 to the exemplar
  double robustness = -1.0;  // fraction of re-executions under pose error that held and fit (grasp_robustness.h); -1: not measured
  std::string grasp;       // JSON: pose, joints, contacts, tactile (as semgrasp plan writes it)
  std::string source;      // JSON: map path, source object and hash, exemplar entry/index
  std::string params;      // JSON: planner parameters and seed
  std::string createdUtc;
  int64_t planId = 0;      // grasps of one plan share it
};

// ReadWrite opens or creates the file and takes the write lock once to prove it can store a plan,
// so a read-only file or folder is refused before a plan is computed, not after. ReadOnly never
// creates or changes anything. A file this process may not write, or one in a folder it may not
// write, is read as it stands in the main file (SQLite's immutable mode, since a WAL reader would
// otherwise create -wal and -shm files beside it): plans that another user's process is storing
// at that moment may be missed, and are seen once it has finished.
enum class DbAccess { ReadWrite, ReadOnly };

class GraspDatabase {
 public:
  // Throws FileError naming the file for a file that is missing (ReadOnly), is not a SemGrasp
  // database, is corrupt, has a newer schema, or cannot be written (ReadWrite).
  explicit GraspDatabase(const std::string& path, DbAccess access = DbAccess::ReadWrite);
  ~GraspDatabase();
  GraspDatabase(const GraspDatabase&) = delete;
  GraspDatabase& operator=(const GraspDatabase&) = delete;

  // Stores one plan's grasps atomically; returns the plan id. `grasps[i].rank` is set to i + 1.
  int64_t insertPlan(std::vector<DbGrasp> grasps);
  // Grasps for an object and label, best first (by plan order of rank, then epsilon).
  std::vector<DbGrasp> find(const std::string& object, const std::string& label) const;
  std::vector<DbGrasp> all() const;
  DbGrasp get(int64_t id) const;  // throws InvalidArgument for an unknown id
  const std::string& path() const { return path_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
};

// A grasp as JSON whose fields map onto moveit_msgs/Grasp (grasp_pose, pre_grasp_posture,
// grasp_posture, grasp_quality, pre_grasp_approach), with frames and units named.
std::string exportMoveItGrasp(const DbGrasp& g);

}  // namespace semgrasp
