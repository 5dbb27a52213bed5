#pragma once
// The one pre-grasp: where the palm starts, the hand's DOFs there, and the guarded move in along
// the approach axis (the palm's +z) that ends a link `gap` from the object. The app's "place
// hand", `semgrasp grasp --approach`, the ceiling's sweep, the planner's exemplar start and the
// robustness re-executions all make their start from one, so the gap and the clearance are
// these constants and nobody's literals.
#include <Eigen/Geometry>

#include "core/contact/grasp_world.h"
#include "core/geometry/view_sphere.h"

namespace semgrasp {

// A guarded move stops when a link comes this close to the object or the table (metres): it has
// touched. The contacts of a closed grasp are the link points within 1 mm (auto_grasp.h).
constexpr double kContactGapM = 0.5e-3;

// A palm on the view sphere starts this far outside the object's bounding sphere (metres), so the
// open hand starts clear of the object (a test checks it from five directions on the mug).
constexpr double kApproachClearM = 0.12;

// The palm's start distance from `aim` on the view sphere (metres): the bounding sphere's radius,
// plus kApproachClearM, plus how far `aim` is from the box centre.
double approachStartDistance(const Eigen::AlignedBox3d& objectBounds, const Eigen::Vector3d& aim);

struct PregraspSpec {
  // The hand's root link at the start (object frame); the palm is wrist * palm_offset. Kept as the
  // wrist, not the palm, so that every start is computed as it was before there was one spec.
  Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
  Eigen::VectorXd dofs;        // the hand's DOFs at the start; empty: every DOF 0 (open, unspread)
  double travel = 0.0;         // the guarded move goes at most this far in along +z (0: no move)
  double gap = kContactGapM;   // ... and stops this close

  // The palm on the view sphere round `aim`: coming from `direction`, `distance` from the aim
  // (approachStartDistance starts it clear of the object), rolled `rollRad` about the approach
  // (the frame of wristOnViewSphere), moving in as far as it started out.
  static PregraspSpec onViewSphere(const HandModel& hand, const ViewDirection& direction, const Eigen::Vector3d& aim,
                                   double rollRad, double distance, Eigen::VectorXd dofs);

  // A palm pose backed off `back` along its approach, moving in again as far and `beyond` more:
  // re-placing a grasp, or an exemplar on a target.
  static PregraspSpec backedOff(const HandModel& hand, const Eigen::Isometry3d& palmAtGrasp, double back, double beyond,
                                Eigen::VectorXd dofs);

  // The hand at the start, before any move (InvalidArgument for DOFs of the wrong count).
  HandState start(const HandModel& hand) const;

  // The hand moved in to contact (or as far as `travel` goes); `touched` says which.
  HandState moveIn(const GraspWorld& world, bool* touched = nullptr) const;
};

}  // namespace semgrasp
