// The terms the search scores by (search_space.h): the contact energy a state is annealed on,
// the virtual contacts and free pads it reads, and the eq. 1 distance a closed grasp is kept with.
#include "core/planning/search_space.h"

#include <algorithm>

#include "core/planning/grasp_distance.h"

namespace semgrasp::planner {

namespace {
constexpr double kSurfaceSearchM = 0.1;  // a virtual contact looks for the surface this far
// ... and finding none scores worse than any it could find: 100 mm plus the largest facing term.
constexpr double kNoSurfaceEnergy = 100.0 + 40.0;
}  // namespace

// The virtual contacts the energy pulls onto the surface: the cells that were pressed in the
// exemplar (the pads that touched there should touch here), thinned to at most 16 spread over
// the pads; with no pressed cell, a few of every pad.
std::vector<int> virtualContacts(const HandModel& hand, const std::vector<double>& exemplarTactile) {
  std::vector<int> pressed;
  for (size_t c = 0; c < exemplarTactile.size() && c < hand.tactileCells().size(); ++c)
    if (exemplarTactile[c] > 0.0) pressed.push_back(static_cast<int>(c));
  if (!pressed.empty()) {
    std::vector<int> cells;
    const size_t stride = (pressed.size() + 15) / 16;
    for (size_t i = 0; i < pressed.size(); i += stride) cells.push_back(pressed[i]);
    return cells;
  }
  std::vector<int> cells;
  for (const TactilePad& p : hand.tactilePads()) {
    const std::vector<int> pick = p.link == 0 ? std::vector<int>{2, 9, 14, 21} : std::vector<int>{1, 10, 19};
    for (int k : pick)
      if (k < p.cellCount) cells.push_back(p.firstCell + k);
  }
  return cells;
}

// Pads the exemplar did not press (a finger that closed on air): their middle cell should stay
// clear of the surface here too, so that the contact pattern, not only the contacts, is kept.
std::vector<int> freePadCells(const HandModel& hand, const std::vector<double>& exemplarTactile) {
  std::vector<int> cells;
  if (exemplarTactile.size() != hand.tactileCells().size()) return cells;
  for (const TactilePad& p : hand.tactilePads()) {
    bool pressed = false;
    for (int i = 0; i < p.cellCount; ++i) pressed = pressed || exemplarTactile[static_cast<size_t>(p.firstCell + i)] > 0.0;
    if (!pressed) cells.push_back(p.firstCell + p.cellCount / 2);
  }
  return cells;
}

// Contact energy, at the closed posture: mean over virtual contacts of distance (mm) + 20 (1 - cos) between the pad
// normal and the direction to the nearest surface point; plus the posture hold.
double Search::energy(const Vec8& x) const {
  const auto poses = hand.linkPoses(stateOf(x, true));
  double e = 0.0;
  for (int c : vcs) {
    const TactileCell& cell = hand.tactileCells()[static_cast<size_t>(c)];
    const Eigen::Vector3d pt = poses[static_cast<size_t>(cell.link)] * cell.centre;
    const Eigen::Vector3d n = poses[static_cast<size_t>(cell.link)].linear() * cell.normal;
    const auto mp = world.object().closestPoint(pt, kSurfaceSearchM);
    if (!mp) {
      e += kNoSurfaceEnergy;
      continue;
    }
    const Eigen::Vector3d d = mp->point - pt;
    const double len = d.norm();
    // Facing only matters at a distance: a pad on (or a hair into) the surface is where it should be.
    const double facing = len > 2e-3 ? 1.0 - n.dot(d) / len : 0.0;
    e += len * 1e3 + 20.0 * facing;
  }
  e /= static_cast<double>(std::max<size_t>(1, vcs.size()));
  for (int c : freeCells) {  // 2 per mm closer than 10 mm
    const TactileCell& cell = hand.tactileCells()[static_cast<size_t>(c)];
    const auto mp = world.object().closestPoint(poses[static_cast<size_t>(cell.link)] * cell.centre, 0.01);
    if (mp) e += 2.0 * (10.0 - mp->distance * 1e3);
  }
  const double a = x[0] / range[0], b = x[1] / range[1];
  double off = 0.0;  // the wrist offset, each axis as a fraction of its range
  for (size_t i = 2; i < 8; ++i) off += (x[i] / range[i]) * (x[i] / range[i]);
  return e + p.postureWeight * (a * a + b * b) + p.offsetWeight * off;
}

// A closed grasp is kept when it is stable, with its eq. 1 distance to the exemplar.
void keepIfStable(const Search& S, GraspOutcome g, const Eigen::VectorXd& open, double e, int chain, int k, ChainOutput& out) {
  ++out.stats.closed;
  if (!g.grasp.contacts.empty()) ++out.stats.withContacts;
  if (!(g.quality.epsilon > 0.0)) return;
  ++out.stats.stable;
  std::vector<Eigen::Vector3d> tc;
  for (const auto& c : g.tactileContacts) tc.push_back(c.position);
  std::vector<double> joints;
  for (int ji : S.hand.reportedJoints()) joints.push_back(g.grasp.state.joints[S.hand.joints()[static_cast<size_t>(ji)].stateIndex]);
  PlannedGrasp pg;
  pg.distance = graspDistance(tc, joints, S.exemplarContacts, S.exemplar.joints, S.p.alpha);
  pg.energy = e;
  pg.chain = chain;
  pg.iteration = k;
  pg.openDofs = open;
  pg.outcome = std::move(g);
  out.grasps.push_back(std::move(pg));
}

void closeState(const Search& S, const HandState& s, double e, int chain, int k, const GraspEvalParams& gp, ChainOutput& out) {
  keepIfStable(S, closeAndEvaluate(S.world, s, gp), S.hand.dofsOf(s), e, chain, k, out);
}

}  // namespace semgrasp::planner
