// Re-executions under pose error (grasp_robustness.h).
#include "core/grasp/grasp_robustness.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/common/error.h"
#include "core/common/thread_pool.h"
#include "core/contact/grasp_placement.h"
#include "core/contact/pregrasp_spec.h"

namespace semgrasp {

namespace {

constexpr double kBackOffStepM = 0.005;   // further back-off while the opened hand still collides
constexpr double kMaxExtraBackOffM = 0.05;
constexpr double kTravelBeyondM = 0.03;   // the guarded move may go this far past the nominal pose

bool touches(const GraspWorld& world, const HandState& s) {
  const auto poses = world.hand().linkPoses(s);
  for (size_t l = 0; l < poses.size(); ++l)
    if (world.linkTouches(static_cast<int>(l), poses[l])) return true;
  return false;
}

}  // namespace

RobustnessParams seededRobustness(const RobustnessParams& p, uint64_t runSeed) {
  RobustnessParams r = p;
  r.seed = p.seed + runSeed * 0xD6E8FEB86659FD93ull;
  return r;
}

RobustnessParams checkingRobustness(const RobustnessParams& seeded) {
  RobustnessParams r = seeded;
  r.seed = seeded.seed ^ 0x9E3779B97F4A7C15ull;
  return r;
}

void validateRobustness(const RobustnessParams& p) {
  if (p.tries < 0) throw InvalidArgument("robustness: the number of tries must not be negative");
  if (p.firstTry < 0) throw InvalidArgument("robustness: the first try's index must not be negative");
  if (!(p.error.sigmaM >= 0.0) || !std::isfinite(p.error.sigmaM) || !(p.error.sigmaRad >= 0.0) || !std::isfinite(p.error.sigmaRad))
    throw InvalidArgument("robustness: the pose error's sigmas must be finite and not negative");
  if (!(p.backOffM >= 0.0) || !std::isfinite(p.backOffM)) throw InvalidArgument("robustness: the back-off must be finite and not negative");
}

Eigen::Isometry3d poseErrorSample(const PoseError& e, uint64_t seed, int index) {
  std::mt19937_64 rng(seed * 0xA24BAED4963EE407ull + static_cast<uint64_t>(index) + 1);
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Vector3d t(n(rng) * e.sigmaM, n(rng) * e.sigmaM, n(rng) * e.sigmaM);
  Eigen::Vector3d axis(n(rng), n(rng), n(rng));  // a normal triple is uniform in direction
  axis = axis.norm() > 1e-12 ? axis.normalized() : Eigen::Vector3d::UnitZ();
  const double angle = n(rng) * e.sigmaRad;
  Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
  d.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  d.translation() = t;
  return d;
}

void smallMove(const HandModel& hand, const SmallMove& m, uint64_t seed, Eigen::Isometry3d* delta, Eigen::VectorXd* open) {
  *delta = poseErrorSample({m.shiftM, m.turnRad}, seed, 0);
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull);
  std::normal_distribution<double> n(0.0, 1.0);
  const double flex = n(rng) * m.postureRad, spread = n(rng) * m.postureRad;
  for (size_t d = 0; d < hand.dofs().size(); ++d) {
    const HandDof& dof = hand.dofs()[d];
    double& v = (*open)[static_cast<Eigen::Index>(d)];
    v = std::clamp(v + (dof.closes ? flex : spread), dof.lower, dof.upper);
  }
}

HandState reexecutionStart(const GraspWorld& world, const HandState& closed, const Eigen::VectorXd& openDofs,
                           const Eigen::Isometry3d& d, double backOffM) {
  const HandModel& hand = world.hand();
  const Eigen::Isometry3d palm = palmPose(hand, closed);
  Eigen::Isometry3d moved = palm;
  moved.linear() = d.linear() * palm.linear();
  moved.translation() = palm.translation() + d.translation();
  HandState s = hand.stateFromDofs(moved * hand.palmFrame().inverse(), openDofs);
  const Eigen::Vector3d axis = s.wrist.linear().col(2);
  double back = backOffM;
  s.wrist.pretranslate(-axis * back);
  while (touches(world, s) && back < backOffM + kMaxExtraBackOffM) {
    s.wrist.pretranslate(-axis * kBackOffStepM);
    back += kBackOffStepM;
  }
  PregraspSpec spec;  // from where the back-off ended, moved in to contact
  spec.wrist = s.wrist;
  spec.dofs = openDofs;
  spec.travel = back + kTravelBeyondM;
  return spec.moveIn(world);
}

Robustness measureRobustness(const GraspWorld& world, const HandState& closed, const Eigen::VectorXd& openDofs,
                             const GraspEvalParams& eval, const RobustnessParams& p, const FitTest& fits,
                             const RobustnessTry& each) {
  validateRobustness(p);
  if (p.tries < 1) throw InvalidArgument("robustness: give at least one try");
  const HandModel& hand = world.hand();
  if (openDofs.size() != static_cast<Eigen::Index>(hand.dofs().size()))
    throw InvalidArgument("robustness: the pre-grasp posture has the wrong number of DOF values");
  GraspEvalParams gp = eval;
  gp.quality.computeVolume = false;
  struct Try {
    bool stable = false, held = false;
    double epsilon = 0.0;
    GraspResult grasp;  // kept only for `each`
  };
  std::vector<Try> out(static_cast<size_t>(p.tries));
  parallelFor(out.size(), resolveThreadCount(p.threads), [&](size_t i, int) {
    const HandState s = reexecutionStart(world, closed, openDofs, poseErrorSample(p.error, p.seed, p.firstTry + static_cast<int>(i)), p.backOffM);
    GraspResult g = autoGrasp(world, s, gp.autoGrasp);
    Try& t = out[i];
    if (each) t.grasp = g;
    if (!g.startCollisions.empty()) return;
    t.epsilon = contactQuality(world, g.contacts, gp).epsilon;
    t.stable = t.epsilon > 0.0;
    t.held = t.stable && (!fits || fits(g.state, g.contacts));
  });
  Robustness r;
  r.tries = p.tries;
  for (const Try& t : out) {
    r.stable += t.stable;
    r.held += t.held;
    r.meanEpsilon += t.epsilon;
  }
  r.meanEpsilon /= p.tries;
  if (each)
    for (size_t i = 0; i < out.size(); ++i) each(static_cast<int>(i), out[i].grasp, out[i].epsilon, out[i].held);
  return r;
}

}  // namespace semgrasp
