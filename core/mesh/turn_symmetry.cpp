#include "core/mesh/turn_symmetry.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/common/error.h"
#include "core/mesh/internal/triangle_samples.h"

namespace semgrasp {

namespace {

constexpr int kCells = 48;
// A turned cell agrees when surface lies within this many cells: a face at a slant to the grid is
// rasterised a cell or two apart after a turn, while a mug's handle turns into open air.
constexpr int kReach = 2;
constexpr double kPi = 3.14159265358979323846;

struct Grid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // of the surface cells: every symmetry's axis passes through it
  double cell = 1.0;
  Eigen::Vector3i n = Eigen::Vector3i::Ones();
  std::vector<char> on;
  size_t index(const Eigen::Vector3i& c) const {
    return (static_cast<size_t>(c.z()) * static_cast<size_t>(n.y()) + static_cast<size_t>(c.y())) * static_cast<size_t>(n.x()) +
           static_cast<size_t>(c.x());
  }
  bool inside(const Eigen::Vector3i& c) const { return (c.array() >= 0).all() && (c.array() < n.array()).all(); }
  bool at(const Eigen::Vector3i& c) const { return inside(c) && on[index(c)] != 0; }
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    return ((p - origin) / cell).array().floor().cast<int>().matrix();
  }
  Eigen::Vector3d centre(const Eigen::Vector3i& c) const { return origin + (c.cast<double>().array() + 0.5).matrix() * cell; }
  bool near(const Eigen::Vector3i& c) const {
    for (int dz = -kReach; dz <= kReach; ++dz)
      for (int dy = -kReach; dy <= kReach; ++dy)
        for (int dx = -kReach; dx <= kReach; ++dx)
          if (at(c + Eigen::Vector3i(dx, dy, dz))) return true;
    return false;
  }
};

// The axis passes through the surface's centroid (the mean of its cells), which every turn that
// maps the surface onto itself leaves in place; the box's centre would miss a three-fold axis.
Eigen::Vector3d surfaceCentroid(const Grid& g) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  long on = 0;
  for (int z = 0; z < g.n.z(); ++z)
    for (int y = 0; y < g.n.y(); ++y)
      for (int x = 0; x < g.n.x(); ++x)
        if (g.at({x, y, z})) {
          sum += g.centre({x, y, z});
          ++on;
        }
  return on > 0 ? Eigen::Vector3d(sum / static_cast<double>(on)) : g.origin;
}

Grid surfaceGrid(const TriangleMesh& mesh, const Eigen::Isometry3d& frame) {
  std::vector<Eigen::Vector3d> pts(mesh.vertices.size());
  Eigen::AlignedBox3d box;
  for (size_t i = 0; i < pts.size(); ++i) box.extend(pts[i] = frame * mesh.vertices[i]);
  Grid g;
  if (box.isEmpty()) return g;
  g.cell = std::max(box.sizes().maxCoeff(), 1e-9) / kCells;
  for (int a = 0; a < 3; ++a) g.n[a] = std::max(1, static_cast<int>(std::ceil(box.sizes()[a] / g.cell)));
  g.origin = box.center() - 0.5 * g.cell * g.n.cast<double>();
  g.on.assign(static_cast<size_t>(g.n.x()) * g.n.y() * g.n.z(), 0);
  auto mark = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3i c = g.cellOf(p).cwiseMax(0).cwiseMin(g.n - Eigen::Vector3i::Ones());
    g.on[g.index(c)] = 1;
  };
  for (const Eigen::Vector3i& t : mesh.triangles) forEachTriangleSample(pts[t[0]], pts[t[1]], pts[t[2]], g.cell, mark);
  g.centroid = surfaceCentroid(g);
  return g;
}

double agreement(const Grid& g, double angleRad) {
  const Eigen::Vector3d& axis = g.centroid;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(angleRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  long on = 0, agree = 0;
  for (int z = 0; z < g.n.z(); ++z)
    for (int y = 0; y < g.n.y(); ++y)
      for (int x = 0; x < g.n.x(); ++x) {
        const Eigen::Vector3i c(x, y, z);
        if (!g.at(c)) continue;
        ++on;
        const Eigen::Vector3d p = g.centre(c) - axis;
        agree += g.near(g.cellOf(axis + turn * p)) ? 1 : 0;
      }
  return on > 0 ? static_cast<double>(agree) / static_cast<double>(on) : 0.0;
}

}  // namespace

double turnAgreement(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, double angleRad) {
  if (!std::isfinite(angleRad)) throw InvalidArgument("turn symmetry: the angle must be finite");
  return agreement(surfaceGrid(mesh, frame), angleRad);
}

int turnSymmetryOrder(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, int maxOrder) {
  if (maxOrder < 1) throw InvalidArgument("turn symmetry: the largest order must be at least 1");
  const Grid g = surfaceGrid(mesh, frame);
  for (int n = maxOrder; n >= 2; --n) {
    if (agreement(g, 2.0 * kPi / n) < kTurnSymmetric) continue;
    if (n == maxOrder && maxOrder > 1) {
      bool any = true;
      for (const double deg : {37.0, 83.0, 151.0}) any = any && agreement(g, deg * kPi / 180.0) >= kTurnSymmetric;
      if (any) return kAnyTurnOrder;
    }
    return n;
  }
  return 1;
}

}  // namespace semgrasp
