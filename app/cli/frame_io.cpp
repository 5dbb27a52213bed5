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

FrameSource frameSourceFrom(const Args& args) {
  FrameSource s{.depthPng = args.required("depth"), .cameraJson = args.required("camera"),
                .metresPerUnit = args.number("depth-scale", kMillimetre)};
  if (args.has("depth-range")) {
    s.depthRangeM = args.pair("depth-range");
    if (!(s.depthRangeM->first >= 0.0) || !(s.depthRangeM->second > s.depthRangeM->first))
      throw InvalidArgument("--depth-range takes NEAR,FAR in metres with 0 <= NEAR < FAR");
  }
  if (args.has("box")) {
    const std::vector<double> b = parseNumberList(args.str("box"), "--box");
    if (b.size() != 6 || !(b[0] < b[3] && b[1] < b[4] && b[2] < b[5]))
      throw InvalidArgument("--box takes X0,Y0,Z0,X1,Y1,Z1 in metres (table frame), each minimum below its maximum");
    s.box = Eigen::AlignedBox3d(Eigen::Vector3d(b[0], b[1], b[2]), Eigen::Vector3d(b[3], b[4], b[5]));
  }
  s.maskPng = args.str("mask", "");
  return s;
}

FrameView frameViewFrom(const Args& args, SensorCamera* camera) {
  SourcedFrame f = loadFrameView(frameSourceFrom(args));
  if (camera) *camera = f.frame.camera;
  return std::move(f.view);
}

nlohmann::json frameViewJson(const Args& args, const FrameView& view) {
  return {{"depth", args.str("depth")},
          {"camera", args.str("camera")},
          {"readings", view.readings},
          {"kept", view.points.size()},
          {"view", {{"lat_deg", view.direction.latDeg}, {"lon_deg", view.direction.lonDeg}}}};
}

}  // namespace semgrasp::cli
