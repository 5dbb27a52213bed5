#include "core/planning/grasp_sweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "core/common/error.h"
#include "core/common/thread_pool.h"
#include "core/contact/pregrasp_spec.h"
#include "core/grasp/task_constraints.h"

namespace semgrasp {

namespace {

constexpr double kAimMergeM = 0.005;    // aims closer than this are one aim

void requireFinite(const std::vector<double>& v, const char* what) {
  if (v.empty()) throw InvalidArgument(std::string("sweep grid: ") + what + " needs at least one value");
  for (double x : v)
    if (!std::isfinite(x)) throw InvalidArgument(std::string("sweep grid: ") + what + " holds a value that is not finite");
}

// The step between neighbouring values of a sorted grid axis (for the jitter); 0 for one value.
double axisStep(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  double step = 0.0;
  for (size_t i = 1; i < v.size(); ++i) step = step == 0.0 ? v[i] - v[i - 1] : std::min(step, v[i] - v[i - 1]);
  return step;
}

}  // namespace

int sweepLongitudes(const SweepGrid& g) {
  if (!(g.lonStepDeg > 0.0) || g.lonStepDeg > 360.0) throw InvalidArgument("sweep grid: the longitude step must be in (0, 360] degrees");
  return std::max(1, static_cast<int>(std::lround(360.0 / g.lonStepDeg)));
}

std::vector<Eigen::Vector3d> sweepAims(const ObjectModel& object, const SweepGrid& grid) {
  const Eigen::AlignedBox3d box = object.mesh.bounds();
  const Eigen::Vector3d c = box.center();
  const double h = box.sizes().z();
  // With part regions, their centres are where a task's grasp is aimed; without, a quarter of the
  // height above and below the centre stand in for them.
  std::vector<Eigen::Vector3d> cand{c};
  if (grid.partAims && !object.info.parts.empty()) {
    for (const PartRegion& p : object.info.parts) cand.push_back(p.box.center());
  } else {
    cand.push_back(c + Eigen::Vector3d(0, 0, 0.25 * h));
    cand.push_back(c - Eigen::Vector3d(0, 0, 0.25 * h));
  }
  std::vector<Eigen::Vector3d> aims;
  for (const auto& a : cand)
    if (std::none_of(aims.begin(), aims.end(), [&](const Eigen::Vector3d& b) { return (a - b).norm() < kAimMergeM; }))
      aims.push_back(a);
  return aims;
}

std::vector<SweepPose> sweepPoses(const ObjectModel& object, const SweepParams& p) {
  const SweepGrid& g = p.grid;
  requireFinite(g.latDeg, "latitudes");
  requireFinite(g.rollDeg, "rolls");
  requireFinite(g.spreadRad, "spreads");
  requireFinite(g.flexRad, "flexions");
  for (double lat : g.latDeg)
    if (lat < -90.0 || lat > 90.0) throw InvalidArgument("sweep grid: latitudes must be within [-90, 90] degrees");
  if (!(p.jitter >= 0.0 && p.jitter <= 1.0)) throw InvalidArgument("sweep: jitter must be within [0, 1]");
  const int lons = sweepLongitudes(g);
  const auto aims = sweepAims(object, g);
  const double latHalf = 0.5 * axisStep(g.latDeg), rollHalf = 0.5 * axisStep(g.rollDeg), lonHalf = 0.5 * g.lonStepDeg;
  std::vector<SweepPose> poses;
  for (double lat : g.latDeg)
    for (int k = 0; k < lons; ++k)
      for (double roll : g.rollDeg)
        for (double spread : g.spreadRad)
          for (double flex : g.flexRad)
            for (const auto& aim : aims) {
              SweepPose s{{lat, k * g.lonStepDeg}, roll, spread, flex, aim};
              if (p.jitter > 0.0) {
                // One stream per grid point: the draw does not depend on which thread closes it.
                std::mt19937_64 rng(p.seed * 0x9E3779B97F4A7C15ull + poses.size());
                std::uniform_real_distribution<double> u(-p.jitter, p.jitter);
                s.direction.latDeg = std::clamp(lat + u(rng) * latHalf, -90.0, 90.0);
                s.direction.lonDeg = s.direction.lonDeg + u(rng) * lonHalf;
                s.rollDeg = roll + u(rng) * rollHalf;
              }
              poses.push_back(s);
            }
  return poses;
}

Eigen::VectorXd sweepPoseDofs(const HandModel& hand, const SweepPose& pose) {
  Eigen::VectorXd dofs(static_cast<Eigen::Index>(hand.dofs().size()));
  for (size_t d = 0; d < hand.dofs().size(); ++d) {
    const HandDof& dof = hand.dofs()[d];
    dofs[static_cast<Eigen::Index>(d)] = std::clamp(dof.closes ? pose.flexRad : pose.spreadRad, dof.lower, dof.upper);
  }
  return dofs;
}

GraspOutcome closeSweepPose(const GraspWorld& world, const SweepPose& pose, const GraspEvalParams& params, HandState* start) {
  const Eigen::AlignedBox3d box = world.object().mesh().bounds();
  const Eigen::VectorXd dofs = sweepPoseDofs(world.hand(), pose);
  const HandState s =
      PregraspSpec::onViewSphere(world.hand(), pose.direction, pose.aim, pose.rollDeg * M_PI / 180.0,
                                 approachStartDistance(box, pose.aim), dofs)
          .moveIn(world);
  if (start) *start = s;
  return closeAndEvaluate(world, s, params);
}

SweepResult sweepGrasps(std::shared_ptr<const HandModel> hand, const ObjectModel& object, const std::vector<std::string>& tasks,
                        const SweepParams& p, const Progress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  if (p.keep < 0) throw InvalidArgument("sweep: keep must not be negative");
  if (p.refineRounds < 0 || p.refineSize < 0 || p.refineCentres < 1 || p.robustTop < 0)
    throw InvalidArgument("sweep: refinement rounds, size and robustness count must not be negative, and the centres at least 1");
  validateRobustness(p.robustness);
  SweepResult r;
  const auto known = tasksOfClass(object.info.objectClass);
  for (const std::string& t : tasks) {
    if (std::find(known.begin(), known.end(), t) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InvalidArgument("unknown task '" + t + "' for " + object.info.name + " of class '" + object.info.objectClass +
                            "' (it has: " + (list.empty() ? "none" : list) + ")");
    }
    TaskSweep ts;
    ts.task = t;
    ts.checkable = taskCheckable(t, object);
    r.tasks.push_back(std::move(ts));
  }
  const std::vector<SweepPose> poses = sweepPoses(object, p);
  r.total = static_cast<long>(poses.size());
  WorldOptions wo;
  wo.table = p.table;
  const GraspWorld world(hand, object.mesh, wo);
  GraspEvalParams gp = p.grasp;
  gp.quality.computeVolume = false;  // epsilon decides; the volume is computed for the kept ones
  const int threads = resolveThreadCount(p.threads);
  // Per worker: every stable grasp with its per-task verdicts. Merged in grid order afterwards, so
  // the thread count does not change the result.
  struct Stable {
    SweptGrasp g;
    std::vector<char> fits;
    std::vector<std::string> details;
  };
  std::vector<std::vector<Stable>> found(static_cast<size_t>(threads));
  std::vector<long> closed(static_cast<size_t>(threads), 0);
  auto work = [&](size_t i, int worker) {
    HandState start;
    GraspOutcome g = closeSweepPose(world, poses[i], gp, &start);
    ++closed[static_cast<size_t>(worker)];
    if (!(g.quality.epsilon > 0.0)) return;
    Stable s;
    s.g.start = start;
    s.g.openDofs = sweepPoseDofs(*hand, poses[i]);
    for (const TaskSweep& t : r.tasks) {
      if (!t.checkable) {
        s.fits.push_back(0);
        s.details.emplace_back("not checkable: the object has no part regions for " + t.task);
        continue;
      }
      const ConstraintCheck c = checkTaskConstraint(t.task, object, *hand, g.grasp.state, g.grasp.contacts);
      s.fits.push_back(c.ok ? 1 : 0);
      s.details.push_back(c.detail);
    }
    s.g.pose = poses[i];
    s.g.index = i;
    s.g.outcome = std::move(g);
    found[static_cast<size_t>(worker)].push_back(std::move(s));
  };
  try {
    parallelFor(poses.size(), threads, work, progress);
  } catch (const Cancelled&) {
    r.cancelled = true;
  }
  std::vector<Stable> all;
  for (auto& f : found)
    for (auto& s : f) all.push_back(std::move(s));
  for (long c : closed) r.closed += c;
  r.stable = static_cast<long>(all.size());
  // Best epsilon first; ties in grid order.
  std::sort(all.begin(), all.end(), [](const Stable& a, const Stable& b) {
    if (a.g.outcome.quality.epsilon != b.g.outcome.quality.epsilon) return a.g.outcome.quality.epsilon > b.g.outcome.quality.epsilon;
    return a.g.index < b.g.index;
  });
  for (size_t t = 0; t < r.tasks.size(); ++t) {
    for (const Stable& s : all) {
      if (!s.fits[t]) continue;
      ++r.tasks[t].fitting;
      if (static_cast<int>(r.tasks[t].best.size()) >= p.keep) continue;
      SweptGrasp g = s.g;
      g.constraintOk = true;
      g.constraint = s.details[t];
      g.outcome.quality = contactQuality(world, g.outcome.grasp.contacts, p.grasp);  // now with the volume
      r.tasks[t].best.push_back(std::move(g));
    }
    r.tasks[t].gridBestEpsilon = r.tasks[t].bestEpsilon();
    if (!r.cancelled && r.tasks[t].checkable) refineTaskSweep(world, object, r.tasks[t], p);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace semgrasp
