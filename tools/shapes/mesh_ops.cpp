#include "tools/shapes/mesh_ops.h"

#include <array>
#include <map>
#include <utility>

namespace semgrasp::shapes {

void weldVertices(TriangleMesh& mesh) {
  std::map<std::array<double, 3>, int> index;
  std::vector<int> remap(mesh.vertices.size());
  std::vector<Eigen::Vector3d> kept;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    // +0.0 so that -0.0 and 0.0 (both produced by sin/cos at the seams) weld together.
    const std::array<double, 3> key{v.x() + 0.0, v.y() + 0.0, v.z() + 0.0};
    const auto [it, inserted] = index.emplace(key, static_cast<int>(kept.size()));
    if (inserted) kept.push_back(v);
    remap[i] = it->second;
  }
  std::vector<Eigen::Vector3i> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3i r(remap[t[0]], remap[t[1]], remap[t[2]]);
    if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2]) tris.push_back(r);
  }
  mesh.vertices.swap(kept);
  mesh.triangles.swap(tris);
}

double signedVolume(const TriangleMesh& mesh) {
  double v6 = 0;
  for (const auto& t : mesh.triangles) {
    v6 += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return v6 / 6.0;
}

size_t unmatchedEdgeCount(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  size_t unmatched = 0;
  for (const auto& [edge, count] : directed) {
    const auto opposite = directed.find({edge.second, edge.first});
    if (count != 1 || opposite == directed.end() || opposite->second != 1) ++unmatched;
  }
  return unmatched;
}

TriangleMesh transformed(TriangleMesh mesh, const Eigen::Isometry3d& pose) {
  mesh.transform(pose);
  return mesh;
}

Eigen::Isometry3d translation(const Eigen::Vector3d& t) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = t;
  return p;
}

Eigen::Isometry3d rotation(const Eigen::Vector3d& axis, double angleRad) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = Eigen::AngleAxisd(angleRad, axis.normalized()).toRotationMatrix();
  return p;
}

}  // namespace semgrasp::shapes
