#include "core/planning/part_registration.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/mesh_query.h"
#include "core/mesh/surface_extent.h"
#include "core/mesh/surface_samples.h"

namespace semgrasp {

namespace {

constexpr double kBoxSlack = 1e-3;   // metres: a matched point on a box's face is in the part
constexpr double kMinRejectM = 2e-3;  // a target sample farther than this (or 3 rms) from its match takes no label
constexpr double kScaleLimit = 2.0;  // the refined scale stays within this factor of the proportions'

struct Pair {
  Eigen::Vector3d p, q;  // source point, target point
  Eigen::Vector3d normal;  // the surface's at the pair, unit, in the target's frame
  double residual = 0.0;
};

constexpr double kPointWeight = 0.05;  // point-to-point's share beside point-to-plane

AxisScaleMap proportions(const Eigen::AlignedBox3d& from, const Eigen::AlignedBox3d& to) {
  AxisScaleMap m;
  for (int a = 0; a < 3; ++a) {
    const double s = from.sizes()[a];
    m.scale[a] = s > 1e-9 ? to.sizes()[a] / s : 1.0;
    m.offset[a] = to.min()[a] - m.scale[a] * from.min()[a];
  }
  m.offset.z() = 0.0;  // both rest on the table
  return m;
}

// The least-squares map of the kept pairs, point to plane with a little point to point: sliding
// along a flat face costs nothing point to point, so that alone converges slowly (a plate's
// length is felt only at its end faces). Unknowns: the three scales and the x, y offsets (z
// keeps the table plane).
AxisScaleMap solve(const std::vector<Pair>& pairs, const AxisScaleMap& prop) {
  Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> b = Eigen::Matrix<double, 5, 1>::Zero();
  auto add = [&](const Eigen::Matrix<double, 5, 1>& row, double rhs, double w) {
    A += w * row * row.transpose();
    b += w * rhs * row;
  };
  for (const Pair& r : pairs) {
    const Eigen::Vector3d& n = r.normal;
    Eigen::Matrix<double, 5, 1> row;
    row << n.x() * r.p.x(), n.y() * r.p.y(), n.z() * r.p.z(), n.x(), n.y();
    add(row, n.dot(r.q), 1.0);
    for (int a = 0; a < 3; ++a) {
      Eigen::Matrix<double, 5, 1> pt = Eigen::Matrix<double, 5, 1>::Zero();
      pt[a] = r.p[a];
      if (a < 2) pt[3 + a] = 1.0;
      add(pt, r.q[a], kPointWeight);
    }
  }
  const Eigen::Matrix<double, 5, 1> x = A.ldlt().solve(b);
  AxisScaleMap m;
  for (int a = 0; a < 3; ++a)
    m.scale[a] = std::isfinite(x[a]) ? std::clamp(x[a], prop.scale[a] / kScaleLimit, prop.scale[a] * kScaleLimit) : prop.scale[a];
  m.offset = Eigen::Vector3d(std::isfinite(x[3]) ? x[3] : prop.offset.x(), std::isfinite(x[4]) ? x[4] : prop.offset.y(), 0.0);
  return m;
}

// Trimmed two-way ICP from `start`, on these samples; the scale is kept within kScaleLimit of
// `prop` (the proportions'), so no start can collapse the source.
SurfaceRegistration icp(const MeshQuery& sourceQuery, const MeshQuery& targetQuery, const std::vector<Eigen::Vector3d>& ps,
                        const std::vector<Eigen::Vector3d>& qs, const AxisScaleMap& start, const AxisScaleMap& prop,
                        const Eigen::Vector3d& targetSize, int iterations, double keepShare, double far) {
  SurfaceRegistration out;
  out.map = start;
  std::vector<Pair> pairs;
  for (int it = 0; it < iterations; ++it) {
    pairs.clear();
    for (const auto& s : ps)
      if (const auto c = targetQuery.closestPoint(out.map.apply(s), far)) pairs.push_back({s, c->point, c->faceNormal, 0.0});
    for (const auto& q : qs)
      if (const auto c = sourceQuery.closestPoint(out.map.unapply(q), far))  // a normal maps by the inverse scale
        pairs.push_back({c->point, q, c->faceNormal.cwiseQuotient(out.map.scale).normalized(), 0.0});
    for (Pair& r : pairs) r.residual = (out.map.apply(r.p) - r.q).norm();
    const auto keep = std::max<size_t>(3, static_cast<size_t>(keepShare * static_cast<double>(pairs.size())));
    if (keep < pairs.size()) {
      std::nth_element(pairs.begin(), pairs.begin() + static_cast<long>(keep), pairs.end(),
                       [](const Pair& a, const Pair& b) { return a.residual < b.residual; });
      pairs.resize(keep);
    }
    const AxisScaleMap next = solve(pairs, prop);
    const double move = std::max((next.scale - out.map.scale).cwiseProduct(targetSize).cwiseAbs().maxCoeff(),
                                 (next.offset - out.map.offset).cwiseAbs().maxCoeff());
    out.map = next;
    out.iterations = it + 1;
    if (move < 1e-6) break;
  }
  double ss = 0.0;
  for (const Pair& r : pairs) ss += (out.map.apply(r.p) - r.q).squaredNorm();
  out.rmsM = pairs.empty() ? 0.0 : std::sqrt(ss / static_cast<double>(pairs.size()));
  return out;
}

}  // namespace

SurfaceRegistration registerSurfaces(const TriangleMesh& source, const TriangleMesh& target, const RegistrationParams& p) {
  const Eigen::AlignedBox3d sb = source.bounds(), tb = target.bounds();
  const AxisScaleMap prop = proportions(sb, tb);
  const MeshQuery sourceQuery(source), targetQuery(target);
  const double far = (sb.sizes().norm() + tb.sizes().norm()) * 2.0;
  // ICP from the proportions alone stays near them: a target with a piece the source lacks (a
  // bar's second post) stretches its box, and the stretched fit is a local minimum. So it starts
  // also from one scale for all three axes, with each horizontal axis anchored at either end of
  // the boxes or at their centres, and keeps the start whose trimmed fit is closest.
  std::vector<AxisScaleMap> starts{prop};
  const double uniform = std::cbrt(prop.scale.prod());
  for (int ax = 0; ax < 3; ++ax)
    for (int ay = 0; ay < 3; ++ay) {
      AxisScaleMap m;
      m.scale = Eigen::Vector3d::Constant(uniform);
      const int anchor[2] = {ax, ay};
      for (int a = 0; a < 2; ++a) {
        const double from = anchor[a] == 0 ? sb.min()[a] : anchor[a] == 1 ? sb.center()[a] : sb.max()[a];
        const double to = anchor[a] == 0 ? tb.min()[a] : anchor[a] == 1 ? tb.center()[a] : tb.max()[a];
        m.offset[a] = to - m.scale[a] * from;
      }
      starts.push_back(m);
    }
  const std::vector<Eigen::Vector3d> coarseP = surfaceSamples(source, p.samples / 4, p.seed + 3);
  const std::vector<Eigen::Vector3d> coarseQ = surfaceSamples(target, p.samples / 4, p.seed + 4);
  SurfaceRegistration best;
  double bestRms = std::numeric_limits<double>::infinity();
  for (const AxisScaleMap& start : starts) {
    const SurfaceRegistration r = icp(sourceQuery, targetQuery, coarseP, coarseQ, start, prop, tb.sizes(), p.iterations / 2, p.keep, far);
    if (r.rmsM < bestRms) {
      bestRms = r.rmsM;
      best = r;
    }
  }
  const std::vector<Eigen::Vector3d> ps = surfaceSamples(source, p.samples, p.seed);
  const std::vector<Eigen::Vector3d> qs = surfaceSamples(target, p.samples, p.seed + 1);
  return icp(sourceQuery, targetQuery, ps, qs, best.map, prop, tb.sizes(), p.iterations, p.keep, far);
}

CarriedParts carryPartsByLabels(const TriangleMesh& source, const std::vector<PartRegion>& parts, const TriangleMesh& target,
                                const SurfaceRegistration& reg, const RegistrationParams& p) {
  CarriedParts out;
  out.parts.reserve(parts.size());
  std::vector<Eigen::AlignedBox3d> labelled(parts.size());
  const MeshQuery sourceQuery(source);
  const double reject = std::max(kMinRejectM, 3.0 * reg.rmsM);
  for (const auto& q : surfaceSamples(target, p.labelSamples, p.seed + 2)) {
    const auto c = sourceQuery.closestPoint(reg.map.unapply(q), 1.0);
    if (!c || (reg.map.apply(c->point) - q).norm() > reject) continue;
    for (size_t k = 0; k < parts.size(); ++k) {
      const Eigen::AlignedBox3d& b = parts[k].box;
      if ((c->point.array() >= b.min().array() - kBoxSlack).all() && (c->point.array() <= b.max().array() + kBoxSlack).all())
        labelled[k].extend(q);
    }
  }
  for (size_t k = 0; k < parts.size(); ++k) {
    const Eigen::AlignedBox3d& b = parts[k].box;
    PartRegion r{parts[k].name, Eigen::AlignedBox3d()};
    if (labelled[k].isEmpty()) {
      r.box.extend(reg.map.apply(b.min()));
      r.box.extend(reg.map.apply(b.max()));
      out.labelled.push_back(false);
    } else {
      r.box = labelled[k];
      // The empty margin round the source's surface in its box, scaled: an opening's box reaches
      // above the rim, a grip's is drawn a little loose.
      if (const auto s = surfaceBox(source, Eigen::Isometry3d::Identity(), b)) {
        r.box.min() -= reg.map.scale.cwiseProduct((s->min() - b.min()).cwiseMax(0.0));
        r.box.max() += reg.map.scale.cwiseProduct((b.max() - s->max()).cwiseMax(0.0));
      }
      out.labelled.push_back(true);
    }
    out.parts.push_back(r);
  }
  return out;
}

}  // namespace semgrasp
