#include "tools/shapes/primitives.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "tools/shapes/mesh_ops.h"

namespace semgrasp::shapes {

TriangleMesh lathe(const std::vector<Eigen::Vector2d>& profile, int segments) {
  assert(profile.size() >= 2 && segments >= 3);
  TriangleMesh m;
  const int n = static_cast<int>(profile.size());
  // ring[i]: index of the first vertex of profile point i (a pole has a single vertex).
  std::vector<int> ring(profile.size());
  std::vector<bool> pole(profile.size());
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = profile[static_cast<size_t>(i)];
    pole[static_cast<size_t>(i)] = p.x() <= 0.0;
    assert(!pole[static_cast<size_t>(i)] || i == 0 || i == n - 1);
    ring[static_cast<size_t>(i)] = static_cast<int>(m.vertices.size());
    if (pole[static_cast<size_t>(i)]) {
      m.vertices.emplace_back(0.0, 0.0, p.y());
      continue;
    }
    for (int j = 0; j < segments; ++j) {
      const double a = 2.0 * M_PI * j / segments;
      m.vertices.emplace_back(p.x() * std::cos(a), p.x() * std::sin(a), p.y());
    }
  }
  auto at = [&](int i, int j) {
    const auto s = static_cast<size_t>(i);
    return pole[s] ? ring[s] : ring[s] + (j % segments);
  };
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j < segments; ++j) {
      // Quad a b c d: a, b on point i (angles j, j+1), c, d on point i+1 (angles j+1, j).
      const int a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
      if (a != b) m.triangles.emplace_back(a, b, c);
      if (c != d) m.triangles.emplace_back(a, c, d);
    }
  }
  return m;
}

namespace {
// Grid coordinates along one axis of a rounded box: `edgeSteps` steps through each rounded
// band, and near-square steps across the flat middle.
std::vector<double> boxCoords(double half, double radius, int edgeSteps) {
  std::vector<double> c;
  const double flat = 2.0 * (half - radius);
  const int mid = std::max(1, static_cast<int>(std::lround(flat / std::max(radius, 0.25 * half))));
  if (radius > 0) {
    for (int k = 0; k < edgeSteps; ++k) c.push_back(-half + radius * k / edgeSteps);
  }
  for (int k = 0; k <= mid; ++k) c.push_back(-half + radius + flat * k / mid);
  if (radius > 0) {
    for (int k = edgeSteps - 1; k >= 0; --k) c.push_back(half - radius * k / edgeSteps);
  }
  return c;
}
}  // namespace

TriangleMesh roundedBox(const Eigen::Vector3d& size, double radius, int edgeSteps) {
  const Eigen::Vector3d half = 0.5 * size;
  // Below half the smallest side, so the flat middle of every face keeps a non-zero width.
  radius = std::clamp(radius, 0.0, 0.98 * half.minCoeff());
  const Eigen::Vector3d inner = half.array() - radius;
  std::vector<double> coords[3];
  for (int a = 0; a < 3; ++a) coords[a] = boxCoords(half[a], radius, edgeSteps);
  TriangleMesh m;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // e_u x e_v = e_axis
    for (const double side : {-1.0, 1.0}) {
      const int base = static_cast<int>(m.vertices.size());
      const int nu = static_cast<int>(coords[u].size()), nv = static_cast<int>(coords[v].size());
      for (int i = 0; i < nu; ++i) {
        for (int j = 0; j < nv; ++j) {
          Eigen::Vector3d q;
          q[axis] = side * half[axis];
          q[u] = coords[u][static_cast<size_t>(i)];
          q[v] = coords[v][static_cast<size_t>(j)];
          // Push the point of the sharp box onto the rounded surface around the inner box.
          const Eigen::Vector3d c = q.cwiseMax(-inner).cwiseMin(inner);
          const Eigen::Vector3d d = q - c;
          m.vertices.push_back(radius > 0 ? Eigen::Vector3d(c + radius * d.normalized()) : q);
        }
      }
      for (int i = 0; i + 1 < nu; ++i) {
        for (int j = 0; j + 1 < nv; ++j) {
          const int p00 = base + i * nv + j, p10 = p00 + nv, p01 = p00 + 1, p11 = p10 + 1;
          if (side > 0) {
            m.triangles.emplace_back(p00, p10, p11);
            m.triangles.emplace_back(p00, p11, p01);
          } else {
            m.triangles.emplace_back(p00, p11, p10);
            m.triangles.emplace_back(p00, p01, p11);
          }
        }
      }
    }
  }
  weldVertices(m);
  return m;
}

TriangleMesh cylinder(double radius, double height, int segments) {
  return lathe({{0.0, 0.0}, {radius, 0.0}, {radius, height}, {0.0, height}}, segments);
}

TriangleMesh ellipsoid(const Eigen::Vector3d& semiAxes, int segments, int rings) {
  std::vector<Eigen::Vector2d> profile = arc2d({0, 0}, 1.0, -0.5 * M_PI, 0.5 * M_PI, rings);
  profile.front().x() = 0.0;  // exact poles (cos(+-pi/2) is only nearly zero)
  profile.back().x() = 0.0;
  TriangleMesh m = lathe(profile, segments);
  for (auto& p : m.vertices) p = p.cwiseProduct(semiAxes);
  return m;
}

std::vector<Eigen::Vector2d> arc2d(const Eigen::Vector2d& centre, double radius, double fromRad,
                                   double toRad, int steps) {
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k <= steps; ++k) {
    const double a = fromRad + (toRad - fromRad) * k / steps;
    pts.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return pts;
}

}  // namespace semgrasp::shapes
