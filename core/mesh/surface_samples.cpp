#include "core/mesh/surface_samples.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace semgrasp {

std::vector<Eigen::Vector3d> surfaceSamples(const TriangleMesh& mesh, int count, std::uint64_t seed) {
  std::vector<Eigen::Vector3d> out;
  if (mesh.empty() || count <= 0) return out;
  std::vector<double> cumulative;
  cumulative.reserve(mesh.triangles.size());
  double total = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<size_t>(t[0])];
    total += 0.5 * (mesh.vertices[static_cast<size_t>(t[1])] - a).cross(mesh.vertices[static_cast<size_t>(t[2])] - a).norm();
    cumulative.push_back(total);
  }
  if (!(total > 0.0)) return out;
  // mt19937_64's sequence is fixed by the standard; the draws are made from it by hand so that
  // no library's distribution can change them.
  std::mt19937_64 rng(seed);
  auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  out.reserve(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double at = unit() * total;
    const auto k = static_cast<size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), at) - cumulative.begin());
    const Eigen::Vector3i& t = mesh.triangles[std::min(k, mesh.triangles.size() - 1)];
    double u = unit(), v = unit();
    if (u + v > 1.0) {  // folded back into the triangle: uniform over it
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const Eigen::Vector3d& a = mesh.vertices[static_cast<size_t>(t[0])];
    out.push_back(a + u * (mesh.vertices[static_cast<size_t>(t[1])] - a) + v * (mesh.vertices[static_cast<size_t>(t[2])] - a));
  }
  return out;
}

}  // namespace semgrasp
