#include "core/mesh/surface_extent.h"

#include <algorithm>
#include <vector>

#include "core/mesh/internal/polygon_clip.h"

namespace semgrasp {

namespace {

// The bounding box of the surface clipped to `box` on every axis but `skip` (-1: none).
std::optional<Eigen::AlignedBox3d> clippedBounds(const TriangleMesh& mesh, const Eigen::Isometry3d& frame,
                                                 const Eigen::AlignedBox3d& box, int skip) {
  std::vector<Eigen::Vector3d> v(mesh.vertices.size());
  for (size_t i = 0; i < v.size(); ++i) v[i] = frame * mesh.vertices[i];
  Eigen::AlignedBox3d out;
  std::vector<Eigen::Vector3d> poly;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    poly = {v[t[0]], v[t[1]], v[t[2]]};
    for (int a = 0; a < 3 && !poly.empty(); ++a) {
      if (a == skip) continue;
      clipPolygon(poly, a, box.min()[a], 1.0);
      if (!poly.empty()) clipPolygon(poly, a, box.max()[a], -1.0);
    }
    for (const Eigen::Vector3d& p : poly) out.extend(p);
  }
  if (out.isEmpty()) return std::nullopt;
  return out;
}

}  // namespace

std::optional<Extent> surfaceExtent(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, const Eigen::AlignedBox3d& slab,
                                    int axis) {
  const auto b = clippedBounds(mesh, frame, slab, axis);
  if (!b) return std::nullopt;
  return Extent{b->min()[axis], b->max()[axis]};
}

std::optional<Eigen::AlignedBox3d> surfaceBox(const TriangleMesh& mesh, const Eigen::Isometry3d& frame,
                                              const Eigen::AlignedBox3d& box) {
  return clippedBounds(mesh, frame, box, -1);
}

}  // namespace semgrasp
