// The paper's Discussion suggests surface normals for the shapes its feature confused (a thin
// concave mug, a fat handset). This experiment, run by hand, adds to each view's shape context a
// histogram of its surface normals and measures one-view accuracy with the two combined:
//   semgrasp_normals_experiment MAP TARGET [--trials N] [--kinect] [--gravity] [--baseline PX] [--models DIR]
// Normals come from the depth image: the cross product of a pixel's horizontal and vertical
// differences (back-projected) to the pixels --baseline away (default 1), where all four are on
// the surface within 1 cm per pixel of it; binned by the normal's azimuth about the viewing axis (8) and its tilt from the
// axis (4), as fractions of the pixels. The distance is chi2(shape context) + w chi2(normals).
// Prints, for each w, the share of trials under 10 and 20 degrees up to the target's symmetry.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/common/thread_pool.h"
#include "core/features/shape_context.h"
#include "core/map/approach_eval.h"
#include "core/map/map_io.h"
#include "core/map/map_query.h"
#include "core/mesh/turn_symmetry.h"
#include "core/render/sensor_noise.h"

using namespace semgrasp;

namespace {

constexpr int kAzimuth = 8, kTilt = 4;
int gBaseline = 1;  // pixels to each side the normal's differences span (--baseline)

Feature normalHistogram(const DepthImage& img) {
  Feature h(kAzimuth * kTilt, 0.0f);
  double count = 0;
  const int w = img.camera.width, ht = img.camera.height;
  const int b = gBaseline;
  for (int v = b; v + b < ht; ++v)
    for (int u = b; u + b < w; ++u) {
      if (!img.hit(u, v)) continue;
      const float z = img.at(u, v);
      bool ok = true;
      for (const auto& [du, dv] : {std::pair{b, 0}, {-b, 0}, {0, b}, {0, -b}})
        ok = ok && img.hit(u + du, v + dv) && std::abs(img.at(u + du, v + dv) - z) < 0.01f * static_cast<float>(b);
      if (!ok) continue;
      Eigen::Vector3d n = (img.point(u + b, v) - img.point(u - b, v)).cross(img.point(u, v + b) - img.point(u, v - b));
      if (n.norm() < 1e-12) continue;
      n.normalize();
      if (n.z() > 0) n = -n;  // toward the camera
      const double az = std::atan2(n.y(), n.x()) + M_PI, tilt = std::acos(std::clamp(-n.z(), -1.0, 1.0));
      const int a = std::min(kAzimuth - 1, static_cast<int>(az / (2 * M_PI) * kAzimuth));
      const int t = std::min(kTilt - 1, static_cast<int>(tilt / (M_PI / 2) * kTilt));
      h[static_cast<size_t>(a * kTilt + t)] += 1.0f;
      count += 1;
    }
  if (count > 0)
    for (float& x : h) x = static_cast<float>(static_cast<double>(x) / count);
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s MAP TARGET [--trials N] [--kinect] [--gravity] [--baseline PX] [--models DIR]\n", argv[0]);
    return 2;
  }
  size_t trials = 2025;
  bool kinect = false, gravity = false;
  std::string models = SEMGRASP_MODEL_DIR;
  for (int i = 3; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--trials") && i + 1 < argc) trials = std::stoul(argv[++i]);
    else if (!std::strcmp(argv[i], "--kinect")) kinect = true;
    else if (!std::strcmp(argv[i], "--gravity")) gravity = true;
    else if (!std::strcmp(argv[i], "--models") && i + 1 < argc) models = argv[++i];
    else if (!std::strcmp(argv[i], "--baseline") && i + 1 < argc) gBaseline = std::stoi(argv[++i]);
  }
  const AffordanceMap map = loadMap(argv[1]);
  const ObjectModel source = loadObject(map.meta.objectName, models), target = loadObject(argv[2], models);
  const int order = turnSymmetryOrder(target.mesh);
  std::vector<Feature> entryNormals(map.size());
  {
    auto r = makeDepthRenderer(RendererKind::Embree, source.mesh);
    for (size_t e = 0; e < map.size(); ++e) entryNormals[e] = normalHistogram(renderView(*r, source.mesh, map.entries[e].direction, map.meta.camera));
  }
  const std::vector<ViewDirection> dirs = trialSubset(sampleViewSphere(map.meta.sphere), trials);
  const std::vector<double> weights{0.0, 0.25, 0.5, 1.0, 2.0, 4.0};
  std::vector<std::vector<double>> errors(weights.size(), std::vector<double>(dirs.size()));
  SensorNoise noise;
  noise.on = kinect;
  const int threads = resolveThreadCount(0);
  std::vector<std::unique_ptr<DepthRenderer>> renderers(static_cast<size_t>(threads));
  for (auto& r : renderers) r = makeDepthRenderer(RendererKind::Embree, target.mesh);
  parallelFor(dirs.size(), threads, [&](size_t i, int worker) {
    const DepthImage img = withSensorNoise(renderView(*renderers[static_cast<size_t>(worker)], target.mesh, dirs[i], map.meta.camera), noise, i);
    const Feature sc = shapeContext(img, map.meta.feature), nh = normalHistogram(img);
    const std::vector<double> dsc = distancesToAll(map, sc);
    for (size_t w = 0; w < weights.size(); ++w) {
      std::vector<double> d(map.size());
      for (size_t e = 0; e < map.size(); ++e) {
        d[e] = dsc[e] + weights[w] * chi2Distance(nh.data(), entryNormals[e].data(), static_cast<int>(nh.size()));
        if (gravity && std::abs(map.entries[e].direction.latDeg - dirs[i].latDeg) > 4.0 + 1e-9) d[e] = std::numeric_limits<double>::infinity();
      }
      const std::vector<Neighbour> nb = nearestOf(d, 5);
      const ViewDirection est = map.entries[nb[mostAgreedNeighbour(map, nb)].entry].direction;
      errors[w][i] = angleUpToTurnsDeg(est.unit(), dirs[i].unit(), order);
    }
  });
  std::printf("%s -> %s, %zu trials, one view%s%s, symmetry order %d\n", map.meta.objectName.c_str(), target.info.name.c_str(), dirs.size(),
              gravity ? " + gravity (+-4 deg)" : "", kinect ? ", Kinect at 0.8 m" : "", order);
  for (size_t w = 0; w < weights.size(); ++w) {
    const ApproachAccuracy a = accuracyOf(errors[w]);
    std::printf("  w %-5g %5.1f %5.1f\n", weights[w], 100 * a.within10, 100 * a.within20);
  }
  return 0;
}
