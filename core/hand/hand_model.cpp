#include "core/hand/hand_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/common/error.h"

namespace semgrasp {

namespace {

constexpr double kLimitSlack = 1e-9;  // rad; values this far past a limit are still accepted

template <typename Items>
int indexByName(const Items& items, const std::string& name, const char* what) {
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  std::ostringstream os;
  os << "unknown " << what << " '" << name << "'; the hand has:";
  for (const auto& it : items) os << ' ' << it.name;
  throw InvalidArgument(os.str());
}

bool finitePose(const Eigen::Isometry3d& pose) { return pose.matrix().allFinite(); }

}  // namespace

int HandModel::linkIndex(const std::string& name) const { return indexByName(links_, name, "link"); }
int HandModel::jointIndex(const std::string& name) const { return indexByName(joints_, name, "joint"); }

HandState HandModel::stateFromDofs(const Eigen::Isometry3d& wrist, const Eigen::VectorXd& dofs) const {
  if (dofs.size() != static_cast<Eigen::Index>(dofs_.size()))
    throw InvalidArgument("expected " + std::to_string(dofs_.size()) + " DOF values, got " +
                          std::to_string(dofs.size()));
  HandState s;
  s.wrist = wrist;
  s.joints = Eigen::VectorXd::Zero(movableCount_);
  for (size_t d = 0; d < dofs_.size(); ++d) {
    const HandDof& dof = dofs_[d];
    const double v = std::clamp(dofs[static_cast<Eigen::Index>(d)], dof.lower, dof.upper);
    for (size_t k = 0; k < dof.joints.size(); ++k) {
      const HandJoint& j = joints_[static_cast<size_t>(dof.joints[k])];
      s.joints[j.stateIndex] = std::clamp(dof.ratios[k] * v, j.lower, j.upper);
    }
  }
  return s;
}

Eigen::VectorXd HandModel::dofsOf(const HandState& state) const {
  Eigen::VectorXd d(static_cast<Eigen::Index>(dofs_.size()));
  for (size_t i = 0; i < dofs_.size(); ++i) {
    const HandJoint& j = joints_[static_cast<size_t>(dofs_[i].joints.front())];
    d[static_cast<Eigen::Index>(i)] = state.joints[j.stateIndex] / dofs_[i].ratios.front();
  }
  return d;
}

HandState HandModel::stateFromJoints(const Eigen::Isometry3d& wrist, const std::vector<double>& reported) const {
  if (reported.size() != reported_.size())
    throw InvalidArgument("expected " + std::to_string(reported_.size()) + " joint values, got " +
                          std::to_string(reported.size()));
  HandState s = stateFromDofs(wrist, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dofs_.size())));
  for (size_t r = 0; r < reported_.size(); ++r)
    s.joints[joints_[static_cast<size_t>(reported_[r])].stateIndex] = reported[r];
  // Locked joints (not reported) follow the first joint of their DOF.
  for (const HandDof& dof : dofs_) {
    if (dof.breakaway) continue;
    const double v = s.joints[joints_[static_cast<size_t>(dof.joints.front())].stateIndex] / dof.ratios.front();
    for (size_t k = 1; k < dof.joints.size(); ++k)
      s.joints[joints_[static_cast<size_t>(dof.joints[k])].stateIndex] = dof.ratios[k] * v;
  }
  validate(s);
  return s;
}

void HandModel::validate(const HandState& state) const {
  if (!finitePose(state.wrist)) throw InvalidArgument("hand wrist pose is not finite (NaN or infinity)");
  const Eigen::Matrix3d r = state.wrist.linear();
  if (!(r.transpose() * r).isApprox(Eigen::Matrix3d::Identity(), 1e-6) || r.determinant() < 0)
    throw InvalidArgument("hand wrist rotation is not a proper rotation");
  if (state.joints.size() != movableCount_)
    throw InvalidArgument("expected " + std::to_string(movableCount_) + " joint values, got " +
                          std::to_string(state.joints.size()));
  for (const HandJoint& j : joints_) {
    if (!j.movable) continue;
    const double v = state.joints[j.stateIndex];
    if (!std::isfinite(v)) throw InvalidArgument("joint " + j.name + " is not finite");
    if (v < j.lower - kLimitSlack || v > j.upper + kLimitSlack) {
      std::ostringstream os;
      os << "joint " << j.name << " = " << v << " rad is outside its limits [" << j.lower << ", " << j.upper << "]";
      throw InvalidArgument(os.str());
    }
  }
}

std::vector<Eigen::Isometry3d> HandModel::linkPoses(const HandState& state) const {
  std::vector<Eigen::Isometry3d> poses(links_.size(), state.wrist);
  for (const HandJoint& j : joints_) {  // parents come first
    Eigen::Isometry3d t = poses[static_cast<size_t>(j.parentLink)] * j.origin;
    if (j.movable) t.rotate(Eigen::AngleAxisd(state.joints[j.stateIndex], j.axis));
    poses[static_cast<size_t>(j.childLink)] = t;
  }
  return poses;
}

}  // namespace semgrasp
