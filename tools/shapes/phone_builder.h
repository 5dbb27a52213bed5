#pragma once
// Procedural telephone handsets (the classic dog-bone shape): an earpiece cup and a
// mouthpiece cup joined by a grip. Canonical phone frame: lying on its back, long axis along x,
// earpiece toward +x, the cup faces up (+z). Parts: earpiece, mouthpiece, grip.
#include "tools/shapes/generated_object.h"

namespace semgrasp::shapes {

// One cup, a body of revolution about the vertical: narrow foot, flaring side, rounded rim,
// and a shallow dish in the face (where the ear or the mouth goes).
struct CupParams {
  double radius = 0.027;      // at the rim
  double footRadius = 0.017;  // where it rests on the table
  double height = 0.036;
  double dishDepth = 0.006;
  double tiltDeg = 8.0;  // face leaning outward (away from the grip)
};

struct PhoneParams {
  CupParams ear, mouth;
  double cupDistance = 0.15;         // between the cup axes (m)
  double gripHalfWidth = 0.015;      // across the handset (y)
  double gripHalfThickness = 0.011;  // vertical (z)
  double gripLift = 0.003;           // clearance under the grip's middle
  double gripSag = 0.002;            // how much lower the middle is than the ends
};

GeneratedObject buildPhone(const PhoneParams& p, std::string name, std::string role,
                           std::string description);

}  // namespace semgrasp::shapes
