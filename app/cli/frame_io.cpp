#include "app/cli/frame_io.h"

#include "app/cli/sweep_io.h"  // parseNumberList
#include "core/common/error.h"

namespace semgrasp::cli {

Options frameOptions() {
  return {{"depth", "FRAME.png", "", "a depth frame: 16-bit grey PNG of depth units, 0 = no reading", true},
          {"camera", "CAMERA.json", "", "its camera: intrinsics and pose in the table frame", true},
          {"depth-scale", "M", "0.001", "metres per depth unit (0.001: millimetres, as Kinect, RealSense and TUM)"},
          {"depth-range", "NEAR,FAR", "", "keep only depths in this range (metres)"},
          {"box", "X0,Y0,Z0,X1,Y1,Z1", "", "keep only points in this box (metres, table frame)"},
          {"mask", "MASK.png", "", "keep only pixels this image marks (non-zero; the frame's size)"}};
}

DepthFrame frameFrom(const Args& args) {
  return loadDepthFrame(args.required("depth"), args.required("camera"), args.number("depth-scale", kMillimetre));
}

FrameCut frameCutFrom(const Args& args, const DepthFrame& frame) {
  FrameCut cut;
  if (args.has("depth-range")) {
    const auto [nearM, farM] = args.pair("depth-range");
    if (!(nearM >= 0.0) || !(farM > nearM)) throw InvalidArgument("--depth-range takes NEAR,FAR in metres with 0 <= NEAR < FAR");
    cut.nearM = nearM;
    cut.farM = farM;
  }
  if (args.has("box")) {
    const std::vector<double> b = parseNumberList(args.str("box"), "--box");
    if (b.size() != 6 || !(b[0] < b[3] && b[1] < b[4] && b[2] < b[5]))
      throw InvalidArgument("--box takes X0,Y0,Z0,X1,Y1,Z1 in metres (table frame), each minimum below its maximum");
    cut.box = Eigen::AlignedBox3d(Eigen::Vector3d(b[0], b[1], b[2]), Eigen::Vector3d(b[3], b[4], b[5]));
  }
  if (args.has("mask")) cut.mask = readMaskPng(args.str("mask"), frame.camera.width, frame.camera.height);
  return cut;
}

FrameView frameViewFrom(const Args& args, SensorCamera* camera) {
  const DepthFrame frame = frameFrom(args);
  if (camera) *camera = frame.camera;
  return cutOutObject(frame, frameCutFrom(args, frame));
}

nlohmann::json frameViewJson(const Args& args, const FrameView& view) {
  return {{"depth", args.str("depth")},
          {"camera", args.str("camera")},
          {"readings", view.readings},
          {"kept", view.points.size()},
          {"view", {{"lat_deg", view.direction.latDeg}, {"lon_deg", view.direction.lonDeg}}}};
}

}  // namespace semgrasp::cli
