#pragma once
// Step 2 of the planner: estimate the hand's current approach direction from depth views.
// The paper's method uses one view: k nearest entries by chi-squared, then Algorithm 1.
// SemGrasp adds, as options beside it:
//  - multi-view: further views taken after known hand motions (the eye-in-hand camera orbits the
//    vertical axis through the object's centre by dLon, or changes elevation by dLat, which a robot
//    knows from its own arm and the table's normal whatever the object's unknown heading). An
//    entry is scored by the summed chi-squared of every view against the entry shifted by that
//    motion, so views that look alike alone (the back of a mug) are told apart jointly.
//  - a weighted Algorithm 1 (see mostAgreedNeighbour).
//  - a gravity prior: objects rest upright on the table, and the arm knows the camera's elevation
//    above the table plane, so only entries whose latitude lies within a tolerance of that
//    elevation are candidates. The unknown left is the object's heading (longitude).
#include <vector>

#include "core/map/map_query.h"

namespace semgrasp {

struct ViewObservation {
  Feature feature;
  int dLatSteps = 0;  // this view's offset from the view being estimated, in map grid steps
  int dLonSteps = 0;
};

// How the views of a multi-view estimate are scored together at an entry:
//  - Summed: the sum of each view's chi-squared to the entry its motion reaches;
//  - Relative: each view's chi-squared first divided by that view's best over the candidates (the
//    entries the gravity prior admits, and that the motions keep on the map), so that every view
//    counts as much as the others whatever its own level of mismatch with the source. A view that
//    the source matches poorly everywhere (a part the source lacks, such as a drill's side
//    handle, in sight) has large distances to every entry, and summed it would outweigh the views
//    that do tell the entries apart.
enum class JointScore { Summed, Relative };

struct EstimatorParams {
  int k = 5;
  bool weightedVote = false;
  bool gravityPrior = false;
  double knownLatDeg = 0;          // with gravityPrior: the camera's elevation the arm reports
  double latToleranceDeg = 4.0;    // with gravityPrior: entries within this of knownLatDeg (or the nearest ring's, if further)
  // With gravityPrior: the estimate's latitude is knownLatDeg and the map gives only the heading
  // (the chosen entry's longitude). The window above still lets neighbouring rings match (a
  // target whose proportions differ from the source's may look most like the source from a ring
  // or two away), but the elevation itself is known, and the planner takes only the heading.
  bool knownElevation = false;
  JointScore joint = JointScore::Summed;
};

struct ApproachEstimate {
  ViewDirection direction;  // estimated approach direction of the first view (map frame)
  size_t entry = 0;         // the map entry chosen: its direction is `direction`'s, but for a known elevation
  std::vector<Neighbour> neighbours;
  size_t chosen = 0;        // position of `entry` in `neighbours`
};

// Throws Error when the first view holds no object pixel.
ApproachEstimate estimateApproach(const AffordanceMap& map, const std::vector<ViewObservation>& views,
                                  const EstimatorParams& params = {});

// Extra views as the command line gives them: "" (the paper's single view) or "dLon:20,-20" style
// lists of orbit offsets in degrees; each must be a multiple of the map's step.
std::vector<std::pair<int, int>> parseExtraViews(const std::string& spec, double stepDeg);

}  // namespace semgrasp
