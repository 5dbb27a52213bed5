#pragma once
// Procedural door handles. Canonical handle frame: the door surface is the table plane z = 0,
// the mounting (rose or plates) on it, the bar held above it parallel to the door along x; a
// lever has its pivot at the -x end and its free end toward +x.
// Parts: base, grip (the whole graspable bar), grip_mid (middle third of the grip along x).
#include "tools/shapes/generated_object.h"

namespace semgrasp::shapes {

// A pull bar on two standoffs, each on a round mounting plate.
struct BarHandleParams {
  double barLength = 0.15;
  double barRadius = 0.0095;
  double barHeight = 0.05;    // bar axis above the door
  double postSpacing = 0.11;  // between the standoff axes
  double postRadius = 0.007;
  double plateRadius = 0.014;
  double plateThickness = 0.006;
  // A cabinet pull on one backplate: both standoffs stand on a rounded plate this long (along x)
  // and wide instead of on round plates; 0: round plates.
  double backplateLength = 0.0;
  double backplateWidth = 0.0;
};

// A round knob on a short neck on a rose: what a hand grasps is a mushroom, not a bar, and it
// has no long axis (its grip is the head, and so is its grip_mid: the whole head is its middle).
struct KnobHandleParams {
  double roseRadius = 0.028;
  double roseThickness = 0.008;
  double neckRadius = 0.009;
  double neckLength = 0.028;   // from the rose's face to the head
  double headRadius = 0.028;   // the head's widest radius
  double headHeight = 0.03;    // the head's depth along the door's normal
};

// A lever on a round rose: a neck standing off the door at the pivot and an arm with a
// rounded-rectangle cross-section reaching toward +x, its tip curling toward the door.
struct LeverHandleParams {
  double roseRadius = 0.03;
  double roseThickness = 0.011;
  double neckRadius = 0.01;
  double armHeight = 0.062;         // arm axis above the door
  double armLength = 0.135;         // pivot axis to the tip of the arm's centre line
  double armHalfWidth = 0.011;      // along y (the face seen from the front)
  double armHalfThickness = 0.006;  // along z
  double tipDrop = 0.016;           // how far the tip curls toward the door
};

GeneratedObject buildBarHandle(const BarHandleParams& p, std::string name, std::string role,
                               std::string description);
GeneratedObject buildKnobHandle(const KnobHandleParams& p, std::string name, std::string role,
                                std::string description);
GeneratedObject buildLeverHandle(const LeverHandleParams& p, std::string name, std::string role,
                                 std::string description);

// grip_mid: the middle third of `grip` along x (shared with the hand-written real handle).
Eigen::AlignedBox3d middleThirdAlongX(const Eigen::AlignedBox3d& grip);

}  // namespace semgrasp::shapes
