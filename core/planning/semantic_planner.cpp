#include "core/planning/semantic_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "core/common/error.h"
#include "core/common/thread_pool.h"
#include "core/contact/grasp_placement.h"
#include "core/planning/fit_prediction.h"
#include "core/planning/grasp_distance.h"
#include "core/grasp/task_constraints.h"

namespace semgrasp {

namespace {

constexpr int kDims = 8;  // spread, flexion, roll, pitch, yaw, x, y, z
using Vec8 = std::array<double, kDims>;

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

constexpr double kBackOffStepM = 0.005;  // a colliding state backs off along its approach by this much at a time

// The part prior's verdict on a kept grasp, in the grasp's own fields.
void judge(const FitPrediction& fit, PlannedGrasp& g) {
  const FitVerdict v = fit.judge(g.outcome.grasp.state, g.outcome.grasp.contacts);
  g.partOffset = v.partOffset;
  g.predictable = v.predictable;
  g.predictedFit = v.fits;
  g.predicted = v.detail;
  g.shortfall = v.shortfall;
}

struct Search {
  const GraspWorld& world;
  const HandModel& hand;
  const PlannerParams& p;
  const SemanticGrasp& exemplar;
  HandState start;
  Eigen::Isometry3d startPalm;
  std::vector<int> vcs;
  std::vector<Eigen::Vector3d> exemplarContacts;
  std::vector<int> freeCells;
  Vec8 range;

  // Flexion before closing: the exemplar's own pre-grasp when it recorded one.
  double preshape(size_t d) const { return exemplar.preDofs.empty() ? p.preshapeRad : exemplar.preDofs[d]; }

  // The pre-grasp (fingers at the preshape) and, for the energy, the same wrist with the posture
  // the exemplar closed to, moved by the amplitudes: where the pads would land.
  HandState stateOf(const Vec8& x, bool closedPosture = false) const {
    Eigen::Isometry3d off = Eigen::Isometry3d::Identity();
    off.translate(Eigen::Vector3d(x[5], x[6], x[7]));
    off.rotate(Eigen::AngleAxisd(x[4], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(x[3], Eigen::Vector3d::UnitY()) *
               Eigen::AngleAxisd(x[2], Eigen::Vector3d::UnitX()));
    Eigen::VectorXd dofs(static_cast<Eigen::Index>(hand.dofs().size()));
    for (size_t d = 0; d < hand.dofs().size(); ++d)
      dofs[static_cast<Eigen::Index>(d)] = hand.dofs()[d].closes ? (closedPosture ? exemplar.dofs[d] : preshape(d)) + x[1]
                                                                 : exemplar.dofs[d] + x[0];
    return hand.stateFromDofs(startPalm * off * hand.palmFrame().inverse(), dofs);
  }

  bool collides(const HandState& s) const {
    const auto poses = hand.linkPoses(s);
    for (size_t l = 0; l < poses.size(); ++l)
      if (world.linkTouches(static_cast<int>(l), poses[l])) return true;
    return false;
  }

  // A colliding state backs off along the approach axis (the offset's z) until it is free; false
  // when the offset range ends first.
  bool backOff(Vec8& y, HandState& sy) const {
    while (y[7] - kBackOffStepM >= -range[7]) {
      y[7] -= kBackOffStepM;
      sy = stateOf(y);
      if (!collides(sy)) return true;
    }
    return false;
  }

  // Contact energy, at the closed posture: mean over virtual contacts of distance (mm) + 20 (1 - cos) between the pad
  // normal and the direction to the nearest surface point; plus the posture hold.
  double energy(const Vec8& x) const {
    const auto poses = hand.linkPoses(stateOf(x, true));
    double e = 0.0;
    for (int c : vcs) {
      const TactileCell& cell = hand.tactileCells()[static_cast<size_t>(c)];
      const Eigen::Vector3d pt = poses[static_cast<size_t>(cell.link)] * cell.centre;
      const Eigen::Vector3d n = poses[static_cast<size_t>(cell.link)].linear() * cell.normal;
      const auto mp = world.object().closestPoint(pt, 0.1);
      if (!mp) {
        e += 100.0 + 40.0;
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
};

struct ChainOutput {
  std::vector<PlannedGrasp> grasps;
  PlanStats stats;
};

void closeState(const Search& S, const HandState& s, double e, int chain, int k, const GraspEvalParams& gp, ChainOutput& out);

void runChain(const Search& S, int chain, std::atomic<long>& done, const std::atomic<bool>& cancel, ChainOutput& out) {
  std::mt19937_64 rng(S.p.seed + static_cast<uint64_t>(chain) * 0x9E3779B97F4A7C15ull);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Vec8 x{};
  HandState s = S.stateOf(x);
  double e = S.energy(x);
  int lastClose = -S.p.closeEvery;
  Vec8 best = x;
  double bestE = e;
  GraspEvalParams gp = S.p.grasp;
  gp.quality.computeVolume = false;  // volume only for the kept grasps
  // The adjusted pose itself is the first candidate: on the source object it is the exemplar.
  if (chain == 0 && !S.collides(s)) closeState(S, s, e, chain, -1, gp, out);
  for (int k = 0; k < S.p.iterations && !cancel.load(std::memory_order_relaxed); ++k) {
    done.fetch_add(1, std::memory_order_relaxed);
    const double t = S.p.t0 * std::exp(-S.p.cooling * k / S.p.iterations);
    const double scale = std::max(0.02, std::sqrt(t / S.p.t0));
    Vec8 y = x;
    for (int i = 0; i < kDims; ++i) {
      y[static_cast<size_t>(i)] += gauss(rng) * scale * S.range[static_cast<size_t>(i)];
      y[static_cast<size_t>(i)] = std::clamp(y[static_cast<size_t>(i)], -S.range[static_cast<size_t>(i)], S.range[static_cast<size_t>(i)]);
    }
    const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);  // drawn every step: keeps the stream fixed
    ++out.stats.states;
    HandState sy = S.stateOf(y);
    if (S.collides(sy)) {
      ++out.stats.collisions;
      if (!S.backOff(y, sy)) continue;
      ++out.stats.backedOff;
    }
    const double ey = S.energy(y);
    if (ey <= e || u < std::exp(-(ey - e) / t)) {
      x = y;
      s = sy;
      e = ey;
      if (e < bestE) {
        bestE = e;
        best = x;
      }
    } else {
      continue;
    }
    if (e >= S.p.closeBelowEnergy || k - lastClose < S.p.closeEvery) continue;
    lastClose = k;
    closeState(S, s, e, chain, k, gp, out);
  }
  // A chain that never got low enough still closes its best state: report what it gives.
  if (out.stats.closed == (chain == 0 ? 1 : 0) && !cancel.load()) closeState(S, S.stateOf(best), bestE, chain, S.p.iterations, gp, out);
}

// A closed grasp is kept when it is stable, with its eq. 1 distance to the exemplar.
void keepIfStable(const Search& S, GraspOutcome g, double e, int chain, int k, ChainOutput& out) {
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
  pg.outcome = std::move(g);
  out.grasps.push_back(std::move(pg));
}

void closeState(const Search& S, const HandState& s, double e, int chain, int k, const GraspEvalParams& gp, ChainOutput& out) {
  keepIfStable(S, closeAndEvaluate(S.world, s, gp), e, chain, k, out);
}

bool nearlySame(const HandModel& hand, const PlannedGrasp& a, const PlannedGrasp& b) {
  const HandState& s = a.outcome.grasp.state;
  const HandState& t = b.outcome.grasp.state;
  if ((s.wrist.translation() - t.wrist.translation()).norm() > 0.003) return false;
  if (Eigen::AngleAxisd(s.wrist.linear().transpose() * t.wrist.linear()).angle() > 3.0 * M_PI / 180) return false;
  for (int ji : hand.reportedJoints()) {
    const int i = hand.joints()[static_cast<size_t>(ji)].stateIndex;
    if (std::abs(s.joints[i] - t.joints[i]) > 0.02) return false;
  }
  return true;
}

}  // namespace

std::vector<std::pair<size_t, size_t>> findExemplars(const AffordanceMap& map, const std::string& label) {
  std::vector<std::pair<size_t, size_t>> found;
  std::set<std::string> labels;
  for (size_t i = 0; i < map.size(); ++i)
    for (size_t k = 0; k < map.entries[i].grasps.size(); ++k) {
      labels.insert(map.entries[i].grasps[k].label);
      if (map.entries[i].grasps[k].label == label) found.emplace_back(i, k);
    }
  if (found.empty()) {
    std::string known;
    for (const auto& l : labels) known += (known.empty() ? "" : ", ") + l;
    throw InvalidArgument("the map of " + map.meta.objectName + " holds no grasp labelled '" + label + "' (it holds: " +
                          (known.empty() ? "no grasps at all; add some with semgrasp author" : known) + ")");
  }
  return found;
}

namespace {

// Step 3 around one exemplar: place the hand at the exemplar's direction on the target (the
// adjusted pose), move in to contact; close the sampled pre-grasps, then run the chains. Grasps
// carry the exemplar.
struct ExemplarSearch {
  ExemplarUse use;
  std::vector<PlannedGrasp> grasps;
  PlanStats stats;
};

struct Budget {
  int samples = 0, iterations = 0;  // per exemplar
};

// The centre of the samples: the exemplar's approach on the target, aimed at the task's part
// (PlacedParts::aims) when the prior places one, else at the exemplar's own contacts carried
// over by proportions, else where its approach line passes the target's centre.
SampleCentre sampleCentre(const Search& S, const SemanticGrasp& exemplar, const Eigen::Isometry3d& palm, const FitPrediction& fit,
                          const PlacedParts& placed, const PartPrior& prior, const Eigen::AlignedBox3d& box) {
  SampleCentre c;
  approachOfPalm(palm, &c.pose.direction, &c.pose.rollDeg);
  for (size_t d = 0; d < S.hand.dofs().size(); ++d) {
    if (!S.hand.dofs()[d].closes) {
      c.pose.spreadRad = exemplar.dofs[d];
    } else {
      c.pose.flexRad = S.preshape(d);  // the closing DOFs share one pre-flexion in a sample
    }
  }
  const Eigen::Vector3d axis = palm.linear().col(2);
  const Eigen::Vector3d onLine = palm.translation() + axis * axis.dot(box.center() - palm.translation());
  c.pose.aim = onLine;
  c.aimHalf = 0.1 * box.sizes();
  const PartRegion* part = fit.part(taskTargetPart(fit.task()));
  if (part != nullptr) {
    c.pose.aim = placed.aimAt(part->name).value_or(placed.frame * part->box.center());
    c.aimAxes = placed.frame.linear();
    c.aimHalf = 0.35 * part->box.sizes();
  } else if (!placed.parts.empty() && !exemplar.tactileContacts.empty() && !prior.onTarget) {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (const auto& t : exemplar.tactileContacts) m += exemplar.wrist * t.position;
    m /= static_cast<double>(exemplar.tactileContacts.size());
    c.pose.aim = placed.frame * mapByProportions(m, prior.bounds, placed.bounds);
    c.aimAxes = placed.frame.linear();
    c.aimHalf = 0.1 * placed.bounds.sizes();
  }
  return c;
}

ExemplarSearch searchAroundExemplar(const GraspWorld& world, const HandModel& hand, const TriangleMesh& posedTarget,
                                    const SemanticGrasp& exemplar, size_t exemplarIndex, ExemplarUse use, double headingDeg,
                                    const PlannerParams& p, const Budget& budget, const FitPrediction& fit, const PlacedParts& placed,
                                    const PartPrior& prior, std::atomic<long>& done, std::atomic<bool>& cancel) {
  ExemplarSearch out;
  use.adjusted = {exemplar.direction.latDeg, wrapLongitudeDeg(exemplar.direction.lonDeg + headingDeg)};
  const Eigen::AlignedBox3d box = posedTarget.bounds();
  const double radius = 0.5 * box.diagonal().norm();
  const Eigen::Isometry3d placedPalm = viewFrame(use.adjusted, box.center()) * exemplar.palmInView;
  Eigen::Isometry3d palm = placedPalm;
  const double back = radius + 0.05;
  palm.translation() -= palm.linear().col(2) * back;
  Eigen::VectorXd open(static_cast<Eigen::Index>(hand.dofs().size()));
  for (size_t d = 0; d < hand.dofs().size(); ++d)
    open[static_cast<Eigen::Index>(d)] = hand.dofs()[d].closes ? (exemplar.preDofs.empty() ? 0.0 : exemplar.preDofs[d])
                                                               : exemplar.dofs[d];
  use.start = hand.stateFromDofs(palm * hand.palmFrame().inverse(), open);
  approachToContact(world, use.start, back + radius, 2e-3, nullptr);
  PlannerParams q = p;
  q.iterations = budget.iterations;
  Search S{world, hand, q, exemplar, use.start, palmPose(hand, use.start), virtualContacts(hand, exemplar.tactile), {}, {}, {}};
  for (const auto& c : exemplar.tactileContacts) S.exemplarContacts.push_back(c.position);
  S.freeCells = freePadCells(hand, exemplar.tactile);
  S.range = {p.spreadRangeRad, p.flexRangeRad, p.maxTurnRad, p.maxTurnRad, p.maxTurnRad, p.maxShiftM, p.maxShiftM, p.maxShiftM};
  const int threads = resolveThreadCount(p.threads);
  auto keepGoing = [&](size_t, size_t) { return !cancel.load(); };
  // Part 1: the sampled pre-grasps, in rounds. Each round's grasps are merged in sample order,
  // judged, and the best so far centre the next round (so the thread count changes nothing).
  const SampleCentre first = sampleCentre(S, exemplar, placedPalm, fit, placed, prior, box);
  SampleSpread spread = p.spread;
  spread.table = p.table;
  GraspEvalParams gp = p.grasp;
  gp.quality.computeVolume = false;  // volume only for the kept grasps
  std::vector<ChainOutput> sampled;
  std::vector<PlannedGrasp> kept;  // stable samples so far, in sample order
  std::vector<SweepPose> posesOf(static_cast<size_t>(budget.samples));
  const uint64_t sampleSeed = p.seed + 0x632BE59BD9B4E019ull * (exemplarIndex + 1);
  const size_t roundSize = static_cast<size_t>(std::max(1, p.roundSize));
  std::vector<SampleCentre> centres{first};
  long predictedFit = 0;
  for (size_t from = 0, round = 0; from < static_cast<size_t>(budget.samples) && !cancel.load(); from += roundSize, ++round) {
    if (round >= 2 && predictedFit >= p.enoughFit) {
      done.fetch_add(static_cast<long>(budget.samples) - static_cast<long>(from), std::memory_order_relaxed);  // skipped: the bar completes
      break;
    }
    const size_t to = std::min(static_cast<size_t>(budget.samples), from + roundSize);
    std::vector<ChainOutput> outs(static_cast<size_t>(std::max(1, threads)));
    try {
      parallelFor(to - from, threads, [&](size_t k, int worker) {
        const size_t i = from + k;
        const SampleCentre& c = centres[k % centres.size()];
        // Sample 0 is the exemplar's approach itself; later rounds never re-close their centres (i > 0).
        posesOf[i] = localSample(c, hand, spread, sampleSeed, i);
        ChainOutput& o = outs[static_cast<size_t>(worker)];
        keepIfStable(S, closeSweepPose(world, posesOf[i], gp), 0.0, -1, static_cast<int>(i), o);
        ++o.stats.samples;
        done.fetch_add(1, std::memory_order_relaxed);
      }, keepGoing);
    } catch (const Cancelled&) {
      return out;  // the caller sees `cancel` and throws
    }
    std::vector<PlannedGrasp> fresh;
    for (auto& o : outs) {
      for (auto& g : o.grasps) fresh.push_back(std::move(g));
      o.grasps.clear();
      sampled.push_back(std::move(o));
    }
    std::sort(fresh.begin(), fresh.end(), [](const PlannedGrasp& a, const PlannedGrasp& b) { return a.iteration < b.iteration; });
    for (auto& g : fresh) {
      judge(fit, g);
      predictedFit += g.predictedFit;
      kept.push_back(std::move(g));
    }
    // The next round's centres: predicted to fit first, then nearest to fitting, then eq. 1.
    std::vector<const PlannedGrasp*> order;
    for (const auto& g : kept) order.push_back(&g);
    std::sort(order.begin(), order.end(), [](const PlannedGrasp* a, const PlannedGrasp* b) {
      if (a->predictedFit != b->predictedFit) return a->predictedFit;
      if (a->shortfall != b->shortfall) return a->shortfall < b->shortfall;
      if (a->distance != b->distance) return a->distance < b->distance;
      return a->iteration < b->iteration;
    });
    if (order.empty()) continue;  // nothing stable yet: the next round is centred as this one
    centres.clear();
    for (size_t e = 0; e < order.size() && static_cast<int>(e) < std::max(1, p.elites); ++e) {
      SampleCentre c = first;
      c.pose = posesOf[static_cast<size_t>(order[e]->iteration)];
      c.aimHalf *= 0.5;
      centres.push_back(c);
    }
  }
  ChainOutput all;
  all.grasps = std::move(kept);
  sampled.push_back(std::move(all));
  // Part 2: the annealing chains; each chain is one task, whatever the thread count.
  std::vector<ChainOutput> outs(static_cast<size_t>(p.chains));
  parallelFor(static_cast<size_t>(p.chains), std::min(threads, p.chains), [&](size_t c, int) {
    runChain(S, static_cast<int>(c), done, cancel, outs[c]);
  });
  for (auto* list : {&sampled, &outs})
    for (auto& o : *list) {
      out.stats.add(o.stats);
      for (auto& g : o.grasps) out.grasps.push_back(std::move(g));
    }
  out.use = use;
  return out;
}

// The ranking: predicted to fit first (when asked), of the others the nearest to fitting, then the
// score, then a fixed order.
bool ranksBefore(const PlannedGrasp& a, const PlannedGrasp& b, bool fitFirst) {
  if (fitFirst && a.predictedFit != b.predictedFit) return a.predictedFit;
  if (fitFirst && !a.predictedFit && a.shortfall != b.shortfall) return a.shortfall < b.shortfall;  // nearer to fitting first
  if (a.score != b.score) return a.score < b.score;
  if (a.exemplar != b.exemplar) return a.exemplar < b.exemplar;
  if (a.chain != b.chain) return a.chain < b.chain;
  return a.iteration < b.iteration;
}

}  // namespace

PlanResult planSemanticGrasp(const AffordanceMap& map, std::shared_ptr<const HandModel> handPtr, const TriangleMesh& posedTarget,
                             const std::string& task, const PlannerParams& p, const Progress& progress, const PartPrior& prior) {
  const auto t0 = std::chrono::steady_clock::now();
  if (p.chains < 1 || p.iterations < 1 || p.top < 1 || p.maxExemplars < 1 || p.samples < 0 || p.roundSize < 1)
    throw InvalidArgument("planner: chains, iterations, top, max exemplars and the round size must be positive, samples not negative");
  if (!(p.partWeight >= 0.0) || !std::isfinite(p.partWeight)) throw InvalidArgument("planner: the part weight must be a non-negative number");
  const HandModel& hand = *handPtr;
  PlanResult r;
  // Step 1: the exemplars of the label, in map order (at most maxExemplars).
  auto ex = findExemplars(map, task);
  if (ex.size() > static_cast<size_t>(p.maxExemplars)) ex.resize(static_cast<size_t>(p.maxExemplars));
  std::vector<SemanticGrasp> exemplars;
  for (const auto& [entry, index] : ex) {
    exemplars.push_back(fromRecord(map.entries[entry].grasps[index].record, map.meta.objectName + " map"));
    if (exemplars.back().hand != hand.name())
      throw InvalidArgument("the exemplar was authored with the hand '" + exemplars.back().hand + "', not '" + hand.name() + "'");
  }
  // Step 2: estimate the approach from the initial view, which fixes the heading; the part prior
  // is placed with that heading.
  auto renderer = makeDepthRenderer(p.estimator.renderer, posedTarget);
  r.estimate = estimateFromView(map, *renderer, posedTarget, p.initial, p.estimator);
  r.headingDeg = wrapLongitudeDeg(p.initial.lonDeg - r.estimate.direction.lonDeg);
  if (!prior.empty()) r.parts = placeParts(prior, posedTarget, r.headingDeg);
  r.partsOnTarget = prior.onTarget && !prior.empty();
  const FitPrediction fit(hand, task, map.meta.objectClass, r.parts, mappingMargin(prior, r.parts, p.predictMargin));
  WorldOptions wo;
  wo.table = p.table;
  const GraspWorld world(handPtr, posedTarget, wo);
  // Step 3 around each exemplar in turn; the samples and the annealing are shared between them.
  const int n = static_cast<int>(exemplars.size());
  const Budget budget{p.samples / n, std::max(1, p.iterations / n)};
  const long total = (static_cast<long>(p.chains) * budget.iterations + budget.samples) * n;
  std::atomic<long> done{0};
  std::atomic<bool> cancel{false}, finished{false};
  bool cancelled = false;
  std::vector<ExemplarSearch> searches;
  std::exception_ptr failure;
  std::thread worker([&] {
    try {
      for (size_t e = 0; e < exemplars.size() && !cancel.load(); ++e)
        searches.push_back(searchAroundExemplar(world, hand, posedTarget, exemplars[e], e, {ex[e].first, ex[e].second, {}, {}},
                                                r.headingDeg, p, budget, fit, r.parts, prior, done, cancel));
    } catch (...) {
      failure = std::current_exception();
    }
    finished = true;
  });
  while (!finished.load()) {
    if (progress && !cancelled && !progress(static_cast<size_t>(std::min(done.load(), total)), static_cast<size_t>(total))) {
      cancel = true;
      cancelled = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  worker.join();
  if (failure) std::rethrow_exception(failure);
  if (cancelled) {
    progress(static_cast<size_t>(std::min(done.load(), total)), static_cast<size_t>(total));  // the work actually done
    throw Cancelled();
  }
  // Judge, score and merge in a fixed order; drop near-duplicates.
  std::vector<PlannedGrasp> all;
  for (size_t e = 0; e < searches.size(); ++e) {
    r.stats.add(searches[e].stats);  // predictedFit is counted below, once every grasp is judged
    r.exemplars.push_back(searches[e].use);
    for (auto& g : searches[e].grasps) {
      g.exemplar = e;
      if (g.chain >= 0) judge(fit, g);  // samples were judged during their rounds
      g.score = g.distance + p.partWeight * g.partOffset;
      r.stats.predictedFit += g.predictedFit;
      all.push_back(std::move(g));
    }
  }
  std::sort(all.begin(), all.end(), [&](const PlannedGrasp& a, const PlannedGrasp& b) { return ranksBefore(a, b, p.fitFirst); });
  for (auto& g : all) {
    if (static_cast<int>(r.grasps.size()) >= p.top) break;
    bool dup = false;
    for (const auto& k : r.grasps) dup = dup || nearlySame(hand, k, g);
    if (dup) continue;
    g.outcome.quality = contactQuality(world, g.outcome.grasp.contacts, p.grasp);  // now with the volume
    r.grasps.push_back(std::move(g));
  }
  // The exemplar reported on its own is the one behind the best grasp (the first when none).
  const size_t lead = r.grasps.empty() ? 0 : r.grasps.front().exemplar;
  r.exemplar = exemplars[lead];
  r.exemplarEntry = r.exemplars[lead].entry;
  r.exemplarIndex = r.exemplars[lead].index;
  r.adjusted = r.exemplars[lead].adjusted;
  r.start = r.exemplars[lead].start;
  if (r.grasps.empty()) {
    std::ostringstream os;
    os << "no stable grasp from " << exemplars.size() << (exemplars.size() == 1 ? " exemplar: " : " exemplars: ")
       << r.stats.samples << " sampled pre-grasps and " << r.stats.states << " annealing states tried, " << r.stats.collisions
       << " collided (" << r.stats.backedOff << " backed off free), " << r.stats.closed << " closed, " << r.stats.withContacts
       << " with contacts, " << r.stats.stable << " stable (epsilon > 0)";
    r.reason = os.str();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace semgrasp
