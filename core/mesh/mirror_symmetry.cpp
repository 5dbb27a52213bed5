#include "core/mesh/mirror_symmetry.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/mesh/internal/triangle_samples.h"

namespace semgrasp {

namespace {

constexpr int kCells = 48;

struct Grid {
  int nu = 1, nv = 1;
  std::vector<char> on;
  bool at(int u, int v) const { return u >= 0 && v >= 0 && u < nu && v < nv && on[static_cast<size_t>(v) * nu + u] != 0; }
  bool near(int u, int v) const { return at(u, v) || at(u - 1, v) || at(u + 1, v) || at(u, v - 1) || at(u, v + 1); }
};

}  // namespace

double mirrorAgreement(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, int axis) {
  std::vector<Eigen::Vector2d> pts(mesh.vertices.size());  // (along axis, z)
  Eigen::AlignedBox2d box;
  for (size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d p = frame * mesh.vertices[i];
    pts[i] = {p[axis], p.z()};
    box.extend(pts[i]);
  }
  if (box.isEmpty()) return 0.0;
  const double cell = std::max(box.sizes().maxCoeff(), 1e-9) / kCells;
  Grid g;
  g.nu = std::max(1, static_cast<int>(std::ceil(box.sizes().x() / cell)));
  g.nv = std::max(1, static_cast<int>(std::ceil(box.sizes().y() / cell)));
  g.on.assign(static_cast<size_t>(g.nu) * g.nv, 0);
  auto mark = [&](const Eigen::Vector2d& p) {
    const int u = std::clamp(static_cast<int>((p.x() - box.min().x()) / cell), 0, g.nu - 1);
    const int v = std::clamp(static_cast<int>((p.y() - box.min().y()) / cell), 0, g.nv - 1);
    g.on[static_cast<size_t>(v) * g.nu + u] = 1;
  };
  // Each projected triangle is sampled at under half a cell, so its whole shadow is marked.
  for (const Eigen::Vector3i& t : mesh.triangles) {
    forEachTriangleSample(pts[t[0]], pts[t[1]], pts[t[2]], cell, mark);
  }
  long on = 0, agree = 0;
  for (int v = 0; v < g.nv; ++v)
    for (int u = 0; u < g.nu; ++u) {
      if (!g.at(u, v)) continue;
      ++on;
      agree += g.near(g.nu - 1 - u, v) ? 1 : 0;
    }
  return on > 0 ? static_cast<double>(agree) / static_cast<double>(on) : 0.0;
}

}  // namespace semgrasp
