// semgrasp bench: map-building throughput per backend and thread count, and query latency,
// measured side by side in one run (ratios are what to trust on a shared machine).
#include <chrono>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "core/common/error.h"
#include "core/common/thread_pool.h"
#include "core/map/map_query.h"

namespace semgrasp::cli {
namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int run(const Args& args) {
  const ObjectModel object = loadObject(args.str("object", "ycb_025_mug"), modelsDirFrom(args));
  const std::string renderers = args.str("renderers", "embree,osmesa");
  const int maxThreads = args.integer("threads", 2);
  const int samples = args.integer("samples", 400);
  if (maxThreads < 1 || samples < 1) throw InvalidArgument("--threads and --samples must be positive");
  std::printf("bench: %s, %zu triangles; 8100 views at 128x128; machine has %d hardware threads\n", object.info.name.c_str(),
              object.mesh.triangles.size(), resolveThreadCount(0));
  nlohmann::json builds = nlohmann::json::array();
  AffordanceMap map;
  for (const std::string name : {"embree", "osmesa"}) {
    if (renderers.find(name) == std::string::npos) continue;
    for (int t = 1; t <= maxThreads; t *= 2) {
      MapBuildParams p;
      p.renderer = parseRendererKind(name);
      p.threads = t;
      AffordanceMap m = buildMap(object, p);
      std::printf("  build-map %-6s %d thread%s: %6.2f s, %6.0f views/s\n", name.c_str(), t, t > 1 ? "s" : " ", m.meta.buildSeconds,
                  static_cast<double>(m.size()) / m.meta.buildSeconds);
      builds.push_back({{"renderer", name}, {"threads", t}, {"seconds", m.meta.buildSeconds},
                        {"views_per_second", static_cast<double>(m.size()) / m.meta.buildSeconds}});
      if (map.size() == 0) map = std::move(m);
    }
  }
  if (map.size() == 0) throw InvalidArgument("--renderers must name embree and/or osmesa");
  // Stage costs on one thread over a spread of views.
  auto renderer = makeDepthRenderer(RendererKind::Embree, object.mesh);
  const auto dirs = sampleViewSphere(map.meta.sphere);
  const Eigen::AlignedBox3d bounds = object.mesh.bounds();
  double tRender = 0, tFeature = 0, tSearch = 0, tVote = 0;
  for (int s = 0; s < samples; ++s) {
    const ViewDirection& d = dirs[static_cast<size_t>(s) * dirs.size() / static_cast<size_t>(samples)];
    auto t0 = Clock::now();
    const DepthImage img = renderer->render(viewCamera(bounds, d, map.meta.camera));
    tRender += since(t0);
    t0 = Clock::now();
    const Feature f = shapeContext(img, map.meta.feature);
    tFeature += since(t0);
    t0 = Clock::now();
    const auto nb = nearestEntries(map, f, 5);
    tSearch += since(t0);
    t0 = Clock::now();
    (void)mostAgreedNeighbour(map, nb);
    tVote += since(t0);
  }
  const double n = samples / 1000.0;  // -> milliseconds per sample
  std::printf("  per view, one thread: render %.3f ms, feature %.3f ms, search (8100 entries) %.3f ms, vote %.4f ms\n",
              tRender / n, tFeature / n, tSearch / n, tVote / n);
  std::printf("  query latency (feature + search + vote): %.3f ms\n", (tFeature + tSearch + tVote) / n);
  if (args.has("json")) {
    writeJson(args.str("json"), {{"object", object.info.name}, {"triangles", object.mesh.triangles.size()}, {"builds", builds},
                                 {"ms_render", tRender / n}, {"ms_feature", tFeature / n}, {"ms_search", tSearch / n},
                                 {"ms_vote", tVote / n}, {"ms_query", (tFeature + tSearch + tVote) / n}});
  }
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{"bench", "benchmark map building (per backend, 1 and 2 threads) and query latency",
                             {{Options{{"object", "NAME", "ycb_025_mug", "the object whose map is built"},
                                       {"renderers", "embree,osmesa", "embree,osmesa", "the renderers to build with"},
                                       {"threads", "N", "2", "the most threads to build with (1, 2, 4 ... up to N)"},
                                       {"samples", "N", "400", "views the query stages are timed on"},
                                       {"json", "FILE", "", "write the timings as JSON"},
                                       modelsOption()}}},
                             "", run});

}  // namespace
}  // namespace semgrasp::cli
