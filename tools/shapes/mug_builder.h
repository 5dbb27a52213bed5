#pragma once
// Procedural mugs: a thick-walled body of revolution (open at the top, so the inside is seen
// from above) and a D-shaped handle swept along +x. Canonical mug frame: standing, opening up,
// handle toward +x. Parts: body, handle, opening.
#include <Eigen/Core>
#include <vector>

#include "tools/shapes/generated_object.h"

namespace semgrasp::shapes {

struct MugParams {
  // Outer radius of the body against height, (r, z) control points from z = 0 up to the rim
  // height; smoothed by a spline. A waisted mug has a smaller r in the middle.
  std::vector<Eigen::Vector2d> outline;
  double wall = 0.004;       // wall thickness (m)
  double floor = 0.006;      // bottom thickness (m)
  double handleTopZ = 0.06;  // heights where the handle meets the body
  double handleBottomZ = 0.02;
  double handleReach = 0.035;          // how far the loop reaches beyond where it meets the body
  double handleHalfWidth = 0.007;      // cross-section across the loop plane (along y)
  double handleHalfThickness = 0.005;  // cross-section in the loop plane
  int segments = 80;                   // around the body
};

GeneratedObject buildMug(const MugParams& p, std::string name, std::string role,
                         std::string description);

}  // namespace semgrasp::shapes
