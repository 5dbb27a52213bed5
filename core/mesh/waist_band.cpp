#include "core/mesh/waist_band.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/mesh/internal/polygon_clip.h"

namespace semgrasp {

namespace {

constexpr int kSlabs = 160;  // 1.6 mm slabs on a 25 cm drill

// Height where the width crosses `level` between the centres of slab `in` (inside the waist) and
// slab `out` (beyond it).
double crossing(const SectionProfile& p, size_t in, size_t out, double level) {
  const double wi = p.widths[in], wo = p.widths[out];
  const double t = wo > wi ? (level - wi) / (wo - wi) : 0.5;
  return p.centre(in) + std::clamp(t, 0.0, 1.0) * (p.centre(out) - p.centre(in));
}

}  // namespace

SectionProfile sectionProfile(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, int axis, int slabs) {
  SectionProfile p;
  if (mesh.empty() || slabs < 1) return p;
  std::vector<Eigen::Vector3d> v(mesh.vertices.size());
  double zMin = std::numeric_limits<double>::infinity(), zMax = -zMin;
  for (size_t i = 0; i < v.size(); ++i) {
    v[i] = frame * mesh.vertices[i];
    zMin = std::min(zMin, v[i].z());
    zMax = std::max(zMax, v[i].z());
  }
  if (!(zMax > zMin)) return p;
  p.bottom = zMin;
  p.slab = (zMax - zMin) / slabs;
  std::vector<double> lo(static_cast<size_t>(slabs), std::numeric_limits<double>::infinity());
  std::vector<double> hi(static_cast<size_t>(slabs), -std::numeric_limits<double>::infinity());
  std::vector<Eigen::Vector3d> poly;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d& a = v[static_cast<size_t>(t[0])];
    const Eigen::Vector3d& b = v[static_cast<size_t>(t[1])];
    const Eigen::Vector3d& c = v[static_cast<size_t>(t[2])];
    const double z0 = std::min({a.z(), b.z(), c.z()}), z1 = std::max({a.z(), b.z(), c.z()});
    const int i0 = std::clamp(static_cast<int>(std::floor((z0 - zMin) / p.slab)), 0, slabs - 1);
    const int i1 = std::clamp(static_cast<int>(std::floor((z1 - zMin) / p.slab)), 0, slabs - 1);
    for (int i = i0; i <= i1; ++i) {
      poly = {a, b, c};
      clipPolygon(poly, 2, zMin + i * p.slab, 1.0);
      if (!poly.empty()) clipPolygon(poly, 2, zMin + (i + 1) * p.slab, -1.0);
      for (const Eigen::Vector3d& q : poly) {
        lo[static_cast<size_t>(i)] = std::min(lo[static_cast<size_t>(i)], q[axis]);
        hi[static_cast<size_t>(i)] = std::max(hi[static_cast<size_t>(i)], q[axis]);
      }
    }
  }
  p.widths.resize(static_cast<size_t>(slabs));
  for (size_t i = 0; i < p.widths.size(); ++i) p.widths[i] = hi[i] >= lo[i] ? hi[i] - lo[i] : 0.0;
  return p;
}

std::optional<Extent> waistBand(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, int axis, double lo, double hi) {
  const SectionProfile p = sectionProfile(mesh, frame, axis, kSlabs);
  const size_t n = p.widths.size();
  std::optional<size_t> narrowest;
  for (size_t i = 0; i < n; ++i)
    if (p.centre(i) >= lo && p.centre(i) <= hi && p.widths[i] > 0.0 && (!narrowest || p.widths[i] < p.widths[*narrowest]))
      narrowest = i;
  if (!narrowest) return std::nullopt;
  const size_t k = *narrowest;
  const auto widest = [&](size_t from, size_t to) {  // over slabs [from, to)
    return from < to ? *std::max_element(p.widths.begin() + static_cast<std::ptrdiff_t>(from),
                                         p.widths.begin() + static_cast<std::ptrdiff_t>(to))
                     : 0.0;
  };
  const double shoulders = std::min(widest(0, k), widest(k + 1, n));
  const double w = p.widths[k];
  if (!(w <= kWaistShare * shoulders)) return std::nullopt;
  const double level = 0.5 * (w + shoulders);
  size_t down = k, up = k;
  while (down > 0 && p.widths[down - 1] <= level) --down;
  while (up + 1 < n && p.widths[up + 1] <= level) ++up;
  if (down == 0 || up + 1 == n) return std::nullopt;  // nothing wider beyond the run: not a waist
  return Extent{crossing(p, down, down - 1, level), crossing(p, up, up + 1, level)};
}

}  // namespace semgrasp
