// A mask beside a sensor's frame (readMaskPng for a valid 16 x 16 frame, then the cut with it):
// the fuzzed bytes are the mask's PNG.
#include "core/common/error.h"
#include "core/map/frame_estimate.h"
#include "core/render/depth_frame.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const semgrasp::DepthFrame frame = [] {
    semgrasp::DepthFrame f;
    f.camera.width = f.camera.height = 16;
    f.camera.fx = f.camera.fy = 20.0;
    f.camera.cx = f.camera.cy = 8.0;
    f.camera.worldFromCamera.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
    f.depthM.assign(16 * 16, 0.0f);
    for (int v = 4; v < 12; ++v)
      for (int u = 4; u < 12; ++u) f.depthM[static_cast<size_t>(v) * 16 + u] = 0.45f;  // a patch 5 cm above the table
    return f;
  }();
  const std::string png = semgrasp::fuzz::writeInput(data, size, "mask.png");
  try {
    semgrasp::FrameCut cut;
    cut.mask = semgrasp::readMaskPng(png, frame.camera.width, frame.camera.height);
    (void)semgrasp::cutOutObject(frame, cut);
  } catch (const semgrasp::Error&) {
  }
  return 0;
}
