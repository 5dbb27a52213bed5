// Contact detection (auto_grasp.h findContacts): every link sample near the object or the table
// becomes a candidate contact, and each link's candidates are reduced to the few that span them.
#include "core/contact/auto_grasp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace semgrasp {

namespace {

// A link touching along a line or a face gives many close points. They are grouped by normal
// (within 25 degrees of the group's nearest point), and each group is kept as at most 4 points
// spread by farthest-point sampling: the corners that span its patch, which is what the grasp
// wrench space needs, at a cost that does not grow with the patch's area.
std::vector<Contact> reduceContacts(const std::vector<Contact>& cand, const AutoGraspParams& p) {
  // Indices are sorted, not the contacts themselves: a Contact is large, and a face touch gives hundreds.
  std::vector<size_t> order(cand.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return cand[a].gap < cand[b].gap; });
  const double cosGroup = std::cos(25.0 * M_PI / 180.0);
  std::vector<std::vector<size_t>> groups;
  for (size_t i : order) {
    bool placed = false;
    for (auto& g : groups)
      if (cand[g.front()].normal.dot(cand[i].normal) >= cosGroup) {
        g.push_back(i);
        placed = true;
        break;
      }
    if (!placed) groups.push_back({i});
  }
  std::vector<Contact> out;
  for (const auto& g : groups) {
    std::vector<size_t> chosen{g.front()};
    while (chosen.size() < 4) {
      size_t far = cand.size();
      double farDist = p.clusterRadius;
      for (size_t c : g) {
        double d = std::numeric_limits<double>::infinity();
        for (size_t k : chosen) d = std::min(d, (cand[k].position - cand[c].position).norm());
        if (d > farDist) {
          farDist = d;
          far = c;
        }
      }
      if (far == cand.size()) break;
      chosen.push_back(far);
    }
    for (size_t k : chosen) out.push_back(cand[k]);
  }
  return out;
}

}  // namespace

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

}  // namespace semgrasp
