#include "tools/shapes/drill_builder.h"

#include <cmath>

#include "tools/shapes/mesh_ops.h"
#include "tools/shapes/primitives.h"
#include "tools/shapes/tube.h"

namespace semgrasp::shapes {
namespace {

// Chuck about +z from z = 0: a collar, then the jaw sleeve tapering to the nose.
TriangleMesh chuck(double r, double len) {
  const std::vector<Eigen::Vector2d> prof{
      {0, 0},          {r, 0},  {r, 0.26 * len}, {0.9 * r, 0.3 * len}, {0.8 * r, 0.87 * len},
      {0.52 * r, len}, {0, len}};
  return lathe(prof, 48);
}

}  // namespace

GeneratedObject buildDrill(const DrillParams& p, std::string name, std::string role,
                           std::string description) {
  ObjectAssembler a;
  const Eigen::Vector3d bs = p.batterySize;
  a.add(transformed(roundedBox(bs, 0.008, 4), translation({p.batteryX, 0, 0.5 * bs.z()})),
        "battery");
  const Eigen::Vector3d body = p.bodySize;
  const double bodyZ = p.bodyBottomZ + 0.5 * body.z();
  a.add(transformed(roundedBox(body, 0.018, 5), translation({p.bodyX, 0, bodyZ})), "body");
  // Grip: from inside the battery to inside the housing, slightly waisted for the fingers.
  const double z0 = 0.7 * bs.z(), z1 = p.bodyBottomZ + 0.3 * body.z();
  std::vector<Eigen::Vector3d> path;
  TubeOptions grip;
  grip.radiusN = p.gripHalfX;  // N = x (the hint), B = T x N = y
  grip.radiusB = p.gripHalfY;
  grip.sides = 40;
  grip.normalHint = Eigen::Vector3d::UnitX();
  for (int k = 0; k <= 24; ++k) {
    const double t = k / 24.0;
    path.emplace_back(p.gripBottomX + (p.gripTopX - p.gripBottomX) * t, 0, z0 + (z1 - z0) * t);
    grip.scale.push_back(1.0 - 0.08 * std::sin(M_PI * t));
  }
  const TriangleMesh gripMesh = sweptTube(path, grip);
  a.add(gripMesh);
  // The grip part is the exposed stretch between battery and housing.
  Eigen::AlignedBox3d g = gripMesh.bounds();
  g.min().z() = bs.z();
  g.max().z() = p.bodyBottomZ;
  a.setPart("grip", g);
  // Trigger in front of the top of the grip.
  a.add(transformed(roundedBox({0.016, 0.012, 0.022}, 0.004, 3),
                    translation({p.gripTopX + p.gripHalfX + 0.004, 0, p.bodyBottomZ - 0.012})));
  // Chuck and bit along +x, the collar sunk a few millimetres into the housing front.
  const double front = p.bodyX + 0.5 * body.x() - 0.004;
  const Eigen::Isometry3d alongX =
      translation({front, 0, bodyZ}) * rotation(Eigen::Vector3d::UnitY(), 0.5 * M_PI);
  a.add(transformed(chuck(p.chuckRadius, p.chuckLength), alongX), "chuck");
  a.add(transformed(cylinder(p.bitRadius, p.bitLength + 0.004, 24),
                    alongX * translation({0, 0, p.chuckLength - 0.004})),
        "chuck");
  return a.finish(std::move(name), "drill", std::move(role), std::move(description));
}

}  // namespace semgrasp::shapes
