// semgrasp render: one depth view of an object as a PNG, with its shape-context histogram.
#include <cstdio>
#include <filesystem>

#include "app/cli/commands.h"
#include "app/cli/grasp_io.h"
#include "app/cli/output.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/figures.h"
#include "core/features/feature_chart.h"
#include "core/grasp/grasp_record.h"
#include "core/render/depth_frame.h"

namespace semgrasp::cli {
namespace {

// The object a grasp file was made on: where it was loaded from when that still exists (a bare mesh
// or an object folder given by path), else its name (a bundled or own object, or an older file).
std::string graspObject(const GraspRecord& stored) {
  std::error_code ec;
  const std::string& source = stored.objectSource;
  if (!source.empty() && (source.find('/') == std::string::npos || std::filesystem::exists(source, ec))) return source;
  return stored.object;
}

// A grasp file from `semgrasp grasp --json`: redraw the hand on its object in colour.
int renderGrasp(const Args& args) {
  const auto hand = HandModel::load(args.str("hand", HandModel::defaultPath()));
  const std::string path = args.required("grasp");
  const GraspRecord stored = readGraspRecord(readFileBytes(path), path);
  const HandState state = recordState(stored, *hand, path);
  const ObjectModel object = loadObject(graspObject(stored), modelsDirFrom(args));
  if (!stored.objectHash.empty() && object.contentHash() != stored.objectHash)
    throw FileError(path, "was made on another mesh of " + stored.object + " (hash " + stored.objectHash + "); " +
                              object.info.source + " now has hash " + object.contentHash());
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
  std::printf("%s grasp (%zu contacts, epsilon %s) -> %s\n", object.info.name.c_str(), g.grasp.contacts.size(),
              fixedFigure(g.quality.epsilon, 4).c_str(), out.c_str());
  return 0;
}

int run(const Args& args) {
  if (args.form() == "--grasp") return renderGrasp(args);
  const ObjectModel object = loadObject(args.required("object"), modelsDirFrom(args));
  const auto [lat, lon] = args.pair("view");
  CameraParams cam;
  cam.width = cam.height = args.integer("resolution", cam.width);
  cam.fovXDeg = args.number("fov-x", cam.fovXDeg);
  cam.fovYDeg = args.number("fov-y", cam.fovYDeg);
  const TriangleMesh posed = yawedMesh(object.mesh, args.number("yaw", 0.0));
  auto renderer = makeDepthRenderer(parseRendererKind(args.str("renderer", "embree")), posed);
  const DepthImage img = withSensorNoise(renderView(*renderer, posed, {lat, lon}, cam), noiseParams(args), 0);
  const std::string out = args.required("output");
  saveDepthPng(img, out);
  std::printf("%s from lat %g lon %g: %zu of %d object pixels -> %s\n", object.info.name.c_str(), lat, lon, img.hitCount(),
              cam.width * cam.height, out.c_str());
  if (args.has("depth-raw") != args.has("camera-out")) throw UsageError("--depth-raw and --camera-out go together: a frame needs its camera");
  if (args.has("depth-raw")) {
    // The frame as a sensor would write it: depth units in 16 bits, the camera beside it.
    const double scale = args.number("depth-scale", kMillimetre);
    const DepthFrame frame = frameOfView(img);
    writeDepthPng16(args.str("depth-raw"), frame.camera.width, frame.camera.height, frame.depthM, scale);
    writeSensorCamera(args.str("camera-out"), frame.camera);
    std::printf("  depth frame (16-bit, %g m per unit) -> %s, its camera -> %s\n", scale, args.str("depth-raw").c_str(),
                args.str("camera-out").c_str());
  }
  if (args.has("feature-png")) {
    const Feature f = shapeContext(img);
    const BarChart c = featureChart(f, ShapeContextParams{});
    drawBarChart(c).savePng(args.str("feature-png"));
    std::printf("  feature histogram -> %s\n", args.str("feature-png").c_str());
  }
  return 0;
}

Options viewOptions() {
  const CameraParams cam;
  return Options{{"object", "OBJECT", "", "the object to view", true},
          {"view", "LAT,LON", "", "the direction it is viewed from (degrees)", true},
          {"output", "PNG", "", "the picture to write", true},
          {"yaw", "DEG", "0", "turn of the object about +z before viewing"},
          {"feature-png", "PNG", "", "its shape-context histogram as a bar chart"},
          {"depth-raw", "FRAME.png", "", "the depth as a sensor's frame: a 16-bit grey PNG of depth units (estimate --depth reads it)"},
          {"camera-out", "CAMERA.json", "", "... and its camera: intrinsics and pose in the table frame"},
          {"depth-scale", "M", "0.001", "metres per depth unit of --depth-raw"},
          {"resolution", "PX", std::to_string(cam.width), "width and height of the view"},
          {"fov-x", "DEG", numberText(cam.fovXDeg), "horizontal field of view"},
          {"fov-y", "DEG", numberText(cam.fovYDeg), "vertical field of view"},
          rendererOption(),
          modelsOption()} +
         noiseOptions();
}

Options graspFileOptions() {
  return {{"grasp", "GRASP.json", "", "a grasp file from grasp --json", true},
          {"output", "PNG", "", "the picture to write", true},
          {"size", "WxH", "900x700", "its size in pixels"},
          frictionOption(),
          modelsOption(),
          handOption()};
}

SEMGRASP_COMMAND(CommandInfo{"render", "render a depth view of an object, or a grasp in colour, to PNG",
                             {{viewOptions()}, {graspFileOptions(), "", "--grasp", "(a file from grasp --json)"}}, "", run});

}  // namespace
}  // namespace semgrasp::cli
