#include "tests/support/test_support.h"

#include "core/geometry/view_sphere.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace semgrasp::test {
namespace fs = std::filesystem;

std::shared_ptr<const HandModel> barrett() {
  static const auto hand = HandModel::loadDefault();
  return hand;
}

Contact contactOn(const char* link, const Eigen::Vector3d& p) {
  Contact c;
  c.link = barrett()->linkIndex(link);
  c.linkName = link;
  c.position = p;
  return c;
}

std::string modelsDir() { return SEMGRASP_MODEL_DIR; }
std::string dataDir() { return SEMGRASP_TEST_DATA_DIR; }
bool reducedSizes() {
  const char* v = std::getenv("SEMGRASP_TEST_REDUCED");
  return v != nullptr && *v != '\0' && std::string(v) != "0";
}
std::string outputDir() {
  fs::create_directories(SEMGRASP_TEST_OUTPUT_DIR);
  return SEMGRASP_TEST_OUTPUT_DIR;
}

std::string tempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("semgrasp-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

TriangleMesh boxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  }
  // Two triangles per face, counter-clockwise seen from outside.
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.emplace_back(t[0], t[1], t[2]);
  return m;
}

ObjectModel boxObject() {
  ObjectModel box;
  box.info.name = "box";
  box.info.objectClass = "test";
  box.mesh = boxMesh({-0.04, -0.02, 0}, {0.04, 0.02, 0.1});
  return box;
}

GraspRecord placedGrasp(const std::string& label, const ViewDirection& at) {
  GraspRecord g;
  g.label = label;
  g.placement = MapPlacement{at, StoredPose{}};
  return g;
}

AffordanceMap oneHotMap(double stepDeg, double latMaxDeg) {
  AffordanceMap m;
  m.meta.sphere.stepDeg = stepDeg;
  m.meta.sphere.latMaxDeg = latMaxDeg;
  m.meta.sphere.lonMaxDeg = 360 - stepDeg;
  const auto dirs = sampleViewSphere(m.meta.sphere);
  m.meta.feature = {static_cast<int>(dirs.size()), 1, 1};
  m.features.assign(dirs.size() * dirs.size(), 0.0f);
  for (size_t i = 0; i < dirs.size(); ++i) {
    m.entries.push_back({dirs[i], {}});
    m.features[i * dirs.size() + i] = 1.0f;
  }
  m.prepareSearch();
  return m;
}

}  // namespace semgrasp::test
