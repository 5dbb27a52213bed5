// semgrasp estimate: view a target from one direction and estimate the approach direction.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/frame_io.h"
#include "app/cli/output.h"
#include "core/common/error.h"
#include "core/common/thread_pool.h"
#include "core/map/frame_estimate.h"
#include "core/map/map_io.h"
#include "core/mesh/turn_symmetry.h"

namespace semgrasp::cli {
namespace {

nlohmann::json neighboursJson(const AffordanceMap& map, const ApproachEstimate& est) {
  nlohmann::json nb = nlohmann::json::array();
  for (const auto& n : est.neighbours)
    nb.push_back({{"lat_deg", map.entries[n.entry].direction.latDeg}, {"lon_deg", map.entries[n.entry].direction.lonDeg}, {"chi2", n.distance}});
  return nb;
}

void printNeighbours(const AffordanceMap& map, const ApproachEstimate& est) {
  std::printf("  neighbours:");
  for (size_t i = 0; i < est.neighbours.size(); ++i) {
    const auto& d = map.entries[est.neighbours[i].entry].direction;
    std::printf(" %s(%g,%g) chi2 %.4f", i == est.chosen ? "*" : "", d.latDeg, d.lonDeg, est.neighbours[i].distance);
  }
  std::printf("\n");
}

// --depth: step 2 from a sensor's frame, with no target to render and no truth to compare with.
int runFrame(const Args& args, const AffordanceMap& map) {
  SensorCamera camera;
  const FrameView view = frameViewFrom(args, &camera);
  const ApproachEvalParams params = approachParams(args, map);
  const ApproachEstimate est = estimateFromFrame(map, view, params);
  const double headingDeg = frameHeadingDeg(view, est);
  std::printf("%s (%d x %d, %zu pixels with a depth, %zu kept) seen from lat %.1f lon %.1f (table frame); map of %s; %s\n",
              args.str("depth").c_str(), camera.width, camera.height, view.readings, view.points.size(), view.direction.latDeg,
              view.direction.lonDeg, map.meta.objectName.c_str(), describeMethod(params, map.meta.sphere.stepDeg).c_str());
  std::printf("  estimate  lat %6.1f lon %6.1f (the map's object frame): the object is turned %.1f deg about +z\n",
              est.direction.latDeg, est.direction.lonDeg, headingDeg);
  printNeighbours(map, est);
  if (args.has("json")) {
    nlohmann::json j = frameViewJson(args, view);
    j["map"] = args.str("map");
    j["centre"] = {view.centre.x(), view.centre.y(), view.centre.z()};
    j["estimate"] = {{"lat_deg", est.direction.latDeg}, {"lon_deg", est.direction.lonDeg}};
    j["heading_deg"] = headingDeg;
    j["neighbours"] = neighboursJson(map, est);
    j["chosen"] = est.chosen;
    writeJson(args.str("json"), j);
  }
  return 0;
}

int run(const Args& args) {
  if (args.form() == "--depth" && args.str("noise", "none") != "none")
    throw UsageError("--noise models a sensor on rendered views; a sensor's frame brings its own");
  const AffordanceMap map = loadMap(args.required("map"));
  if (args.form() == "--depth") return runFrame(args, map);
  const ObjectModel target = loadObject(args.required("target"), modelsDirFrom(args));
  const auto [lat, lon] = args.pair("view");
  if (lat < -90 || lat > 90) throw InvalidArgument("--view latitude must be in [-90, 90] degrees");
  ApproachEvalParams params = approachParams(args, map);
  params.yawDeg = args.number("yaw", 0.0);
  if (!map.meta.objectClass.empty() && !target.info.objectClass.empty() && map.meta.objectClass != target.info.objectClass) {
    std::fprintf(stderr, "warning: map is of class %s but the target is a %s\n", map.meta.objectClass.c_str(),
                 target.info.objectClass.c_str());
  }
  const TriangleMesh posed = yawedMesh(target.mesh, params.yawDeg);
  auto renderer = makeDepthRenderer(params.renderer, posed);
  const ViewDirection world{lat, lon};
  double queryMs = 0;
  const ApproachEstimate est = estimateFromView(map, *renderer, posed, world, params, &queryMs);
  if (args.has("depth-png"))  // the view as the estimate saw it: with the sensor's faults when --noise is given
    saveDepthPng(withSensorNoise(renderView(*renderer, posed, world, map.meta.camera), params.noise, 0), args.str("depth-png"));
  const ViewDirection truth{lat, wrapLongitudeDeg(lon - params.yawDeg)};
  const double err = angleBetweenDeg(truth.unit(), est.direction.unit());
  const int order = turnSymmetryOrder(target.mesh);
  const double errSym = angleUpToTurnsDeg(est.direction.unit(), truth.unit(), order);
  std::printf("target %s (yaw %g deg) viewed from lat %g lon %g; map of %s; %s\n", target.info.name.c_str(),
              params.yawDeg, lat, lon, map.meta.objectName.c_str(), describeMethod(params, map.meta.sphere.stepDeg).c_str());
  std::printf("  estimate  lat %6.1f lon %6.1f\n  truth     lat %6.1f lon %6.1f (target frame)\n  error     %.1f deg  (%.2f ms)\n",
              est.direction.latDeg, est.direction.lonDeg, truth.latDeg, truth.lonDeg, err, queryMs);
  if (order >= kAnyTurnOrder)
    std::printf("  error up to the target's symmetry (a body of revolution: every heading is right): %.1f deg\n", errSym);
  else if (order > 1)
    std::printf("  error up to the target's symmetry (%d turns about the vertical map it onto itself): %.1f deg\n", order, errSym);
  printNeighbours(map, est);
  if (args.has("json")) {
    const nlohmann::json nb = neighboursJson(map, est);
    writeJson(args.str("json"), {{"target", target.info.name},
                                 {"map", args.str("map")},
                                 {"yaw_deg", params.yawDeg},
                                 {"view", {{"lat_deg", lat}, {"lon_deg", lon}}},
                                 {"estimate", {{"lat_deg", est.direction.latDeg}, {"lon_deg", est.direction.lonDeg}}},
                                 {"truth", {{"lat_deg", truth.latDeg}, {"lon_deg", truth.lonDeg}}},
                                 {"error_deg", err},
                                 {"symmetry_order", order},
                                 {"error_up_to_symmetry_deg", errSym},
                                 {"neighbours", nb},
                                 {"chosen", est.chosen},
                                 {"ms", queryMs}});
  }
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{
    "estimate", "estimate the approach direction to a target from one depth view",
    {{Options{{"map", "MAP", "", "the source object's map", true},
              {"target", "OBJECT", "", "the object viewed", true},
              {"view", "LAT,LON", "", "the direction it is viewed from (degrees, world frame)", true},
              {"yaw", "DEG", "0", "turn of the target about +z before viewing"}} +
      approachOptions() +
      Options{{"depth-png", "PNG", "", "the depth view as a picture"},
              {"json", "FILE", "", "write the estimate, the truth and the neighbours as JSON"},
              modelsOption()}},
     {Options{{"map", "MAP", "", "the source object's map", true}} + frameOptions() + approachOptions() + Options{{"json", "FILE", "", "write the estimate and the neighbours as JSON"}},
      "", "--depth", ""}},
    "--yaw turns the target about +z before viewing; truth and error are in the target's own frame.\n"
    "--extra-views adds views after known hand motions (orbit about the vertical by dlon, or dlat).\n"
    "--depth: the view is a sensor's frame, a 16-bit grey PNG of depth units, with its camera file (intrinsics and\n"
    "pose in the table frame, as render --depth-raw --camera-out write them); the table below 5 mm is cut away.",
    run});

}  // namespace
}  // namespace semgrasp::cli
