// semgrasp eval-approach: the paper's Fig. 12 experiment on one source map and one target.
#include <cmath>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "core/common/error.h"
#include "core/common/thread_pool.h"
#include "core/common/bar_chart.h"
#include "core/map/map_io.h"
#include "core/mesh/turn_symmetry.h"

namespace semgrasp::cli {
namespace {

void savePlot(const ApproachEvalResult& r, const std::string& title, const std::string& path) {
  BarChart c;
  c.title = title;
  c.valueSuffix = "%";
  const double n = static_cast<double>(std::max<size_t>(1, r.trials.size()));
  for (size_t b = 0; b < r.histogram.size(); ++b) {
    c.values.push_back(100.0 * r.histogram[b] / n);
    c.labels.push_back(std::to_string(b * 10) + "-" + std::to_string(b * 10 + 10));
  }
  drawBarChart(c).savePng(path);
}

int run(const Args& args) {
  const std::string mapPath = args.required("map");
  const AffordanceMap map = loadMap(mapPath);
  const ObjectModel target = loadObject(args.required("target"), modelsDirFrom(args));
  ApproachEvalParams params = approachParams(args, map);
  params.yawDeg = args.number("yaw", 0.0);
  params.threads = args.integer("threads", 0);
  const int trials = args.integer("trials", 0);
  if (trials < 0) throw InvalidArgument("--trials must be 0 (all directions) or positive");
  params.maxTrials = static_cast<size_t>(trials);
  params.farSensor.distanceM = args.number("sensor-distance", 0.0);
  if (!(params.farSensor.distanceM >= 0)) throw InvalidArgument("--sensor-distance must be 0 (the map's camera) or a distance in metres");
  params.farSensor.pixelsPerRad = args.number("sensor-fx", kKinectPixelsPerRad);
  if (params.farSensor.distanceM > 0 && params.noise.on) params.noise.distanceM = params.farSensor.distanceM;
  ApproachEvalResult r;
  {
    ProgressBar bar("eval-approach " + target.info.name);
    r = evaluateApproach(map, target, params, bar.callback());
  }
  std::printf("eval-approach: map %s (source %s) -> target %s, yaw %g deg, %s\n", mapPath.c_str(),
              map.meta.objectName.c_str(), target.info.name.c_str(), params.yawDeg,
              describeMethod(params, map.meta.sphere.stepDeg).c_str());
  if (params.farSensor.distanceM > 0)
    std::printf("  views as a sensor %g m from the object's centre sees them (%.0f px per radian), read as estimate --depth reads a frame\n",
                params.farSensor.distanceM, params.farSensor.pixelsPerRad);
  std::printf("  %zu trials: %.1f %% under 10 deg, %.1f %% under 20 deg, mean error %.1f deg\n", r.trials.size(),
              100 * r.within10, 100 * r.within20, r.meanErrorDeg);
  std::printf("  error histogram (10 deg brackets):");
  for (const int h : r.histogram) std::printf(" %d", h);
  if (r.symmetryOrder >= kAnyTurnOrder)
    std::printf("\n  up to the target's symmetry (a body of revolution: every heading is right, the error is the latitude's): "
                "%.1f %% under 10 deg, %.1f %% under 20 deg, mean error %.1f deg",
                100 * r.upToSymmetry.within10, 100 * r.upToSymmetry.within20, r.upToSymmetry.meanErrorDeg);
  else if (r.symmetryOrder > 1)
    std::printf("\n  up to the target's symmetry (it looks the same after a %s about the vertical: %d correct "
                "directions): %.1f %% under 10 deg, %.1f %% under 20 deg, mean error %.1f deg",
                r.symmetryOrder == 2 ? "half turn" : ("turn of 360/" + std::to_string(r.symmetryOrder) + " deg").c_str(), r.symmetryOrder,
                100 * r.upToSymmetry.within10, 100 * r.upToSymmetry.within20, r.upToSymmetry.meanErrorDeg);
  else
    std::printf("\n  the target has no turn symmetry about the vertical: the plain error is the only one");
  std::printf("\n  %.3f ms per query (feature + search + vote), %.3f ms per depth view, %.1f s total\n", r.msPerQuery,
              r.msPerRender, r.seconds);
  if (args.has("plot")) {
    char title[160];
    std::snprintf(title, sizeof title, "%s -> %s: %.0f%% <10, %.0f%% <20 deg", map.meta.objectName.c_str(), target.info.name.c_str(),
                  100 * r.within10, 100 * r.within20);
    savePlot(r, title, args.str("plot"));
    std::printf("  histogram plot -> %s\n", args.str("plot").c_str());
  }
  if (args.has("json")) {
    nlohmann::json j = toJson(r, args.str("per-trial", "no") == "yes");
    j["target"] = target.info.name;
    j["map"] = mapPath;
    j["source"] = map.meta.objectName;
    j["yaw_deg"] = params.yawDeg;
    j["k"] = params.estimator.k;
    j["method"] = describeMethod(params, map.meta.sphere.stepDeg);
    j["sensor_distance_m"] = params.farSensor.distanceM;
    if (params.farSensor.distanceM > 0) j["sensor_px_per_rad"] = params.farSensor.pixelsPerRad;
    writeJson(args.str("json"), j);
  }
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{
    "eval-approach", "approach-direction accuracy on a target over every sampled view (paper Fig. 12)",
    {{Options{{"map", "MAP", "", "the source object's map", true},
              {"target", "OBJECT", "", "the object viewed", true},
              {"yaw", "DEG", "0", "turn of the target about +z"}} +
      approachOptions() +
      Options{{"sensor-distance", "M", "0",
               "view from a sensor this far from the object's centre, read as estimate --depth reads its frame; "
               "the noise is read there (0: the map's camera)"},
              Option("sensor-fx", "PX", numberText(std::round(kKinectPixelsPerRad)) + " (a Kinect v1)", "its focal length in pixels").under("sensor-distance")} +
      Options{{"trials", "N", "0", "this many of the map's directions, spread evenly (0: all)"},
              {"plot", "PNG", "", "the error histogram as a bar chart"},
              {"json", "FILE", "", "write the accuracy and the histogram as JSON"},
              Option("per-trial", "yes", "no", "also write every trial").under("json"),
              threadsOption(),
              modelsOption()}}},
    "Error = angle between the estimated and the true approach direction in the target's frame.\n"
    "--method: paper (default), weighted, multiview, gravity, multiview+gravity, three-views, orbit (docs/method.md).",
    run});

}  // namespace
}  // namespace semgrasp::cli
