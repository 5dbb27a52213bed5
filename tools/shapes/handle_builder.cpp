#include "tools/shapes/handle_builder.h"

#include <cmath>

#include "tools/shapes/mesh_ops.h"
#include "tools/shapes/primitives.h"
#include "tools/shapes/tube.h"

namespace semgrasp::shapes {
namespace {

// A round plate on z = 0 with a rounded upper edge.
TriangleMesh plate(double radius, double thickness) {
  const double e = 0.4 * thickness;
  std::vector<Eigen::Vector2d> prof{{0.0, 0.0}, {radius, 0.0}};
  for (const auto& q : arc2d({radius - e, thickness - e}, e, 0.0, 0.5 * M_PI, 6)) prof.push_back(q);
  prof.emplace_back(0.0, thickness);
  return lathe(prof, 64);
}

}  // namespace

Eigen::AlignedBox3d middleThirdAlongX(const Eigen::AlignedBox3d& grip) {
  Eigen::AlignedBox3d mid = grip;
  const double third = grip.sizes().x() / 3.0;
  mid.min().x() = grip.min().x() + third;
  mid.max().x() = grip.max().x() - third;
  return mid;
}

GeneratedObject buildBarHandle(const BarHandleParams& p, std::string name, std::string role,
                               std::string description) {
  ObjectAssembler a;
  const bool backplate = p.backplateLength > 0.0 && p.backplateWidth > 0.0;
  if (backplate) {
    const Eigen::Vector3d size(p.backplateLength, p.backplateWidth, p.plateThickness);
    a.add(transformed(roundedBox(size, 0.4 * p.plateThickness), translation({0, 0, 0.5 * p.plateThickness})), "base");
  }
  for (const double side : {-1.0, 1.0}) {
    const Eigen::Vector3d at(0.5 * side * p.postSpacing, 0, 0);
    if (!backplate) a.add(transformed(plate(p.plateRadius, p.plateThickness), translation(at)), "base");
    // Standoff from inside the plate to the bar's axis (its top is hidden in the bar).
    const double z0 = 0.5 * p.plateThickness;
    a.add(transformed(cylinder(p.postRadius, p.barHeight - z0, 32),
                      translation(at + Eigen::Vector3d(0, 0, z0))));
  }
  TubeOptions bar;
  bar.radiusN = bar.radiusB = p.barRadius;
  bar.sides = 40;
  bar.roundCaps = true;
  bar.normalHint = Eigen::Vector3d::UnitZ();
  // The tube's length excludes the domes, so the whole bar is barLength long.
  const double half = 0.5 * p.barLength - p.barRadius;
  std::vector<Eigen::Vector3d> path;
  for (int k = 0; k <= 30; ++k) path.emplace_back(-half + 2 * half * k / 30, 0, p.barHeight);
  a.add(sweptTube(path, bar), "grip");
  a.setPart("grip_mid", middleThirdAlongX(a.partBox("grip")));
  return a.finish(std::move(name), "handle", std::move(role), std::move(description));
}

GeneratedObject buildKnobHandle(const KnobHandleParams& p, std::string name, std::string role,
                                std::string description) {
  ObjectAssembler a;
  a.add(plate(p.roseRadius, p.roseThickness), "base");
  const double z0 = 0.5 * p.roseThickness, headBottom = p.roseThickness + p.neckLength;
  a.add(transformed(cylinder(p.neckRadius, headBottom - z0 + 0.2 * p.headHeight, 40), translation({0, 0, z0})));
  // The head: a rounded drum, narrow where the neck meets it, widest two thirds up, domed on top.
  const double r = p.headRadius, h = p.headHeight;
  std::vector<Eigen::Vector2d> prof{{0.0, headBottom}, {0.75 * r, headBottom}};
  for (const auto& q : arc2d({0.7 * r, headBottom + 0.62 * h}, 0.3 * r, -0.5 * M_PI, 0.5 * M_PI, 10)) prof.push_back(q);
  prof.emplace_back(0.4 * r, headBottom + 0.97 * h);
  prof.emplace_back(0.0, headBottom + h);
  a.add(lathe(prof, 64), "grip");
  // No long axis: a hand closes round the whole head, so its middle is all of it.
  a.setPart("grip_mid", a.partBox("grip"));
  return a.finish(std::move(name), "handle", std::move(role), std::move(description));
}

GeneratedObject buildLeverHandle(const LeverHandleParams& p, std::string name, std::string role,
                                 std::string description) {
  ObjectAssembler a;
  // The pivot axis at x = 0; the canonical placement recentres the whole handle afterwards.
  TriangleMesh rose = plate(p.roseRadius, p.roseThickness);
  a.add(rose, "base");
  a.add(transformed(cylinder(p.neckRadius, p.armHeight - 0.5 * p.roseThickness, 40),
                    translation({0, 0, 0.5 * p.roseThickness})));
  const double z = p.armHeight, l = p.armLength;
  const std::vector<Eigen::Vector3d> controls{{-0.3 * p.neckRadius, 0, z},
                                              {0.35 * l, 0, z + 0.1 * p.tipDrop},
                                              {0.75 * l, 0, z},
                                              {0.92 * l, 0, z - 0.35 * p.tipDrop},
                                              {l, 0, z - p.tipDrop}};
  const std::vector<Eigen::Vector3d> path = catmullRom(controls, 16);
  TubeOptions arm;
  arm.radiusN = p.armHalfWidth;      // N = y
  arm.radiusB = p.armHalfThickness;  // B = T x N, vertical along the straight part
  arm.exponent = 5.0;
  arm.sides = 40;
  arm.roundCaps = true;
  arm.normalHint = Eigen::Vector3d::UnitY();
  for (size_t k = 0; k < path.size(); ++k) {
    // Tapering from the pivot to the tip, as cast levers do.
    arm.scale.push_back(1.08 -
                        0.16 * static_cast<double>(k) / static_cast<double>(path.size() - 1));
  }
  const TriangleMesh bar = sweptTube(path, arm);
  a.add(bar);
  // The grip is the arm beyond the neck: what a hand closes around.
  Eigen::AlignedBox3d grip = bar.bounds();
  grip.min().x() = p.neckRadius;
  a.setPart("grip", grip);
  a.setPart("grip_mid", middleThirdAlongX(grip));
  return a.finish(std::move(name), "handle", std::move(role), std::move(description));
}

}  // namespace semgrasp::shapes
