#include "tools/shapes/tube.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace semgrasp::shapes {
namespace {

double signedPow(double x, double e) { return std::copysign(std::pow(std::abs(x), e), x); }

struct Ring {
  Eigen::Vector3d centre, n, b;
  double rn, rb;
};

// Rotation-minimising frames by projection: each N is the previous N made perpendicular to
// the new tangent, which is accurate for the finely sampled paths the builders make.
std::vector<Ring> frames(const std::vector<Eigen::Vector3d>& path, const TubeOptions& o) {
  const size_t n = path.size();
  std::vector<Ring> rings(n);
  Eigen::Vector3d normal = o.normalHint;
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d t =
        (path[std::min(k + 1, n - 1)] - path[k == 0 ? 0 : k - 1]).normalized();
    normal = (normal - normal.dot(t) * t).normalized();
    const double s = o.scale.empty() ? 1.0 : o.scale[k];
    rings[k] = Ring{path[k], normal, t.cross(normal), o.radiusN * s, o.radiusB * s};
  }
  return rings;
}

}  // namespace

TriangleMesh sweptTube(const std::vector<Eigen::Vector3d>& path, const TubeOptions& o) {
  assert(path.size() >= 2 && o.sides >= 3 && (o.scale.empty() || o.scale.size() == path.size()));
  const std::vector<Ring> body = frames(path, o);
  // The ring sequence: a single-vertex cap centre, (dome rings,) the body, (dome,) cap centre.
  std::vector<Ring> rings;
  rings.reserve(body.size() + 2 * static_cast<size_t>(o.capRings) + 2);
  const Eigen::Vector3d t0 = (path[1] - path[0]).normalized();
  const Eigen::Vector3d t1 = (path.back() - path[path.size() - 2]).normalized();
  const int domeRings = o.roundCaps ? o.capRings : 0;
  // Ring k of a dome (k = 0 the end ring itself, k = capRings the tip), shrinking along a
  // quarter circle of depth min(rn, rb) beyond the end.
  const auto dome = [&](const Ring& end, const Eigen::Vector3d& outward, int k) {
    const double a = 0.5 * M_PI * k / std::max(1, domeRings);
    const double depth = std::min(end.rn, end.rb);
    const double shrink = k == domeRings ? 0.0 : std::cos(a);
    return Ring{end.centre + outward * depth * std::sin(a), end.n, end.b, end.rn * shrink,
                end.rb * shrink};
  };
  const auto capCentre = [](const Ring& end) { return Ring{end.centre, end.n, end.b, 0.0, 0.0}; };
  if (domeRings == 0) rings.push_back(capCentre(body.front()));
  for (int k = domeRings; k >= 1; --k) rings.push_back(dome(body.front(), -t0, k));
  rings.insert(rings.end(), body.begin(), body.end());
  for (int k = 1; k <= domeRings; ++k) rings.push_back(dome(body.back(), t1, k));
  if (domeRings == 0) rings.push_back(capCentre(body.back()));
  // Rings of zero size (the first and last) are single cap-centre vertices.
  TriangleMesh m;
  const int sides = o.sides;
  std::vector<int> first;
  for (const Ring& r : rings) {
    first.push_back(static_cast<int>(m.vertices.size()));
    if (r.rn == 0.0 && r.rb == 0.0) {
      m.vertices.push_back(r.centre);
      continue;
    }
    for (int j = 0; j < sides; ++j) {
      const double a = 2.0 * M_PI * j / sides;
      const double e = 2.0 / o.exponent;
      m.vertices.push_back(r.centre + r.rn * signedPow(std::cos(a), e) * r.n +
                           r.rb * signedPow(std::sin(a), e) * r.b);
    }
  }
  const auto at = [&](size_t i, int j) {
    const bool single = rings[i].rn == 0.0 && rings[i].rb == 0.0;
    return single ? first[i] : first[i] + j % sides;
  };
  for (size_t i = 0; i + 1 < rings.size(); ++i) {
    for (int j = 0; j < sides; ++j) {
      // a, b on ring i (angles j, j+1), c, d on ring i+1: (b - a) x (d - a) points outward.
      const int a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
      if (a != b) m.triangles.emplace_back(a, b, c);
      if (c != d) m.triangles.emplace_back(a, c, d);
    }
  }
  return m;
}

std::vector<Eigen::Vector3d> catmullRom(const std::vector<Eigen::Vector3d>& pts, int samples) {
  assert(pts.size() >= 2 && samples >= 1);
  std::vector<Eigen::Vector3d> out;
  const size_t n = pts.size();
  for (size_t i = 0; i + 1 < n; ++i) {
    // Phantom end points mirror the neighbours, so the curve starts along the first span.
    const Eigen::Vector3d p0 = i == 0 ? Eigen::Vector3d(2 * pts[0] - pts[1]) : pts[i - 1];
    const Eigen::Vector3d p3 =
        i + 2 < n ? pts[i + 2] : Eigen::Vector3d(2 * pts[n - 1] - pts[n - 2]);
    const Eigen::Vector3d &p1 = pts[i], &p2 = pts[i + 1];
    for (int s = 0; s < samples; ++s) {
      const double t = static_cast<double>(s) / samples, t2 = t * t, t3 = t2 * t;
      out.push_back(0.5 * (2 * p1 + (p2 - p0) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t2 +
                           (3 * p1 - p0 - 3 * p2 + p3) * t3));
    }
  }
  out.push_back(pts.back());
  return out;
}

std::vector<Eigen::Vector3d> arc3d(const Eigen::Vector3d& centre, const Eigen::Vector3d& u,
                                   const Eigen::Vector3d& v, double radius, double fromRad,
                                   double toRad, int steps) {
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k <= steps; ++k) {
    const double a = fromRad + (toRad - fromRad) * k / steps;
    pts.push_back(centre + radius * (std::cos(a) * u + std::sin(a) * v));
  }
  return pts;
}

}  // namespace semgrasp::shapes
