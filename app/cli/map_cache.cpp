#include "app/cli/map_cache.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/cli/output.h"
#include "core/common/error.h"
#include "core/map/map_io.h"
#include "core/map/map_source.h"

namespace semgrasp::cli {
namespace fs = std::filesystem;

std::string defaultMapCacheDir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x != nullptr && *x != '\0') return std::string(x) + "/semgrasp/maps";
  if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0') return std::string(h) + "/.cache/semgrasp/maps";
  return "semgrasp-maps";
}

AffordanceMap cachedMap(const ObjectModel& source, const MapBuildParams& params, const std::string& dir) {
  fs::create_directories(dir);
  const std::string path = dir + "/" + source.info.name + "." + source.contentHash() + ".sgmap";
  if (fs::exists(path)) {
    try {
      AffordanceMap m = loadMap(path);
      const auto& s = m.meta.sphere;
      if (builtOn(m.meta, source) && s.stepDeg == params.sphere.stepDeg && s.latMinDeg == params.sphere.latMinDeg &&
          s.latMaxDeg == params.sphere.latMaxDeg && s.lonMaxDeg == params.sphere.lonMaxDeg &&
          m.meta.camera.width == params.camera.width && m.meta.camera.fovXDeg == params.camera.fovXDeg &&
          m.meta.camera.fovYDeg == params.camera.fovYDeg) {
        std::printf("map of %-20s cached: %s\n", source.info.name.c_str(), path.c_str());
        return m;
      }
    } catch (const Error& e) {
      std::fprintf(stderr, "warning: ignoring cached map (%s); rebuilding\n", e.what());
    }
  }
  AffordanceMap m;
  {
    ProgressBar bar("build-map " + source.info.name);
    m = buildMap(source, params, bar.callback());
  }
  saveMap(m, path);
  std::printf("map of %-20s built in %.1f s: %s\n", source.info.name.c_str(), m.meta.buildSeconds, path.c_str());
  return m;
}

}  // namespace semgrasp::cli
