#pragma once
// A sensor's depth frame as a person names it, by estimate --depth's options or in the app's
// "Estimate from a depth image…": the frame's PNG, its camera file, the depth scale and the cut
// that keeps the object; read and cut out in one call, so both read a frame the same way.
#include <optional>
#include <string>
#include <utility>

#include "core/map/frame_estimate.h"

namespace semgrasp {

struct FrameSource {
  std::string depthPng = {};    // 16-bit grey PNG of depth units (depth_frame.h)
  std::string cameraJson = {};  // its camera file
  double metresPerUnit = kMillimetre;
  std::optional<std::pair<double, double>> depthRangeM = {};  // near, far: the camera depths kept
  std::optional<Eigen::AlignedBox3d> box = {};                // the points kept (table frame)
  std::string maskPng = {};                                   // when not empty: the pixels kept (readMaskPng)
};

struct SourcedFrame {
  DepthFrame frame;
  FrameView view;  // the object cut out of it
};

// Reads the frame and its camera, then cuts the object out. Throws FileError naming the file for
// what is not a frame, a camera or a mask of the frame's size, and InvalidArgument for a depth
// scale that is not positive, a range not 0 <= near < far, a box whose minimum is not below its
// maximum, or a cut that keeps nothing (naming the frame).
SourcedFrame loadFrameView(const FrameSource& source);

}  // namespace semgrasp
