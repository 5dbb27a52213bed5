#pragma once
// A grasp as a picture: the object, the hand links, contacts (red spheres with their normals),
// and the tactile cells (small discs: grey when idle, yellow to red with the reading).
#include "core/grasp/grasp_outcome.h"
#include "core/render/scene_renderer.h"

namespace semgrasp {

// The scene holds pointers into `world` (object and link meshes): keep it alive while rendering.
Scene graspScene(const GraspWorld& world, const HandState& state, const std::vector<Contact>& contacts,
                 const std::vector<double>& tactile);

// A viewpoint that shows the grasp: of eight directions around it, 35 degrees up, the one that
// shows most of the contacts and pressed cells.
Eigen::Vector3d graspViewDirection(const Scene& scene);

}  // namespace semgrasp
