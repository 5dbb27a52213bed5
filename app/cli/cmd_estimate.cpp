// semgrasp estimate: view a target from one direction and estimate the approach direction.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "core/common/error.h"
#include "core/common/thread_pool.h"
#include "core/map/map_io.h"

namespace semgrasp::cli {
namespace {

int run(const Args& args) {
  const AffordanceMap map = loadMap(args.required("map"));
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
  if (args.has("depth-png")) saveDepthPng(renderView(*renderer, posed, world, map.meta.camera), args.str("depth-png"));
  const ViewDirection truth{lat, wrapLongitudeDeg(lon - params.yawDeg)};
  const double err = angleBetweenDeg(truth.unit(), est.direction.unit());
  std::printf("target %s (yaw %g deg) viewed from lat %g lon %g; map of %s; %s\n", target.info.name.c_str(),
              params.yawDeg, lat, lon, map.meta.objectName.c_str(), describeMethod(params, map.meta.sphere.stepDeg).c_str());
  std::printf("  estimate  lat %6.1f lon %6.1f\n  truth     lat %6.1f lon %6.1f (target frame)\n  error     %.1f deg  (%.2f ms)\n",
              est.direction.latDeg, est.direction.lonDeg, truth.latDeg, truth.lonDeg, err, queryMs);
  std::printf("  neighbours:");
  for (size_t i = 0; i < est.neighbours.size(); ++i) {
    const auto& d = map.entries[est.neighbours[i].entry].direction;
    std::printf(" %s(%g,%g) chi2 %.4f", i == est.chosen ? "*" : "", d.latDeg, d.lonDeg, est.neighbours[i].distance);
  }
  std::printf("\n");
  if (args.has("json")) {
    nlohmann::json nb = nlohmann::json::array();
    for (const auto& n : est.neighbours) {
      nb.push_back({{"lat_deg", map.entries[n.entry].direction.latDeg}, {"lon_deg", map.entries[n.entry].direction.lonDeg}, {"chi2", n.distance}});
    }
    writeJson(args.str("json"), {{"target", target.info.name},
                                 {"map", args.str("map")},
                                 {"yaw_deg", params.yawDeg},
                                 {"view", {{"lat_deg", lat}, {"lon_deg", lon}}},
                                 {"estimate", {{"lat_deg", est.direction.latDeg}, {"lon_deg", est.direction.lonDeg}}},
                                 {"truth", {{"lat_deg", truth.latDeg}, {"lon_deg", truth.lonDeg}}},
                                 {"error_deg", err},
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
              modelsOption()}}},
    "--yaw turns the target about +z before viewing; truth and error are in the target's own frame.\n"
    "--extra-views adds views after known hand motions (orbit about the vertical by dlon, or dlat).",
    run});

}  // namespace
}  // namespace semgrasp::cli
