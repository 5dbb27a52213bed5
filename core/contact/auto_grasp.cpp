#include "core/contact/auto_grasp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace semgrasp {

namespace {

constexpr double kFreeStepShare = 0.8;  // a free-space step spends at most this share of the distance bound

// True when joint `j` is `link`'s parent joint or an ancestor of it.
bool drives(const HandModel& hand, int j, int link) {
  for (int pj = hand.links()[static_cast<size_t>(link)].parentJoint; pj >= 0;
       pj = hand.links()[static_cast<size_t>(hand.joints()[static_cast<size_t>(pj)].parentLink)].parentJoint)
    if (pj == j) return true;
  return false;
}

// Largest distance any point of `link` can have from joint j's axis, whatever the joints between
// them do: joint-origin hops along the chain are rigid, then the link's bounding sphere.
double reach(const GraspWorld& world, const std::vector<Eigen::Isometry3d>& poses, int j, int link) {
  const HandModel& hand = world.hand();
  auto origin = [&](int joint) {
    const HandJoint& hj = hand.joints()[static_cast<size_t>(joint)];
    return Eigen::Vector3d(poses[static_cast<size_t>(hj.parentLink)] * hj.origin.translation());
  };
  std::vector<int> chain;  // joints from L's parent up to j
  for (int pj = hand.links()[static_cast<size_t>(link)].parentJoint; pj >= 0;
       pj = hand.links()[static_cast<size_t>(hand.joints()[static_cast<size_t>(pj)].parentLink)].parentJoint) {
    chain.push_back(pj);
    if (pj == j) break;
  }
  double r = 0.0;
  for (size_t k = chain.size() - 1; k > 0; --k) r += (origin(chain[k]) - origin(chain[k - 1])).norm();
  const auto& s = world.samples(link);
  r += (origin(chain.front()) - poses[static_cast<size_t>(link)] * s.centre).norm() + s.radius;
  return r;
}

struct Mover {
  std::vector<int> joints;  // joint indices driven in this phase
  std::vector<double> ratios;
  std::vector<int> links;   // links they move
  std::vector<double> speed;  // per link: bound on surface speed per unit DOF value
};

Mover makeMover(const GraspWorld& world, const std::vector<Eigen::Isometry3d>& poses, const HandDof& dof,
                size_t firstJoint) {
  const HandModel& hand = world.hand();
  Mover m;
  for (size_t k = firstJoint; k < dof.joints.size(); ++k) {
    m.joints.push_back(dof.joints[k]);
    m.ratios.push_back(dof.ratios[k]);
  }
  for (size_t l = 0; l < hand.links().size(); ++l) {
    double speed = 0.0;
    for (size_t k = 0; k < m.joints.size(); ++k)
      if (drives(hand, m.joints[k], static_cast<int>(l)))
        speed += m.ratios[k] * reach(world, poses, m.joints[k], static_cast<int>(l));
    if (speed > 0.0) {
      m.links.push_back(static_cast<int>(l));
      m.speed.push_back(speed);
    }
  }
  return m;
}

FingerOutcome closeDof(const GraspWorld& world, HandState& s, const HandDof& dof, const AutoGraspParams& p,
                       const std::vector<std::string>& startCollisions) {
  const HandModel& hand = world.hand();
  FingerOutcome out;
  out.dof = dof.name;
  const auto poses0 = hand.linkPoses(s);
  Mover phase = makeMover(world, poses0, dof, 0);
  for (int l : phase.links)
    if (std::find(startCollisions.begin(), startCollisions.end(), hand.links()[static_cast<size_t>(l)].name) !=
        startCollisions.end()) {
      out.stoppedBy = "start collision";
      return out;
    }
  bool breakawayPhase = false;
  const int proximalLink = hand.joints()[static_cast<size_t>(dof.joints.front())].childLink;
  auto toBreakaway = [&](const char* why) {
    out.stoppedBy = why;
    if (!dof.breakaway || dof.joints.size() < 2 || breakawayPhase) return false;
    breakawayPhase = true;
    phase = makeMover(world, hand.linkPoses(s), dof, 1);
    return true;
  };
  auto advanced = [&](const HandState& from, double dv) {
    HandState t = from;
    for (size_t k = 0; k < phase.joints.size(); ++k) {
      const HandJoint& j = hand.joints()[static_cast<size_t>(phase.joints[k])];
      t.joints[j.stateIndex] = std::min(j.upper, t.joints[j.stateIndex] + phase.ratios[k] * dv);
    }
    return t;
  };
  auto touching = [&](const HandState& t) {  // first moving link touching at t, or -1
    const auto poses = hand.linkPoses(t);
    for (int l : phase.links)
      if (world.linkTouches(l, poses[static_cast<size_t>(l)])) return l;
    return -1;
  };
  for (; out.steps < p.maxStepsPerFinger; ++out.steps) {
    double speed = 0.0, room = std::numeric_limits<double>::infinity();
    for (double v : phase.speed) speed = std::max(speed, v);
    for (size_t k = 0; k < phase.joints.size(); ++k) {
      const HandJoint& j = hand.joints()[static_cast<size_t>(phase.joints[k])];
      room = std::min(room, (j.upper - s.joints[j.stateIndex]) / phase.ratios[k]);
    }
    if (room <= 1e-12) {
      const HandJoint& first = hand.joints()[static_cast<size_t>(phase.joints.front())];
      const bool firstAtLimit = first.upper - s.joints[first.stateIndex] <= 1e-12;
      if (!breakawayPhase && firstAtLimit && toBreakaway("proximal joint limit")) continue;
      out.stoppedBy = breakawayPhase ? out.stoppedBy + ", distal joint limit" : "joint limit";
      return out;
    }
    // No point of a moving link travels more than maxStepMotion in one step.
    const double dv = std::min(room, p.maxStepMotion / speed);
    // Far from everything, a longer step cannot touch: no point of link l moves more than
    // speed_l * dv, and a lower bound on its distance (less a margin) bounds that. Such a step
    // needs no collision test, so a finger closing on air reaches its limit in a few jumps.
    double freeDv = std::numeric_limits<double>::infinity();
    const auto posesNow = hand.linkPoses(s);
    for (size_t k = 0; k < phase.links.size() && freeDv > dv; ++k) {
      const int l = phase.links[k];
      freeDv = std::min(freeDv, kFreeStepShare * world.distanceLowerBound(l, posesNow[static_cast<size_t>(l)]) / phase.speed[k]);
    }
    if (freeDv > dv) {
      s = advanced(s, std::min(room, freeDv));
      continue;
    }
    const HandState trial = advanced(s, dv);
    int hit = touching(trial);
    if (hit < 0) {
      s = trial;
      continue;
    }
    // Bisect to the first touch, ending on the free side.
    double lo = 0.0, hi = dv;
    while ((hi - lo) * speed > p.contactTolerance) {
      const double mid = 0.5 * (lo + hi);
      const int h = touching(advanced(s, mid));
      if (h >= 0) {
        hi = mid;
        hit = h;
      } else {
        lo = mid;
      }
    }
    s = advanced(s, lo);
    if (hit == proximalLink && toBreakaway("proximal contact")) continue;
    out.stoppedBy = breakawayPhase ? "proximal contact, distal contact" : "contact";
    return out;
  }
  out.stoppedBy = "step limit";
  return out;
}

// A link touching along a line or a face gives many close points. They are grouped by normal
// (within 25 degrees of the group's nearest point), and each group is kept as at most 4 points
// spread by farthest-point sampling: the corners that span its patch, which is what the grasp
// wrench space needs, at a cost that does not grow with the patch's area.
std::vector<Contact> reduceContacts(std::vector<Contact> cand, const AutoGraspParams& p) {
  std::stable_sort(cand.begin(), cand.end(), [](const Contact& a, const Contact& b) { return a.gap < b.gap; });
  const double cosGroup = std::cos(25.0 * M_PI / 180.0);
  std::vector<std::vector<Contact>> groups;
  for (const Contact& c : cand) {
    bool placed = false;
    for (auto& g : groups)
      if (g.front().normal.dot(c.normal) >= cosGroup) {
        g.push_back(c);
        placed = true;
        break;
      }
    if (!placed) groups.push_back({c});
  }
  std::vector<Contact> out;
  for (const auto& g : groups) {
    std::vector<const Contact*> chosen{&g.front()};
    while (chosen.size() < 4) {
      const Contact* far = nullptr;
      double farDist = p.clusterRadius;
      for (const Contact& c : g) {
        double d = std::numeric_limits<double>::infinity();
        for (const Contact* k : chosen) d = std::min(d, (k->position - c.position).norm());
        if (d > farDist) {
          farDist = d;
          far = &c;
        }
      }
      if (far == nullptr) break;
      chosen.push_back(far);
    }
    for (const Contact* k : chosen) out.push_back(*k);
  }
  return out;
}

}  // namespace

GraspResult autoGrasp(const GraspWorld& world, const HandState& pregrasp, const AutoGraspParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  const HandModel& hand = world.hand();
  hand.validate(pregrasp);
  GraspResult r;
  r.state = pregrasp;
  r.startCollisions = world.collidingLinks(pregrasp);
  const auto startPoses = hand.linkPoses(pregrasp);
  for (const std::string& name : r.startCollisions) {
    const int l = hand.linkIndex(name);
    r.startObstacles.push_back(world.linkBelowTable(l, startPoses[static_cast<size_t>(l)]) ? "table" : "object");
  }
  for (const HandDof& dof : hand.dofs())
    if (dof.closes) r.fingers.push_back(closeDof(world, r.state, dof, params, r.startCollisions));
  r.contacts = findContacts(world, r.state, params, &r.tableContacts);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::vector<Contact> findContacts(const GraspWorld& world, const HandState& state, const AutoGraspParams& params,
                                  std::vector<Contact>* tableContacts) {
  const HandModel& hand = world.hand();
  const auto poses = hand.linkPoses(state);
  std::vector<Contact> contacts;
  for (size_t l = 0; l < poses.size(); ++l) {
    const int link = static_cast<int>(l);
    const auto& smp = world.samples(link);
    std::vector<Contact> cand, table;
    const bool tableOn = world.options().table;
    for (const auto& block : smp.blocks) {
      const Eigen::Vector3d bc = poses[l] * block.centre;
      const bool nearTable = tableOn && bc.z() - block.radius - world.options().tableZ < params.detectDistance;
      if (!nearTable && !world.object().closestPoint(bc, block.radius + params.detectDistance)) continue;
    for (size_t i = block.first; i < block.first + block.count; ++i) {
      const Eigen::Vector3d p = poses[l] * smp.points[i];
      const Eigen::Vector3d hn = poses[l].linear() * smp.normals[i];
      if (world.options().table && p.z() - world.options().tableZ < params.detectDistance) {
        Contact c;
        c.position = Eigen::Vector3d(p.x(), p.y(), world.options().tableZ);
        c.normal = -Eigen::Vector3d::UnitZ();
        c.handPoint = p;
        c.gap = std::max(0.0, p.z() - world.options().tableZ);
        c.table = true;
        table.push_back(c);
      }
      const auto mp = world.object().closestPoint(p, params.detectDistance);
      if (!mp) continue;
      Contact c;
      c.position = mp->point;
      c.handPoint = p;
      c.gap = mp->distance;
      // On a face the closest point lies straight along the face normal from the hand point, and
      // that normal is the contact's. At an edge or vertex the object's normal is not defined and
      // the pressing pad's own normal is used, unless the point faces past the edge.
      const Eigen::Vector3d toObject = mp->point - p;
      const bool onFace = mp->distance <= 1e-6 || std::abs(toObject.dot(mp->faceNormal)) >= 0.999 * mp->distance;
      Eigen::Vector3d n;
      if (onFace && mp->distance > 1e-6) {
        n = toObject / mp->distance;
      } else if (onFace) {
        n = mp->faceNormal.dot(hn) > 0 ? Eigen::Vector3d(mp->faceNormal) : Eigen::Vector3d(-mp->faceNormal);
      } else {
        if (mp->distance > 1e-4 && toObject.dot(hn) < std::cos(M_PI / 3) * mp->distance) continue;
        n = hn;
      }
      c.normal = n;
      cand.push_back(c);
    }
    }
    for (auto* list : {&cand, &table}) {
      for (Contact& k : reduceContacts(*list, params)) {
        k.link = link;
        k.linkName = hand.links()[l].name;
        (list == &cand ? contacts : (tableContacts ? *tableContacts : table)).push_back(k);
      }
    }
  }
  return contacts;
}

double approachToContact(const GraspWorld& world, HandState& state, double maxTravel, double gap, bool* touched) {
  const HandModel& hand = world.hand();
  hand.validate(state);
  const Eigen::Vector3d axis = state.wrist.linear().col(2);
  const HandState start = state;
  auto at = [&](double t) {
    HandState s = start;
    s.wrist.pretranslate(axis * t);
    return s;
  };
  auto touching = [&](double t) {
    const auto poses = hand.linkPoses(at(t));
    for (size_t l = 0; l < poses.size(); ++l)
      if (world.linkTouches(static_cast<int>(l), poses[l])) return true;
    return false;
  };
  if (touched) *touched = false;
  // Far away: jump by a lower bound on the distance less a margin. Near: 1 mm steps checked
  // for collision, then bisection to the first touch, and back off by `gap`.
  double t = 0.0;
  for (int iter = 0; iter < 50 && t < maxTravel; ++iter) {
    const auto poses = hand.linkPoses(at(t));
    double dmin = std::numeric_limits<double>::infinity();
    for (size_t l = 0; l < poses.size(); ++l)
      dmin = std::min(dmin, world.distanceLowerBound(static_cast<int>(l), poses[l]));
    if (dmin < 0.005) break;
    t = std::min(maxTravel, t + dmin - 0.003);
  }
  if (touching(t)) {  // started in contact
    if (touched) *touched = true;
    state = at(t);
    return t;
  }
  while (t < maxTravel) {
    const double next = std::min(maxTravel, t + 1e-3);
    if (!touching(next)) {
      t = next;
      continue;
    }
    double lo = t, hi = next;
    while (hi - lo > 1e-5) {
      const double mid = 0.5 * (lo + hi);
      (touching(mid) ? hi : lo) = mid;
    }
    t = std::max(t, lo - std::max(0.0, gap - (hi - lo)));
    t = std::max(0.0, std::min(t, lo));
    if (touched) *touched = true;
    break;
  }
  state = at(t);
  return t;
}

}  // namespace semgrasp
