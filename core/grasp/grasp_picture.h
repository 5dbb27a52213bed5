#pragma once
// A grasp drawn to a PNG (hand, object, contacts, tactile cells, and its quality written in the
// corner) with the offscreen renderer: no X server. What `grasp --image`, plans and reports show.
#include <string>

#include "core/grasp/grasp_outcome.h"

namespace semgrasp {

void saveGraspImage(const GraspWorld& world, const GraspOutcome& g, const std::string& path, int width = 900,
                    int height = 700);

}  // namespace semgrasp
