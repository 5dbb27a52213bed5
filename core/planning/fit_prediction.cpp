#include "core/planning/fit_prediction.h"

#include <algorithm>
#include <cmath>

#include "core/grasp/task_constraints.h"

namespace semgrasp {

namespace {

std::vector<PartRegion> conservativeParts(const PlacedParts& placed, const std::string& task, const Eigen::Vector3d& margin,
                                          double clearance) {
  std::vector<PartRegion> out = placed.parts;
  const TaskEntry* entry = findTask(task);
  const bool keepClear = entry != nullptr && entry->rule == TaskRule::KeepClear;
  const auto needed = partsOfTask(task);
  for (size_t i = 0; i < out.size(); ++i) {
    PartRegion& r = out[i];
    if (std::find(needed.begin(), needed.end(), r.name) == needed.end()) continue;
    const Eigen::Vector3d size = r.box.sizes();
    Eigen::Vector3d grow = Eigen::Vector3d::Zero();
    const bool measured = i < placed.measured.size() && placed.measured[i];
    if (keepClear) {  // a part to keep clear of (an opening): wider, unless the target's surface gave it
      grow.head<2>() = (measured ? Eigen::Vector2d::Zero() : Eigen::Vector2d(margin.head<2>().cwiseProduct(size.head<2>()))) +
                       Eigen::Vector2d::Constant(clearance);
    } else {
      // A part to be on: shorter at both ends of its long axis (by the mapping's uncertainty,
      // unless the target's surface gave those ends, and by the clearance), never below a third.
      Eigen::Index axis = 0;
      size.maxCoeff(&axis);
      if (i < placed.axes.size()) axis = placed.axes[i];
      const double shrink = (measured ? 0.0 : margin[axis] * size[axis]) + clearance;
      grow[axis] = -std::min(shrink, size[axis] / 3.0);
    }
    r.box = Eigen::AlignedBox3d(r.box.min() - grow, r.box.max() + grow);
  }
  return out;
}

// The triangles of `target` (world) that reach into a part's box grown by `slack`, in the parts
// frame: the checks read the object's surface only inside its parts, and a hook judges every
// stable sample, so the rest of a dense mesh is left out.
TriangleMesh surfaceNearParts(const TriangleMesh& target, const Eigen::Isometry3d& partsFromWorld,
                              const std::vector<PartRegion>& parts, double slack) {
  TriangleMesh out;
  if (target.empty() || parts.empty()) return out;
  std::vector<int> index(target.vertices.size(), -1);
  std::vector<Eigen::Vector3d> local(target.vertices.size());
  for (size_t i = 0; i < target.vertices.size(); ++i) local[i] = partsFromWorld * target.vertices[i];
  for (const Eigen::Vector3i& t : target.triangles) {
    Eigen::AlignedBox3d b(local[static_cast<size_t>(t[0])]);
    b.extend(local[static_cast<size_t>(t[1])]);
    b.extend(local[static_cast<size_t>(t[2])]);
    const bool near = std::any_of(parts.begin(), parts.end(), [&](const PartRegion& r) {
      return Eigen::AlignedBox3d(r.box.min().array() - slack, r.box.max().array() + slack).intersects(b);
    });
    if (!near) continue;
    Eigen::Vector3i u;
    for (int k = 0; k < 3; ++k) {
      int& v = index[static_cast<size_t>(t[k])];
      if (v < 0) {
        v = static_cast<int>(out.vertices.size());
        out.vertices.push_back(local[static_cast<size_t>(t[k])]);
      }
      u[k] = v;
    }
    out.triangles.push_back(u);
  }
  return out;
}

constexpr double kSurfaceSlackM = 0.01;  // more than the checks' own slack (5 mm)

}  // namespace

Eigen::Vector3d mappingMargin(const PartPrior& prior, const PlacedParts& placed, double cap) {
  if (prior.onTarget || prior.empty()) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d s = prior.bounds.sizes(), t = placed.bounds.sizes();
  Eigen::Vector3d m;
  for (int i = 0; i < 3; ++i) m[i] = s[i] > 1e-9 ? std::min(cap, std::abs(t[i] / s[i] - 1.0)) : cap;
  return m;
}

FitPrediction::FitPrediction(const HandModel& hand, const std::string& task, const std::string& objectClass,
                             const PlacedParts& placed, const Eigen::Vector3d& margin, double clearance, const TriangleMesh& target)
    : hand_(hand), task_(task), partsFromWorld_(placed.frame.inverse()) {
  predicted_.info.name = "the target (parts from the prior)";
  predicted_.info.objectClass = objectClass;
  predicted_.info.parts = conservativeParts(placed, task, margin, clearance);
  predicted_.mesh = surfaceNearParts(target, partsFromWorld_, predicted_.info.parts, kSurfaceSlackM);
  const auto tasks = tasksOfClass(objectClass);
  usable_ = !placed.parts.empty() && std::find(tasks.begin(), tasks.end(), task) != tasks.end() && taskCheckable(task, predicted_);
  if (const PartRegion* p = predicted_.part(taskTargetPart(task))) {
    hasCentre_ = true;
    centre_ = placed.frame * p->box.center();
    // The long axis of the task's main part (a grip_mid is as wide as its grip: take the grip's).
    const PartRegion* main = predicted_.part(partsOfTask(task).front());
    const PartRegion* along = main ? main : p;
    Eigen::Index a = 0;
    along->box.sizes().maxCoeff(&a);
    axis_ = placed.frame.linear() * Eigen::Vector3d::Unit(a);
  }
}

FitVerdict FitPrediction::judge(const HandState& state, const std::vector<Contact>& contacts) const {
  FitVerdict v;
  // A grasp shifted along a grip, or spread to its ends, is less sure to stay on it than a centred one.
  if (hasCentre_)
    for (const Contact& c : contacts) v.partOffset = std::max(v.partOffset, std::abs((c.position - centre_).dot(axis_)));
  if (!usable_) return v;
  const ConstraintCheck c = checkTaskConstraintIn(task_, predicted_, hand_, partsFromWorld_, state, contacts);
  v.predictable = true;
  v.fits = c.ok;
  v.detail = c.detail;
  v.shortfall = c.shortfall;
  return v;
}

}  // namespace semgrasp
