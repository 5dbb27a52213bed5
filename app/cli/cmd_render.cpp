// semgrasp render: one depth view of an object as a PNG, with its shape-context histogram.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "core/common/bar_chart.h"
#include "core/common/error.h"

namespace semgrasp::cli {
namespace {

int run(const Argv& argv) {
  const Args args(argv);
  args.allowOnly({"object", "view", "yaw", "output", "feature-png", "resolution", "fov-x", "fov-y", "renderer", "models"});
  const ObjectModel object = loadObject(args.required("object"), modelsDirFrom(args));
  const auto [lat, lon] = args.pair("view");
  CameraParams cam;
  cam.width = cam.height = args.integer("resolution", cam.width);
  cam.fovXDeg = args.number("fov-x", cam.fovXDeg);
  cam.fovYDeg = args.number("fov-y", cam.fovYDeg);
  const TriangleMesh posed = yawedMesh(object.mesh, args.number("yaw", 0.0));
  auto renderer = makeDepthRenderer(parseRendererKind(args.str("renderer", "embree")), posed);
  const DepthImage img = renderView(*renderer, posed, {lat, lon}, cam);
  const std::string out = args.required("output");
  saveDepthPng(img, out);
  std::printf("%s from lat %g lon %g: %zu of %d object pixels -> %s\n", object.info.name.c_str(), lat, lon, img.hitCount(),
              cam.width * cam.height, out.c_str());
  if (args.has("feature-png")) {
    const Feature f = shapeContext(img);
    BarChart c;
    c.title = "shape context (10 d x 6 alpha x 6 beta)";
    c.width = 1080;
    for (size_t i = 0; i < f.size(); ++i) {
      c.values.push_back(f[i]);
      c.labels.push_back(i % 36 == 0 ? "D" + std::to_string(i / 36) : "");
    }
    drawBarChart(c).savePng(args.str("feature-png"));
    std::printf("  feature histogram -> %s\n", args.str("feature-png").c_str());
  }
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{"render", "render one depth view of an object to PNG (and its feature histogram)",
                             "semgrasp render --object OBJECT --view LAT,LON -o PNG [--yaw DEG] [--feature-png PNG]\n"
                             "                [--resolution 128] [--fov-x 48] [--fov-y 40] [--renderer embree|osmesa]",
                             run});

}  // namespace
}  // namespace semgrasp::cli
