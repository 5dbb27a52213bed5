#pragma once
// Looking up a feature in a map: k nearest entries by chi-squared distance, and the paper's
// Algorithm 1 (the "most agreed" neighbour).
#include <vector>

#include "core/map/affordance_map.h"

namespace semgrasp {

struct Neighbour {
  size_t entry = 0;
  double distance = 0;  // chi-squared (summed over views for multi-view queries)
};

// Chi-squared distance of `feature` to every entry, in entry order.
std::vector<double> distancesToAll(const AffordanceMap& map, const Feature& feature);

// The k smallest of `distances` (ascending; ties by entry index); infinite distances never chosen.
std::vector<Neighbour> nearestOf(const std::vector<double>& distances, int k);
std::vector<Neighbour> nearestEntries(const AffordanceMap& map, const Feature& feature, int k);

// Algorithm 1: the neighbour whose summed angular distance to the other neighbours' directions
// is smallest. With `weighted`, each other neighbour m counts with weight d_min / d_m (its
// feature similarity), so a far, dissimilar neighbour sways the vote less. Returns the position
// in `neighbours`; ties go to the nearer (earlier) one.
size_t mostAgreedNeighbour(const AffordanceMap& map, const std::vector<Neighbour>& neighbours, bool weighted = false);

}  // namespace semgrasp
