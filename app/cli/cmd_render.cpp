// semgrasp render: one depth view of an object as a PNG, with its shape-context histogram.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/grasp_io.h"
#include "app/cli/output.h"
#include "core/common/bar_chart.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/grasp/grasp_record.h"

namespace semgrasp::cli {
namespace {

// A grasp file from `semgrasp grasp --json`: redraw the hand on its object in colour.
int renderGrasp(const Args& args) {
  args.allowOnly({"grasp", "output", "size", "models", "hand", "mu"});
  const auto hand = HandModel::load(args.str("hand", HandModel::defaultPath()));
  const std::string path = args.required("grasp");
  const GraspRecord stored = readGraspRecord(readFileBytes(path), path);
  const HandState state = recordState(stored, *hand, path);
  const ObjectModel object = loadObject(stored.object, modelsDirFrom(args));
  WorldOptions opts;
  opts.table = stored.table;
  const GraspWorld world(hand, object.mesh, opts);
  const GraspEvalParams params = graspEvalParams(args);
  GraspOutcome g;
  g.grasp.state = state;
  g.grasp.contacts = findContacts(world, state, params.autoGrasp);
  g.tactile = readTactile(world, state);
  g.quality = contactQuality(world, g.grasp.contacts, params);
  int w = 900, h = 700;
  if (args.has("size") && std::sscanf(args.str("size").c_str(), "%dx%d", &w, &h) != 2)
    throw UsageError("--size takes WIDTHxHEIGHT, e.g. 900x700");
  const std::string out = args.required("output");
  saveGraspImage(world, g, out, w, h);
  std::printf("%s grasp (%zu contacts, epsilon %.4f) -> %s\n", object.info.name.c_str(), g.grasp.contacts.size(),
              g.quality.epsilon, out.c_str());
  return 0;
}

int run(const Argv& argv) {
  const Args args(argv);
  if (args.has("grasp")) return renderGrasp(args);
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

SEMGRASP_COMMAND(CommandInfo{"render", "render a depth view of an object, or a grasp in colour, to PNG",
                             "semgrasp render --object OBJECT --view LAT,LON -o PNG [--yaw DEG] [--feature-png PNG]\n"
                             "                [--resolution 128] [--fov-x 48] [--fov-y 40] [--renderer embree|osmesa]\n"
                             "semgrasp render --grasp GRASP.json -o PNG [--size 900x700]   (a file from grasp --json)",
                             run});

}  // namespace
}  // namespace semgrasp::cli
