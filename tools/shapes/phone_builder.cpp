#include "tools/shapes/phone_builder.h"

#include <cmath>

#include "tools/shapes/mesh_ops.h"
#include "tools/shapes/primitives.h"
#include "tools/shapes/tube.h"

namespace semgrasp::shapes {
namespace {

// Profile walked with the material on the left: foot, flaring side, rim, dish to the axis.
TriangleMesh cup(const CupParams& c) {
  const double f = 0.003, rim = 0.004, h = c.height, rr = c.radius, fr = c.footRadius;
  std::vector<Eigen::Vector2d> prof{{0.0, 0.0}};
  for (const auto& q : arc2d({fr - f, f}, f, -0.5 * M_PI, 0.0, 4)) prof.push_back(q);
  // Side: from the foot to below the rim, flaring along a smoothstep so it meets the rim upright.
  const int steps = 20;
  const double sideTop = h - rim;
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps, s = t * t * (3 - 2 * t);
    prof.emplace_back(fr + (rr - fr) * s, f + (sideTop - f) * t);
  }
  const auto r = arc2d({rr - rim, sideTop}, rim, 0.0, 0.5 * M_PI, 6);
  prof.insert(prof.end(), r.begin() + 1, r.end());
  // Dish: a parabola from the inner edge of the rim down to the centre of the face.
  const double dishR = rr - rim;
  for (int k = 1; k <= 12; ++k) {
    const double rad = dishR * (1.0 - static_cast<double>(k) / 12);
    const double u = rad / dishR;
    prof.emplace_back(rad, h - c.dishDepth * (1.0 - u * u));
  }
  return lathe(prof, 64);
}

}  // namespace

GeneratedObject buildPhone(const PhoneParams& p, std::string name, std::string role,
                           std::string description) {
  ObjectAssembler a;
  const double half = 0.5 * p.cupDistance;
  // Tilting about y: the earpiece (+x) leans toward +x, the mouthpiece toward -x.
  a.add(transformed(cup(p.ear), translation({half, 0, 0}) *
                                    rotation(Eigen::Vector3d::UnitY(), p.ear.tiltDeg * M_PI / 180)),
        "earpiece");
  a.add(transformed(cup(p.mouth),
                    translation({-half, 0, 0}) *
                        rotation(Eigen::Vector3d::UnitY(), -p.mouth.tiltDeg * M_PI / 180)),
        "mouthpiece");
  // Grip: from inside one cup to inside the other, sagging slightly, flaring where it meets them.
  const double zEnd = p.gripLift + p.gripSag + p.gripHalfThickness;
  const double x0 = half - 0.4 * p.ear.radius, x1 = -half + 0.4 * p.mouth.radius;
  const std::vector<Eigen::Vector3d> controls{{x0, 0, zEnd},
                                              {0.5 * x0, 0, zEnd - 0.75 * p.gripSag},
                                              {0.0, 0, zEnd - p.gripSag},
                                              {0.5 * x1, 0, zEnd - 0.75 * p.gripSag},
                                              {x1, 0, zEnd}};
  const std::vector<Eigen::Vector3d> path = catmullRom(controls, 16);
  TubeOptions tube;
  tube.radiusN = p.gripHalfThickness;  // N = z
  tube.radiusB = p.gripHalfWidth;      // B = T x N, along y
  tube.exponent = 2.6;                 // a little boxy, as moulded handsets are
  tube.sides = 32;
  tube.normalHint = Eigen::Vector3d::UnitZ();
  for (size_t k = 0; k < path.size(); ++k) {
    const double t = 2.0 * static_cast<double>(k) / static_cast<double>(path.size() - 1) - 1.0;
    tube.scale.push_back(1.0 + 0.3 * std::pow(std::abs(t), 4.0));
  }
  const TriangleMesh grip = sweptTube(path, tube);
  a.add(grip);
  // The grip part is the bar between the cups, not its ends buried in them.
  const Eigen::AlignedBox3d g = grip.bounds();
  a.setPart("grip",
            Eigen::AlignedBox3d(
                Eigen::Vector3d(a.partBox("mouthpiece").max().x(), g.min().y(), g.min().z()),
                Eigen::Vector3d(a.partBox("earpiece").min().x(), g.max().y(), g.max().z())));
  return a.finish(std::move(name), "phone", std::move(role), std::move(description));
}

}  // namespace semgrasp::shapes
