#include "core/map/map_builder.h"

#include <chrono>
#include <memory>

#include "core/common/error.h"
#include "core/common/program_info.h"
#include "core/common/thread_pool.h"

namespace semgrasp {

AffordanceMap buildMap(const ObjectModel& object, const MapBuildParams& params, const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  AffordanceMap map;
  map.meta.objectName = object.info.name;
  map.meta.objectClass = object.info.objectClass;
  map.meta.objectHash = object.contentHash();
  map.meta.sphere = params.sphere;
  map.meta.camera = params.camera;
  map.meta.feature = params.feature;
  map.meta.renderer = rendererName(params.renderer);
  map.meta.programVersion = programVersion();
  map.meta.createdUtc = utcTimestamp();

  const auto dirs = sampleViewSphere(params.sphere);
  const int dim = params.feature.size();
  map.entries.resize(dirs.size());
  map.features.assign(dirs.size() * static_cast<size_t>(dim), 0.0f);
  const int threads = std::min(resolveThreadCount(params.threads), static_cast<int>(std::max<size_t>(1, dirs.size())));
  // One renderer per worker: OSMesa contexts are per thread, and Embree scenes are cheap.
  std::vector<std::unique_ptr<DepthRenderer>> renderers(static_cast<size_t>(threads));
  for (auto& r : renderers) r = makeDepthRenderer(params.renderer, object.mesh);
  const Eigen::AlignedBox3d bounds = object.mesh.bounds();
  parallelFor(
      dirs.size(), threads,
      [&](size_t i, int worker) {
        map.entries[i].direction = dirs[i];
        const DepthImage img = renderers[static_cast<size_t>(worker)]->render(viewCamera(bounds, dirs[i], params.camera));
        const Feature f = shapeContext(img, params.feature);
        std::copy(f.begin(), f.end(), map.features.begin() + static_cast<std::ptrdiff_t>(i * static_cast<size_t>(dim)));
      },
      progress);
  map.prepareSearch();
  map.meta.buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return map;
}

}  // namespace semgrasp
