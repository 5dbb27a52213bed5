// The opening rule of the part prior (hollow_opening.h).
#include "core/planning/hollow_opening.h"

#include <algorithm>
#include <vector>

#include "core/geometry/mesh_query.h"

namespace semgrasp::planner {

namespace {

constexpr int kCells = 48;            // the grid of downward rays over the footprint, per axis
constexpr double kTopShare = 0.05;    // a box within this share of the height of the top reaches it
constexpr double kRimM = 0.003;       // see measureHollowOpening

// The first hit's height of a downward ray at (x, y) of the parts frame, or none (it misses).
std::optional<double> firstHit(const MeshQuery& q, const Eigen::Isometry3d& frame, double x, double y, double top) {
  const Eigen::Vector3d from = frame * Eigen::Vector3d(x, y, top + 0.01);
  const Eigen::Vector3d down = frame.linear() * -Eigen::Vector3d::UnitZ();
  const auto h = q.intersect(from, down, 0.0, top + 1.0);
  if (!h) return std::nullopt;
  return top + 0.01 - h->t;
}

}  // namespace

bool isHollowOpening(const TriangleMesh& source, const Eigen::AlignedBox3d& part) {
  const Eigen::AlignedBox3d b = source.bounds();
  if (part.max().z() < b.max().z() - kTopShare * b.sizes().z()) return false;
  const MeshQuery q(source);
  const auto z = firstHit(q, Eigen::Isometry3d::Identity(), part.center().x(), part.center().y(), b.max().z());
  return z && *z < part.min().z();
}

std::optional<Eigen::AlignedBox3d> measureHollowOpening(const TriangleMesh& target, const Eigen::Isometry3d& frame,
                                                        const Eigen::AlignedBox3d& mapped) {
  const MeshQuery q(target);
  Eigen::AlignedBox3d box;  // the target's bounds in the parts frame
  const Eigen::Isometry3d back = frame.inverse();
  for (const auto& v : target.vertices) box.extend(back * v);
  // Hollow: the first hit lies more than kRimM below the top. A rim's top surface is above that;
  // a flaring wall's inside, seen from above, falls away below it within a millimetre or two.
  const double top = box.max().z(), bottom = top - kRimM;
  const Eigen::Vector2d lo = box.min().head<2>(), step = box.sizes().head<2>() / kCells;
  // Hollow cells: a ray that hits below `bottom` (rays that miss are outside).
  std::vector<char> hollow(kCells * kCells, 0);
  for (int i = 0; i < kCells; ++i)
    for (int j = 0; j < kCells; ++j) {
      const auto z = firstHit(q, frame, lo.x() + (i + 0.5) * step.x(), lo.y() + (j + 0.5) * step.y(), top);
      hollow[i * kCells + j] = z && *z < bottom;
    }
  // The connected hollow region holding the mapped centre (or the hollow cell nearest it).
  const int ci = std::clamp(static_cast<int>((mapped.center().x() - lo.x()) / step.x()), 0, kCells - 1);
  const int cj = std::clamp(static_cast<int>((mapped.center().y() - lo.y()) / step.y()), 0, kCells - 1);
  int seed = -1;
  double best = 1e300;
  for (int k = 0; k < kCells * kCells; ++k) {
    if (!hollow[k]) continue;
    const double d = std::hypot(k / kCells - ci, k % kCells - cj);
    if (d < best) {
      best = d;
      seed = k;
    }
  }
  if (seed < 0 || best > 0.25 * kCells) return std::nullopt;
  std::vector<char> seen(hollow.size(), 0);
  std::vector<int> stack{seed};
  seen[seed] = 1;
  int imin = kCells, imax = -1, jmin = kCells, jmax = -1;
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    const int i = k / kCells, j = k % kCells;
    imin = std::min(imin, i);
    imax = std::max(imax, i);
    jmin = std::min(jmin, j);
    jmax = std::max(jmax, j);
    for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
      const int ni = i + di, nj = j + dj;
      if (ni < 0 || nj < 0 || ni >= kCells || nj >= kCells) continue;
      const int n = ni * kCells + nj;
      if (hollow[n] && !seen[n]) {
        seen[n] = 1;
        stack.push_back(n);
      }
    }
  }
  // One cell wider on every side: a hollow cell's centre is inside, its neighbour's may be the rim.
  Eigen::AlignedBox3d out = mapped;
  out.min().x() = lo.x() + (imin - 1) * step.x();
  out.max().x() = lo.x() + (imax + 2) * step.x();
  out.min().y() = lo.y() + (jmin - 1) * step.y();
  out.max().y() = lo.y() + (jmax + 2) * step.y();
  return out;
}

}  // namespace semgrasp::planner
