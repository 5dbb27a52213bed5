// semgrasp demo: the headless main job. Builds (or reuses cached) maps of the bundled source
// objects and runs the approach-direction experiment on every bundled target of each class.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "core/common/error.h"
#include "core/map/map_io.h"

namespace semgrasp::cli {
namespace {
namespace fs = std::filesystem;

std::string defaultCacheDir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x != nullptr && *x != '\0') return std::string(x) + "/semgrasp/maps";
  if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0') return std::string(h) + "/.cache/semgrasp/maps";
  return "semgrasp-maps";
}

// A cached map is reused only if it was built from the same mesh with the same parameters.
AffordanceMap cachedMap(const ObjectModel& source, const MapBuildParams& params, const std::string& dir) {
  fs::create_directories(dir);
  const std::string path = dir + "/" + source.info.name + "." + source.contentHash + ".sgmap";
  if (fs::exists(path)) {
    try {
      AffordanceMap m = loadMap(path);
      const auto& s = m.meta.sphere;
      if (m.meta.objectHash == source.contentHash && s.stepDeg == params.sphere.stepDeg && s.latMinDeg == params.sphere.latMinDeg &&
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

int run(const Argv& argv) {
  const Args args(argv);
  auto known = kMapBuildOptions;
  known.insert({"cache", "json", "models", "methods", "trials", "yaw"});
  args.allowOnly(known);
  const std::string models = modelsDirFrom(args);
  const MapBuildParams params = mapBuildParams(args);
  const std::string cache = args.str("cache", defaultCacheDir());
  std::vector<std::string> methods;
  std::stringstream ms(args.str("methods", "paper,multiview+gravity,orbit"));
  for (std::string m; std::getline(ms, m, ',');) methods.push_back(m);
  for (const auto& m : methods) approachMethod(m, params.sphere.stepDeg);  // reject unknown names before any work
  const int trials = args.integer("trials", 2025);  // about a quarter: 11 whole rings; 0: all
  const double yaw = args.number("yaw", 0.0);

  std::vector<ObjectModel> objects;
  for (const auto& name : listObjects(models)) objects.push_back(loadObject(name, models));
  if (objects.empty()) throw Error("no bundled objects found under " + models + "/objects");
  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::string> table;
  for (const auto& source : objects) {
    if (source.info.role != "source") continue;
    const AffordanceMap map = cachedMap(source, params, cache);
    for (const auto& target : objects) {
      if (target.info.role != "target" || target.info.objectClass != source.info.objectClass) continue;
      std::string line;
      char buf[160];
      std::snprintf(buf, sizeof buf, "%-7s %-20s %-22s", source.info.objectClass.c_str(), source.info.name.c_str(), target.info.name.c_str());
      line = buf;
      for (const auto& m : methods) {
        ApproachEvalParams p = approachMethod(m, map.meta.sphere.stepDeg);
        p.threads = params.threads;
        p.renderer = params.renderer;
        p.yawDeg = yaw;
        p.maxTrials = static_cast<size_t>(std::max(0, trials));
        ApproachEvalResult r;
        {
          ProgressBar bar("eval " + target.info.name + " (" + m + ")");
          r = evaluateApproach(map, target, p, bar.callback());
        }
        std::snprintf(buf, sizeof buf, " | %5.1f %5.1f %6.2f", 100 * r.within10, 100 * r.within20, r.msPerQuery);
        line += buf;
        nlohmann::json row = toJson(r, false);
        row["class"] = source.info.objectClass;
        row["source"] = source.info.name;
        row["target"] = target.info.name;
        row["method"] = m;
        row["yaw_deg"] = yaw;
        rows.push_back(row);
      }
      std::printf("%s\n", line.c_str());
      table.push_back(line);
    }
  }
  std::printf("\napproach-direction accuracy (%% of trials with error under 10 / 20 deg; ms per query), yaw %g deg\n", yaw);
  std::string header = "class   source               target                ";
  for (const auto& m : methods) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " | %-18s", (m + " <10 <20 ms").c_str());
    header += buf;
  }
  std::printf("%s\n", header.c_str());
  for (const auto& l : table) std::printf("%s\n", l.c_str());
  if (args.has("json")) writeJson(args.str("json"), {{"rows", rows}, {"yaw_deg", yaw}, {"methods", methods}, {"cache", cache}});
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{
    "demo", "headless main job: maps of the bundled sources, approach accuracy on every bundled target",
    "semgrasp demo [--methods paper,multiview+gravity,orbit] [--trials 2025 (0: all 8100)] [--yaw DEG]\n"
    "              [--cache DIR] [--json FILE]\n"
    "              [map options as build-map: --step-deg --resolution --renderer --threads ...]\n"
    "  Maps are cached in --cache (default ~/.cache/semgrasp/maps) and rebuilt when the mesh or parameters change.",
    run});

}  // namespace
}  // namespace semgrasp::cli
