#pragma once
// Sutherland-Hodgman clipping of a convex polygon (a triangle, to start) against an axis-aligned
// half-space: what a surface leaves inside a slab or a box.
#include <Eigen/Core>
#include <vector>

namespace semgrasp {

// Keeps the part of `poly` where sign * (p[a] - bound) >= 0.
inline void clipPolygon(std::vector<Eigen::Vector3d>& poly, int a, double bound, double sign) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(poly.size() + 2);
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector3d& p = poly[i];
    const Eigen::Vector3d& q = poly[(i + 1) % poly.size()];
    const double dp = sign * (p[a] - bound), dq = sign * (q[a] - bound);
    if (dp >= 0.0) out.push_back(p);
    if ((dp >= 0.0) != (dq >= 0.0)) out.push_back(p + (q - p) * (dp / (dp - dq)));
  }
  poly.swap(out);
}

}  // namespace semgrasp
