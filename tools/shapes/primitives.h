#pragma once
// Closed primitive surfaces in metres, triangles counter-clockwise seen from outside:
// surfaces of revolution (lathe), boxes with optionally rounded edges, cylinders, ellipsoids.
// Objects are unions of such pieces, appended (overlaps are fine: they are only rendered and
// collided, never booleaned).
#include <Eigen/Geometry>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace semgrasp::shapes {

// Surface of revolution about the z axis. `profile` holds (r, z) points, r >= 0, ordered so
// that the solid lies on the LEFT when walking along it in the (r right, z up) half-plane
// (e.g. a solid cylinder: (0,0) (R,0) (R,H) (0,H)). An end point with r == 0 becomes a pole;
// if both ends are poles the surface is closed. Interior points must have r > 0.
// A thick-walled cup is one profile: bottom, outside wall, rim, inside wall, inner floor.
TriangleMesh lathe(const std::vector<Eigen::Vector2d>& profile, int segments);

// Box of `size` centred at the origin, its 12 edges rounded with `radius` (0: sharp box).
// `edgeSteps` quads span each rounded edge; the flat faces are split into near-square quads.
TriangleMesh roundedBox(const Eigen::Vector3d& size, double radius = 0.0, int edgeSteps = 4);

// Solid cylinder along +z from z = 0 to z = height, centred on the z axis.
TriangleMesh cylinder(double radius, double height, int segments = 48);

// Ellipsoid with semi-axes (a, b, c) along x, y, z, centred at the origin.
TriangleMesh ellipsoid(const Eigen::Vector3d& semiAxes, int segments = 48, int rings = 24);

// Profile helper: points on a circular arc in the (r, z) plane around `centre`, from angle
// `fromRad` to `toRad` (measured from +r toward +z), `steps` segments, both ends included.
std::vector<Eigen::Vector2d> arc2d(const Eigen::Vector2d& centre, double radius, double fromRad,
                                   double toRad, int steps);

}  // namespace semgrasp::shapes
