#pragma once
// Tubes swept along a path: mug handles, bars, levers, grips. The cross-section is a
// superellipse (ellipse, or a rounded rectangle for larger exponents) carried along the path
// with rotation-minimising frames, closed by flat or rounded end caps.
#include <Eigen/Geometry>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace semgrasp::shapes {

struct TubeOptions {
  double radiusN = 0.01;  // semi-axis along the frame normal N (metres)
  double radiusB = 0.01;  // semi-axis along the binormal B = T x N
  double exponent = 2.0;  // superellipse exponent: 2 ellipse, 4..8 rounded rectangle
  int sides = 24;         // points around the cross-section
  // N at the start is `normalHint` made perpendicular to the path (must not be parallel to it).
  Eigen::Vector3d normalHint = Eigen::Vector3d::UnitZ();
  std::vector<double> scale;  // optional per-path-point factor on both semi-axes
  bool roundCaps = false;     // domes (depth min(radiusN, radiusB)) instead of flat discs
  int capRings = 6;
};

// Closed tube along `path` (at least 2 points, no zero-length steps, no sharp reversals).
TriangleMesh sweptTube(const std::vector<Eigen::Vector3d>& path, const TubeOptions& options);

// Uniform Catmull-Rom spline through `points` (>= 2), `samplesPerSegment`
// steps per span, both ends included: smooth paths from a few control points.
std::vector<Eigen::Vector3d> catmullRom(const std::vector<Eigen::Vector3d>& points,
                                        int samplesPerSegment);

// Points on a circular arc around `centre` in the plane spanned by unit vectors u and v,
// centre + r (cos a u + sin a v), a from `fromRad` to `toRad`, `steps` segments.
std::vector<Eigen::Vector3d> arc3d(const Eigen::Vector3d& centre, const Eigen::Vector3d& u,
                                   const Eigen::Vector3d& v, double radius, double fromRad,
                                   double toRad, int steps);

}  // namespace semgrasp::shapes
