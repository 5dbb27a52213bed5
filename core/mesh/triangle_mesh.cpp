#include "core/mesh/triangle_mesh.h"

#include <cmath>

#include "core/common/checksum.h"
#include "core/common/error.h"

namespace semgrasp {

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices) box.extend(v);
  return box;
}

double TriangleMesh::surfaceArea() const {
  double a = 0;
  for (const auto& t : triangles) {
    a += 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
  }
  return a;
}

std::string TriangleMesh::contentHash() const {
  Fnv1a64 h;
  for (const auto& v : vertices) {
    // Quantise to 0.1 µm so that a re-save with float rounding keeps the same identity.
    for (int i = 0; i < 3; ++i) {
      const auto q = static_cast<long long>(std::llround(v[i] * 1e7));
      h.add(&q, sizeof q);
    }
  }
  for (const auto& t : triangles) h.add(t.data(), sizeof(int) * 3);
  return h.hex();
}

void TriangleMesh::transform(const Eigen::Isometry3d& pose) {
  for (auto& v : vertices) v = pose * v;
}

void TriangleMesh::scale(double factor) {
  for (auto& v : vertices) v *= factor;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const int base = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.emplace_back(t.array() + base);
}

void validateMesh(TriangleMesh& mesh, const std::string& label) {
  constexpr double kMaxExtent = 5.0;     // metres: no graspable object is larger
  constexpr double kMinExtent = 1e-3;    // metres: smaller is a unit mistake or a point
  constexpr size_t kMaxTriangles = 20'000'000;
  if (mesh.vertices.empty() || mesh.triangles.empty()) throw FileError(label, "mesh is empty (no triangles)");
  if (mesh.triangles.size() > kMaxTriangles) {
    throw FileError(label, "mesh has " + std::to_string(mesh.triangles.size()) +
                               " triangles, more than the limit of " + std::to_string(kMaxTriangles));
  }
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite()) {
      throw FileError(label, "vertex " + std::to_string(i) + " is not finite (NaN or infinity)");
    }
  }
  const int nv = static_cast<int>(mesh.vertices.size());
  std::vector<Eigen::Vector3i> kept;
  kept.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    if ((t.array() < 0).any() || (t.array() >= nv).any()) throw FileError(label, "triangle index out of range");
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    if (n.norm() > 1e-18) kept.push_back(t);
  }
  if (kept.empty()) throw FileError(label, "mesh is degenerate: every triangle has zero area");
  mesh.triangles.swap(kept);
  // Drop vertices no triangle uses, so bounds describe the surface only.
  std::vector<int> remap(mesh.vertices.size(), -1);
  std::vector<Eigen::Vector3d> used;
  for (auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      int& r = remap[t[k]];
      if (r < 0) {
        r = static_cast<int>(used.size());
        used.push_back(mesh.vertices[t[k]]);
      }
      t[k] = r;
    }
  }
  mesh.vertices.swap(used);
  const Eigen::Vector3d ext = mesh.bounds().sizes();
  if (ext.maxCoeff() > kMaxExtent) {
    throw FileError(label, "mesh is implausibly large (" + std::to_string(ext.maxCoeff()) +
                               " m across); are its units millimetres? set \"scale\" in object.json");
  }
  if (ext.maxCoeff() < kMinExtent) {
    throw FileError(label, "mesh is degenerate: smaller than 1 mm across (" + std::to_string(ext.maxCoeff()) + " m)");
  }
}

TriangleMesh yawedMesh(const TriangleMesh& mesh, double yawDeg) {
  TriangleMesh m = mesh;
  if (yawDeg != 0.0) {
    Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
    r.linear() = Eigen::AngleAxisd(yawDeg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    m.transform(r);
  }
  return m;
}

}  // namespace semgrasp
