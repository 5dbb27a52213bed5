// Tessellating a scene (scene_geometry.h): meshes with crease-aware normals, spheres, cylinders
// for segments, the ground grid, and the back-to-front order of translucent triangles.
#include "core/render/scene_geometry.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

#include "core/common/error.h"

namespace semgrasp::render {
namespace {

constexpr double kCreaseCos = 0.766;  // cos 40 deg: sharper edges keep flat normals
constexpr int kSphereSegments = 32, kSphereRings = 16, kCylinderSegments = 16;

Vertex vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const Eigen::Vector3f& c,
              float alpha) {
  return {{static_cast<GLfloat>(p.x()), static_cast<GLfloat>(p.y()), static_cast<GLfloat>(p.z())},
          {static_cast<GLfloat>(n.x()), static_cast<GLfloat>(n.y()), static_cast<GLfloat>(n.z())},
          {c.x(), c.y(), c.z(), alpha}};
}

// A triangle with per-corner normals, wound counter-clockwise about them: two-sided lighting
// picks the normal's sign from the winding, so generated geometry must agree with its normals.
void triangle(std::vector<Vertex>& out, const Eigen::Vector3d* p, const Eigen::Vector3d* n,
              const Eigen::Vector3f& c, float alpha = 1.0f) {
  const bool flip = (p[1] - p[0]).cross(p[2] - p[0]).dot(n[0] + n[1] + n[2]) < 0;
  for (const int k : {0, flip ? 2 : 1, flip ? 1 : 2}) out.push_back(vertex(p[k], n[k], c, alpha));
}

void addMesh(Geometry& g, const SceneMesh& m, const Eigen::Isometry3d& camFromWorld) {
  if (m.mesh == nullptr) throw InvalidArgument("scene mesh is null");
  const TriangleMesh& mesh = *m.mesh;
  if (!m.triangleColours.empty() && m.triangleColours.size() != mesh.triangles.size()) {
    throw InvalidArgument("scene mesh has " + std::to_string(m.triangleColours.size()) +
                          " triangle colours for " + std::to_string(mesh.triangles.size()) +
                          " triangles");
  }
  const Eigen::Isometry3d camFromMesh = camFromWorld * m.pose;
  std::vector<Eigen::Vector3d> p(mesh.vertices.size());
  for (size_t i = 0; i < p.size(); ++i) p[i] = camFromMesh * mesh.vertices[i];
  const size_t nt = mesh.triangles.size();
  std::vector<Eigen::Vector3d> area(nt);  // face normal times twice the area
  std::vector<Eigen::Vector3d> unit(nt);
  // Faces around each vertex, as offsets into one array (compressed rows).
  std::vector<size_t> start(p.size() + 1, 0), faces(nt * 3);
  for (size_t f = 0; f < nt; ++f) {
    const Eigen::Vector3i& t = mesh.triangles[f];
    if (t.minCoeff() < 0 || static_cast<size_t>(t.maxCoeff()) >= p.size()) {
      throw InvalidArgument("scene mesh triangle " + std::to_string(f) + " has a bad vertex index");
    }
    area[f] = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
    unit[f] = area[f].normalized();  // zero for a degenerate face
    for (int k = 0; k < 3; ++k) ++start[t[k] + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<size_t> fill(start.begin(), start.end() - 1);
  for (size_t f = 0; f < nt; ++f) {
    for (int k = 0; k < 3; ++k) faces[fill[mesh.triangles[f][k]]++] = f;
  }
  const float alpha = std::clamp(m.opacity, 0.0f, 1.0f);
  std::vector<Vertex>& out = alpha < 1.0f ? g.translucent : g.lit;
  for (size_t f = 0; f < nt; ++f) {
    if (area[f].squaredNorm() == 0.0) continue;  // draws nothing, has no normal
    const Eigen::Vector3i& t = mesh.triangles[f];
    const Eigen::Vector3f& c = m.triangleColours.empty() ? m.colour : m.triangleColours[f];
    for (int k = 0; k < 3; ++k) {
      // Smooth over the faces around the corner that meet this one at a shallow angle.
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for (size_t j = start[t[k]]; j < start[t[k] + 1]; ++j) {
        if (unit[faces[j]].dot(unit[f]) > kCreaseCos) n += area[faces[j]];
      }
      out.push_back(vertex(p[t[k]], n.normalized(), c, alpha));
    }
  }
}

// Two unit vectors completing `axis` (unit) to an orthonormal basis.
std::pair<Eigen::Vector3d, Eigen::Vector3d> perpendiculars(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d e1 = axis.unitOrthogonal();
  return {e1, axis.cross(e1)};
}

void addSphere(Geometry& g, const SceneSphere& s, const Eigen::Isometry3d& camFromWorld) {
  const Eigen::Vector3d c = camFromWorld * s.centre;
  const auto dir = [](int i, int j) {  // i: ring from the south pole, j: segment
    const double th = M_PI * i / kSphereRings, ph = 2.0 * M_PI * j / kSphereSegments;
    return Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), -std::cos(th));
  };
  for (int i = 0; i < kSphereRings; ++i) {
    for (int j = 0; j < kSphereSegments; ++j) {
      const Eigen::Vector3d n[4] = {dir(i, j), dir(i, j + 1), dir(i + 1, j + 1), dir(i + 1, j)};
      Eigen::Vector3d p[4];
      for (int k = 0; k < 4; ++k) p[k] = c + s.radius * n[k];
      // At the poles one triangle of the quad is degenerate; skip it.
      if (i > 0) triangle(g.lit, p, n, s.colour);
      if (i + 1 < kSphereRings) {
        const Eigen::Vector3d q[3] = {p[0], p[2], p[3]}, m[3] = {n[0], n[2], n[3]};
        triangle(g.lit, q, m, s.colour);
      }
    }
  }
}

void addSegment(Geometry& g, const SceneSegment& s, const Eigen::Isometry3d& camFromWorld) {
  const Eigen::Vector3d a = camFromWorld * s.a, b = camFromWorld * s.b;
  const double length = (b - a).norm();
  if (s.radius <= 0.0 || length == 0.0) {
    const Eigen::Vector3d none = Eigen::Vector3d::Zero();  // unlit
    g.lines.push_back(vertex(a, none, s.colour, 1.0f));
    g.lines.push_back(vertex(b, none, s.colour, 1.0f));
    return;
  }
  const Eigen::Vector3d axis = (b - a) / length;
  const auto [e1, e2] = perpendiculars(axis);
  for (int j = 0; j < kCylinderSegments; ++j) {
    const double t0 = 2.0 * M_PI * j / kCylinderSegments,
                 t1 = 2.0 * M_PI * (j + 1) / kCylinderSegments;
    const Eigen::Vector3d n0 = std::cos(t0) * e1 + std::sin(t0) * e2;
    const Eigen::Vector3d n1 = std::cos(t1) * e1 + std::sin(t1) * e2;
    const Eigen::Vector3d a0 = a + s.radius * n0, a1 = a + s.radius * n1;
    const Eigen::Vector3d b0 = b + s.radius * n0, b1 = b + s.radius * n1;
    const Eigen::Vector3d side1[3] = {a0, a1, b1}, side2[3] = {a0, b1, b0};
    const Eigen::Vector3d ns1[3] = {n0, n1, n1}, ns2[3] = {n0, n1, n0};
    triangle(g.lit, side1, ns1, s.colour);
    triangle(g.lit, side2, ns2, s.colour);
    const Eigen::Vector3d capA[3] = {a, a1, a0}, capB[3] = {b, b0, b1};
    const Eigen::Vector3d nA[3] = {-axis, -axis, -axis}, nB[3] = {axis, axis, axis};
    triangle(g.lit, capA, nA, s.colour);
    triangle(g.lit, capB, nB, s.colour);
  }
}

// The table plane z = 0 around the scene's footprint, with grid lines at a round spacing.
void addGround(Geometry& g, const Scene& scene, const Eigen::Isometry3d& camFromWorld) {
  const Eigen::AlignedBox3d box = sceneBounds(scene);
  if (box.isEmpty()) return;
  const double reach = 1.5 * std::max(0.5 * box.diagonal().norm(), 1e-4);
  // Largest 1, 2 or 5 x 10^k at most reach / 4: four to ten lines each side of the centre.
  const double decade = std::pow(10.0, std::floor(std::log10(reach / 4.0)));
  double step = decade;
  for (const double f : {2.0, 5.0}) {
    if (f * decade <= reach / 4.0) step = f * decade;
  }
  const int n = static_cast<int>(std::ceil(reach / step));
  const double cx = std::round(box.center().x() / step) * step;
  const double cy = std::round(box.center().y() / step) * step;
  const double lo = -n * step, hi = n * step;
  const auto at = [&](double x, double y) {
    return camFromWorld * Eigen::Vector3d(cx + x, cy + y, 0);
  };
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  const Eigen::Vector3f plane = 0.85f * scene.background, line = 0.55f * scene.background;
  for (const Eigen::Vector3d& q :
       {at(lo, lo), at(hi, lo), at(hi, hi), at(lo, lo), at(hi, hi), at(lo, hi)}) {
    g.flat.push_back(vertex(q, none, plane, 1.0f));
  }
  for (int i = -n; i <= n; ++i) {
    for (const Eigen::Vector3d& q :
         {at(i * step, lo), at(i * step, hi), at(lo, i * step), at(hi, i * step)}) {
      g.gridLines.push_back(vertex(q, none, line, 1.0f));
    }
  }
}

// Back to front by centroid depth, so overlapping translucent layers blend in a stable order.
void sortBackToFront(std::vector<Vertex>& tris) {
  const size_t count = tris.size() / 3;
  std::vector<size_t> order(count);
  std::iota(order.begin(), order.end(), size_t{0});
  std::vector<float> depth(count);
  for (size_t i = 0; i < count; ++i) {
    depth[i] = tris[3 * i].p[2] + tris[3 * i + 1].p[2] + tris[3 * i + 2].p[2];
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return depth[a] > depth[b]; });
  std::vector<Vertex> sorted;
  sorted.reserve(tris.size());
  for (const size_t i : order) {
    sorted.insert(sorted.end(), tris.begin() + 3 * i, tris.begin() + 3 * i + 3);
  }
  tris.swap(sorted);
}

}  // namespace

Geometry tessellateScene(const Scene& scene, const Eigen::Isometry3d& camFromWorld) {
  Geometry g;
  for (const SceneMesh& m : scene.meshes) addMesh(g, m, camFromWorld);
  for (const SceneSphere& s : scene.spheres) addSphere(g, s, camFromWorld);
  for (const SceneSegment& s : scene.segments) addSegment(g, s, camFromWorld);
  if (scene.drawGroundGrid) addGround(g, scene, camFromWorld);
  sortBackToFront(g.translucent);
  return g;
}

}  // namespace semgrasp::render
