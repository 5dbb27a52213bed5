#include "core/grasp/grasp_picture.h"

#include <cstdio>

#include "core/common/figures.h"
#include "core/grasp/grasp_scene.h"

namespace semgrasp {

void saveGraspImage(const GraspWorld& world, const GraspOutcome& g, const std::string& path, int width, int height) {
  const Scene scene = graspScene(world, g.grasp.state, g.grasp.contacts, g.tactile);
  const Camera cam = frameScene(scene, graspViewDirection(scene), width, height);
  RgbImage img = renderScene(scene, cam);
  char line[160];
  std::snprintf(line, sizeof line, "EPS %s  VOL %.3g  CONTACTS %zu", fixedFigure(g.quality.epsilon, 4).c_str(), g.quality.volume,
                g.grasp.contacts.size());
  img.drawText(10, 10, line, 2, 20, 20, 20);
  img.savePng(path);
}

}  // namespace semgrasp
