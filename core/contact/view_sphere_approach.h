#pragma once
// A pre-grasp from outside the object: the palm on the view sphere around an aim point (the frame
// of wristOnViewSphere), the joints set, then the hand moved in along its approach axis (+z) until
// it touches. The planner's sweep and the app's "place hand" call it; `semgrasp grasp --approach`
// takes its default start distance from it and moves in the same way (runGrasp).
#include <Eigen/Geometry>

#include "core/contact/grasp_world.h"
#include "core/geometry/view_sphere.h"

namespace semgrasp {

// The palm starts this far outside the object's bounding sphere (metres), so the open hand starts
// clear of the object (the test checks it from five directions on the mug) and then moves in.
constexpr double kApproachClearM = 0.12;

// The palm's start distance from `aim` (metres): the bounding sphere's radius, plus
// kApproachClearM, plus how far `aim` is from the box centre.
double approachStartDistance(const Eigen::AlignedBox3d& objectBounds, const Eigen::Vector3d& aim);

struct ViewSphereApproach {
  ViewDirection direction;                           // where the palm comes from
  Eigen::Vector3d aim = Eigen::Vector3d::Zero();     // object frame: the approach axis passes through it
  double rollRad = 0.0;                              // about the approach axis
  double distance = 0.0;                             // of the palm from `aim` at the start, metres
};

// The hand with its palm placed as `a` says and its DOFs at `dofs`, then moved in along +z until a
// link is within `gap` of the object, or it has travelled a.distance. `touched` says which.
HandState approachFromViewSphere(const GraspWorld& world, const ViewSphereApproach& a, const Eigen::VectorXd& dofs,
                                 double gap, bool* touched = nullptr);

}  // namespace semgrasp
