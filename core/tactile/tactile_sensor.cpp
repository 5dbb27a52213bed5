#include "core/tactile/tactile_sensor.h"

#include <numeric>

#include "core/common/error.h"

namespace semgrasp {

namespace {
constexpr double kBehind = 1e-3;  // rays start this far inside the link, to see slight overlaps
}

std::vector<double> readTactile(const GraspWorld& world, const HandState& state) {
  const HandModel& hand = world.hand();
  const TactileModel& m = hand.tactileModel();
  const auto poses = hand.linkPoses(state);
  std::vector<double> out(hand.tactileCells().size(), 0.0);
  const int s = m.samplesPerSide;
  for (size_t c = 0; c < out.size(); ++c) {
    const TactileCell& cell = hand.tactileCells()[c];
    const Eigen::Isometry3d& pose = poses[static_cast<size_t>(cell.link)];
    const Eigen::Vector3d n = pose.linear() * cell.normal;
    const Eigen::Vector3d u = pose.linear() * cell.uAxis;
    const Eigen::Vector3d v = n.cross(u);
    const Eigen::Vector3d centre = pose * cell.centre;
    const double patch = cell.width * cell.height / (s * s);
    double force = 0.0;
    for (int i = 0; i < s; ++i)
      for (int k = 0; k < s; ++k) {
        const double a = ((i + 0.5) / s - 0.5) * cell.width, b = ((k + 0.5) / s - 0.5) * cell.height;
        const Eigen::Vector3d q = centre + a * u + b * v - kBehind * n;
        double t = kBehind + m.thicknessM;
        if (const auto hit = world.object().intersect(q, n, 0.0, t)) t = hit->t;
        if (world.options().table && n.z() < 0) {
          const double tt = (world.options().tableZ - q.z()) / n.z();
          if (tt >= 0.0 && tt < t) t = tt;
        }
        const double delta = m.thicknessM - (t - kBehind);
        if (delta > 0.0) force += m.stiffnessNPerM3 * delta * patch;
      }
    out[c] = force;
  }
  return out;
}

std::vector<TactileContact> tactileContacts(const HandModel& hand, const HandState& state,
                                            const std::vector<double>& readings) {
  if (readings.size() != hand.tactileCells().size())
    throw InvalidArgument("expected " + std::to_string(hand.tactileCells().size()) + " tactile readings, got " +
                          std::to_string(readings.size()));
  const auto poses = hand.linkPoses(state);
  const Eigen::Isometry3d handFromObject = poses.front().inverse();
  std::vector<TactileContact> out;
  for (size_t p = 0; p < hand.tactilePads().size(); ++p) {
    const TactilePad& pad = hand.tactilePads()[p];
    // Union-find over the pad's active cells: neighbours within neighbourDistance join one patch.
    std::vector<int> parent(static_cast<size_t>(pad.cellCount));
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
      while (parent[static_cast<size_t>(x)] != x) x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
      return x;
    };
    auto active = [&](int i) { return readings[static_cast<size_t>(pad.firstCell + i)] > 0.0; };
    const auto& cells = hand.tactileCells();
    for (int i = 0; i < pad.cellCount; ++i)
      for (int k = i + 1; k < pad.cellCount; ++k)
        if (active(i) && active(k) &&
            (cells[static_cast<size_t>(pad.firstCell + i)].centre - cells[static_cast<size_t>(pad.firstCell + k)].centre)
                    .norm() < pad.neighbourDistance)
          parent[static_cast<size_t>(find(k))] = find(i);
    for (int root = 0; root < pad.cellCount; ++root) {
      if (!active(root) || find(root) != root) continue;
      TactileContact tc;
      tc.pad = static_cast<int>(p);
      tc.padName = pad.name;
      Eigen::Vector3d pos = Eigen::Vector3d::Zero(), nrm = Eigen::Vector3d::Zero();
      for (int i = 0; i < pad.cellCount; ++i) {
        if (!active(i) || find(i) != root) continue;
        const TactileCell& c = cells[static_cast<size_t>(pad.firstCell + i)];
        const double f = readings[static_cast<size_t>(pad.firstCell + i)];
        const Eigen::Isometry3d handFromLink = handFromObject * poses[static_cast<size_t>(c.link)];
        pos += f * (handFromLink * c.centre);
        nrm += f * (handFromLink.linear() * c.normal);
        tc.force += f;
        ++tc.cells;
      }
      tc.position = pos / tc.force;
      tc.normal = nrm.normalized();
      out.push_back(tc);
    }
  }
  return out;
}

}  // namespace semgrasp
