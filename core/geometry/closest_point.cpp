#include "core/geometry/closest_point.h"

#include <limits>

namespace semgrasp {

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c) {
  // Voronoi-region walk: vertex regions, then edge regions, then the face.
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

MeshPoint closestPointOnMesh(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  MeshPoint best;
  double bestSq = std::numeric_limits<double>::infinity();
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const Eigen::Vector3d& a = mesh.vertices[static_cast<size_t>(tri[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<size_t>(tri[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<size_t>(tri[2])];
    // A triangle whose box is no nearer than the best so far cannot be strictly nearer: the
    // answer is the same as without this test, at a fraction of the work.
    const Eigen::Vector3d gap = (a.cwiseMin(b).cwiseMin(c) - p).cwiseMax(p - a.cwiseMax(b).cwiseMax(c)).cwiseMax(0.0);
    if (gap.squaredNorm() >= bestSq) continue;
    const Eigen::Vector3d q = closestPointOnTriangle(p, a, b, c);
    const double sq = (q - p).squaredNorm();
    if (sq < bestSq) {
      bestSq = sq;
      best.point = q;
      best.triangle = static_cast<int>(t);
      best.faceNormal = (b - a).cross(c - a).normalized();
    }
  }
  best.distance = std::sqrt(bestSq);
  return best;
}

}  // namespace semgrasp
