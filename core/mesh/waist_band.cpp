#include "core/mesh/waist_band.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/mesh/internal/polygon_clip.h"

namespace semgrasp {

namespace {

constexpr int kSlabs = 160;  // 1.6 mm slabs on a 25 cm drill, 1.3 mm on a 21 cm handset

// Where (along the cut) the width crosses `level` between the centres of slab `in` (inside the waist) and
// slab `out` (beyond it).
double crossing(const SectionProfile& p, size_t in, size_t out, double level) {
  const double wi = p.widths[in], wo = p.widths[out];
  const double t = wo > wi ? (level - wi) / (wo - wi) : 0.5;
  return p.centre(in) + std::clamp(t, 0.0, 1.0) * (p.centre(out) - p.centre(in));
}

}  // namespace

SectionProfile sectionProfile(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, SectionCut cut, int slabs) {
  SectionProfile p;
  if (mesh.empty() || slabs < 1 || cut.along < 0 || cut.along > 2 || cut.across == cut.along || cut.across < kSectionArea ||
      cut.across > 2)
    return p;
  const int s = cut.along;
  std::vector<Eigen::Vector3d> v(mesh.vertices.size());
  double sMin = std::numeric_limits<double>::infinity(), sMax = -sMin;
  for (size_t i = 0; i < v.size(); ++i) {
    v[i] = frame * mesh.vertices[i];
    sMin = std::min(sMin, v[i][s]);
    sMax = std::max(sMax, v[i][s]);
  }
  if (!(sMax > sMin)) return p;
  p.start = sMin;
  p.slab = (sMax - sMin) / slabs;
  const auto n = static_cast<size_t>(slabs);
  std::vector<Eigen::Vector3d> lo(n, Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()));
  std::vector<Eigen::Vector3d> hi(n, Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity()));
  std::vector<Eigen::Vector3d> poly;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d& a = v[static_cast<size_t>(t[0])];
    const Eigen::Vector3d& b = v[static_cast<size_t>(t[1])];
    const Eigen::Vector3d& c = v[static_cast<size_t>(t[2])];
    const double s0 = std::min({a[s], b[s], c[s]}), s1 = std::max({a[s], b[s], c[s]});
    const int i0 = std::clamp(static_cast<int>(std::floor((s0 - sMin) / p.slab)), 0, slabs - 1);
    const int i1 = std::clamp(static_cast<int>(std::floor((s1 - sMin) / p.slab)), 0, slabs - 1);
    for (int i = i0; i <= i1; ++i) {
      poly = {a, b, c};
      clipPolygon(poly, s, sMin + i * p.slab, 1.0);
      if (!poly.empty()) clipPolygon(poly, s, sMin + (i + 1) * p.slab, -1.0);
      for (const Eigen::Vector3d& q : poly) {
        lo[static_cast<size_t>(i)] = lo[static_cast<size_t>(i)].cwiseMin(q);
        hi[static_cast<size_t>(i)] = hi[static_cast<size_t>(i)].cwiseMax(q);
      }
    }
  }
  p.widths.assign(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    if (!(hi[i][s] >= lo[i][s])) continue;
    const Eigen::Vector3d e = hi[i] - lo[i];
    p.widths[i] = cut.across >= 0 ? e[cut.across] : e[(s + 1) % 3] * e[(s + 2) % 3];
  }
  return p;
}

std::optional<Extent> waistBand(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, SectionCut cut, double lo, double hi) {
  const SectionProfile p = sectionProfile(mesh, frame, cut, kSlabs);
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
