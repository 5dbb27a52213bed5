// semgrasp build-map OBJECT -o MAP: render every sampled view of a source object and store its
// features as a semantic affordance map.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "core/common/error.h"
#include "core/common/thread_pool.h"
#include "core/map/map_io.h"

namespace semgrasp::cli {
namespace {

int run(const Args& args) {
  if (args.positionals().size() != 1) throw UsageError("build-map takes exactly one OBJECT (a bundled name or a mesh path)");
  const std::string out = args.required("output");
  const MapBuildParams params = mapBuildParams(args);
  const ObjectModel object = loadObject(args.positionals()[0], modelsDirFrom(args));
  AffordanceMap map;
  {
    ProgressBar bar("build-map " + object.info.name);
    map = buildMap(object, params, bar.callback());
  }
  saveMap(map, out);
  const int threads = resolveThreadCount(params.threads);
  std::printf("built map of %s (class %s, mesh %s, %zu triangles)\n", object.info.name.c_str(),
              object.info.objectClass.empty() ? "unknown" : object.info.objectClass.c_str(), object.contentHash().c_str(),
              object.mesh.triangles.size());
  std::printf("  %zu views (lat %g..%g, lon %g..%g, step %g deg), %dx%d px, fov %gx%g deg, %s renderer, %d threads\n",
              map.size(), params.sphere.latMinDeg, params.sphere.latMaxDeg, params.sphere.lonMinDeg, params.sphere.lonMaxDeg,
              params.sphere.stepDeg, params.camera.width, params.camera.height, params.camera.fovXDeg, params.camera.fovYDeg,
              map.meta.renderer.c_str(), threads);
  std::printf("  %.2f s (%.0f views/s) -> %s\n", map.meta.buildSeconds, static_cast<double>(map.size()) / map.meta.buildSeconds,
              out.c_str());
  if (args.has("json")) {
    writeJson(args.str("json"), {{"map", out},
                                 {"object", object.info.name},
                                 {"views", map.size()},
                                 {"seconds", map.meta.buildSeconds},
                                 {"views_per_second", static_cast<double>(map.size()) / map.meta.buildSeconds},
                                 {"resolution", params.camera.width},
                                 {"renderer", map.meta.renderer},
                                 {"threads", threads},
                                 {"metadata", toJson(map.meta)}});
  }
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{
    "build-map", "render a source object's view sphere into a semantic affordance map",
    {{Options{{"output", "MAP", "", "the map file to write", true}} + mapBuildOptions() +
          Options{{"json", "FILE", "", "write a summary of the build as JSON"}, modelsOption()},
      "OBJECT"}},
    "OBJECT: a bundled object name (semgrasp objects) or a mesh file (metres, canonical frame).",
    run});

}  // namespace
}  // namespace semgrasp::cli
