#pragma once
// A procedural compact pistol drill. Canonical drill frame: standing upright on its battery on
// z = 0, grip roughly vertical, chuck and bit toward +x. Parts: battery, grip, body, chuck.
#include "tools/shapes/generated_object.h"

namespace semgrasp::shapes {

struct DrillParams {
  Eigen::Vector3d batterySize{0.105, 0.072, 0.042};
  double batteryX = 0.002;                         // battery centre along x
  double gripBottomX = -0.008, gripTopX = -0.016;  // grip axis leans back a little
  double gripHalfX = 0.019, gripHalfY = 0.016;     // elliptic grip cross-section
  Eigen::Vector3d bodySize{0.115, 0.058, 0.07};    // motor housing
  double bodyX = -0.004;
  double bodyBottomZ = 0.13;
  double chuckRadius = 0.021, chuckLength = 0.046, bitLength = 0.03, bitRadius = 0.003;
};

GeneratedObject buildDrill(const DrillParams& p, std::string name, std::string role,
                           std::string description);

}  // namespace semgrasp::shapes
