#pragma once
// The ceiling: an exhaustive, seeded, multi-threaded sweep of pre-grasps over one object, each
// closed with auto-grasp and judged stable (epsilon > 0) and fitting each task by the object's own
// part regions. It answers "can this hand do this task on this object at all", and is the
// measure the planner is held to (eval-plan prints it beside every row).
//
// The grid: every approach direction of `latDeg` x longitudes every `lonStepDeg`, every roll of
// `rollDeg` about the approach, every spread of `spreadRad`, every pre-flexion of `flexRad`, and
// every aim point (the bounding-box centre and the centre of every part region, or on an object
// without parts points a quarter of the height above and below the centre; aims closer than 5 mm
// are merged). For each, the palm
// starts on the approach line through the aim, outside the bounding sphere, moves in along the
// approach axis until a link touches, and closes. With `jitter` > 0 each grid point is moved by up
// to jitter x half a grid step (direction and roll), drawn from an RNG seeded by (seed, index), so
// the same seed gives the same sweep with any thread count, and another seed another sample.
// Cost: one auto-grasp with tactile readings and epsilon per grid point (see docs/benchmarks.md,
// Planning).
#include <functional>
#include <string>
#include <vector>

#include "core/grasp/grasp_outcome.h"
#include "core/grasp/grasp_robustness.h"
#include "core/common/progress.h"
#include "core/mesh/object_model.h"
#include "core/geometry/view_sphere.h"

namespace semgrasp {

struct SweepGrid {
  std::vector<double> latDeg{0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 88.0};
  double lonStepDeg = 30.0;
  std::vector<double> rollDeg{0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0};
  std::vector<double> spreadRad{0.0, 0.8};
  std::vector<double> flexRad{0.0, 0.6, 1.2};
  bool partAims = true;  // aim at each part region's centre too
};

struct SweepParams {
  SweepGrid grid;
  // After the grid, per task: rounds of small moves (SmallMove) around the strongest distinct
  // fitting grasps, each re-executed from a stand-off (reexecutionStart) and judged by the
  // object's own parts; the ceiling is then the best of grid and refinement.
  int refineRounds = 6;
  int refineSize = 64;
  int refineCentres = 8;  // the best of this many grasp families (grasp_family.h) per round
  RobustnessParams robustness;  // measured on the `robustTop` best fitting grasps per task
  int robustTop = 3;  // (the table's ceiling measures all it keeps: tableCeilingSweep)
  GraspEvalParams grasp;
  bool table = true;  // the object stands on z = 0
  uint64_t seed = 1;
  double jitter = 0.3;  // fraction of half a grid step
  int threads = 0;      // 0: all cores
  int keep = 10;        // fitting grasps kept per task, best epsilon first
};

// One pre-grasp of the sweep, in the object frame.
struct SweepPose {
  ViewDirection direction;  // palm on the view sphere around `aim`
  double rollDeg = 0.0;
  double spreadRad = 0.0, flexRad = 0.0;
  Eigen::Vector3d aim = Eigen::Vector3d::Zero();
};

struct SweptGrasp {
  SweepPose pose;            // the grid point (for a refined grasp: that of the grid grasp it descends from)
  size_t index = 0;          // in the grid
  GraspOutcome outcome;
  bool constraintOk = false;
  std::string constraint;    // the check's detail
  std::string foundBy = "grid";  // "grid", "refinement" or "given" (a grasp found elsewhere, re-judged)
  HandState start;           // the pre-grasp it closed from (wrist and joints)
  Eigen::VectorXd openDofs;  // ... as DOF values
  double robustness = -1.0;  // RobustnessParams re-executions held and fitting; -1: not measured
};

struct TaskSweep {
  std::string task;
  bool checkable = true;  // false when the object lacks the task's parts (a bare mesh)
  long fitting = 0;       // grid points stable and fitting
  long refined = 0;       // refinement closes
  long refinedFitting = 0;  // ... stable and fitting, plus the given grasps that fit
  double gridBestEpsilon = 0.0;  // the best fitting epsilon of the grid alone
  std::vector<SweptGrasp> best;  // fitting, best epsilon first (at most `keep`)
  double bestEpsilon() const { return best.empty() ? 0.0 : best.front().outcome.quality.epsilon; }
  double bestRobustness() const;  // the highest measured among `best` (0 when none)
  // Of `best`, those measured that meet both bars: epsilon at least marginBar of the best, and
  // robustness at least robustnessBar. Fewer than 2 says the ceiling itself cannot show two grasps
  // a robot can count on, among those it measured.
  int solidCount(double marginBar, double robustnessBar) const;
  double bestRobustEpsilon(double robustnessBar) const;  // the best epsilon measured that robust (0: none)
};

struct SweepResult {
  long total = 0;   // grid size
  long closed = 0;  // closed before the end or a cancel
  long stable = 0;
  std::vector<TaskSweep> tasks;
  double seconds = 0.0;
  bool cancelled = false;
};

// How many longitudes the grid has (360 / lonStepDeg, rounded); InvalidArgument for a bad step.
int sweepLongitudes(const SweepGrid& grid);

// The aim points the grid uses on `object` (deduplicated, in a fixed order).
std::vector<Eigen::Vector3d> sweepAims(const ObjectModel& object, const SweepGrid& grid);
// Every grid point, in index order.
std::vector<SweepPose> sweepPoses(const ObjectModel& object, const SweepParams& params);

// The pre-grasp DOF values of `pose` (spread and pre-flexion, clamped to the DOFs' ranges).
Eigen::VectorXd sweepPoseDofs(const HandModel& hand, const SweepPose& pose);

// Places the hand for `pose` (open at its spread and pre-flexion, palm outside the bounding
// sphere on the approach line), moves it in to contact and closes it; `start` receives the
// pre-grasp it closed from.
GraspOutcome closeSweepPose(const GraspWorld& world, const SweepPose& pose, const GraspEvalParams& params,
                            HandState* start = nullptr);

// Refines one task's sweep (SweepParams::refineRounds) around its strongest fitting grasps and
// `given` (grasps found elsewhere, e.g. by the planner, in the object's frame; each is re-judged
// by the object's own parts and kept when it fits), then measures the robustness of the best.
// `world` is the object's. Seeded by params.seed and the task's name.
void refineTaskSweep(const GraspWorld& world, const ObjectModel& object, TaskSweep& task, const SweepParams& params,
                     const std::vector<SweptGrasp>& given = {});

// Sweeps the grid on `object` in its own frame and judges every stable grasp against each of
// `tasks` (InvalidArgument for a task the class does not have). A `progress` that returns false
// stops the sweep: the result then holds what was closed so far, with `cancelled` set.
SweepResult sweepGrasps(std::shared_ptr<const HandModel> hand, const ObjectModel& object, const std::vector<std::string>& tasks,
                        const SweepParams& params, const Progress& progress = {});

}  // namespace semgrasp
