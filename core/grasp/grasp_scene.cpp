#include "core/grasp/grasp_scene.h"

#include <algorithm>
#include <cmath>

namespace semgrasp {

Scene graspScene(const GraspWorld& world, const HandState& state, const std::vector<Contact>& contacts,
                 const std::vector<double>& tactile) {
  const HandModel& hand = world.hand();
  Scene scene;
  scene.drawGroundGrid = world.options().table;
  SceneMesh obj;
  obj.mesh = &world.object().mesh();
  obj.colour = {0.85f, 0.78f, 0.62f};
  obj.opacity = 0.55f;  // see the fingers behind the object
  const auto poses = hand.linkPoses(state);
  for (size_t l = 0; l < poses.size(); ++l) {
    if (hand.links()[l].mesh.empty()) continue;
    SceneMesh m;
    m.mesh = &hand.links()[l].mesh;
    m.pose = poses[l];
    m.colour = l == 0 ? Eigen::Vector3f(0.35f, 0.38f, 0.45f) : Eigen::Vector3f(0.25f, 0.42f, 0.75f);
    scene.meshes.push_back(m);
  }
  scene.meshes.push_back(obj);  // last: blended over the hand
  for (const Contact& c : contacts) {
    scene.spheres.push_back({c.position, 0.0025, {0.9f, 0.05f, 0.05f}});
    scene.segments.push_back({c.position - 0.02 * c.normal, c.position, 0.0008, {0.9f, 0.1f, 0.1f}});
  }
  double maxF = 0.0;
  for (double f : tactile) maxF = std::max(maxF, f);
  for (size_t i = 0; i < hand.tactileCells().size() && i < tactile.size(); ++i) {
    const TactileCell& cell = hand.tactileCells()[i];
    const Eigen::Isometry3d& pose = poses[static_cast<size_t>(cell.link)];
    const Eigen::Vector3d p = pose * (cell.centre + 0.0008 * cell.normal);
    const float s = maxF > 0 ? static_cast<float>(tactile[i] / maxF) : 0.0f;
    const Eigen::Vector3f col = tactile[i] > 0 ? Eigen::Vector3f(1.0f, 0.9f * (1.0f - s), 0.0f)
                                               : Eigen::Vector3f(0.55f, 0.55f, 0.55f);
    scene.spheres.push_back({p, 0.35 * std::min(cell.width, cell.height), col});
  }
  return scene;
}

Eigen::Vector3d graspViewDirection(const Scene& scene) {
  // Eight azimuths, 35 degrees up: keep the one that shows the most contact and pressed-cell
  // pixels (red and yellow), rendered small. Ties keep the first, so the choice is deterministic.
  Eigen::Vector3d best(1, 0, 0.7);
  long bestScore = -1;
  for (int k = 0; k < 8; ++k) {
    const double az = k * M_PI / 4 + M_PI / 8;
    const Eigen::Vector3d dir(std::cos(az) * std::cos(0.61), std::sin(az) * std::cos(0.61), std::sin(0.61));
    const SceneImage img = renderScenePixels(scene, frameScene(scene, dir, 160, 120));
    long score = 0;
    for (size_t i = 0; i + 2 < img.rgb.size(); i += 3) {
      const int r = img.rgb[i], g = img.rgb[i + 1], b = img.rgb[i + 2];
      if (r > 180 && b < 90 && (g < 90 || g > 120)) ++score;
    }
    if (score > bestScore) {
      bestScore = score;
      best = dir;
    }
  }
  return best;
}

}  // namespace semgrasp
