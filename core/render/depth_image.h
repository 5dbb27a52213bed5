#pragma once
// A depth image: per pixel the z coordinate (metres, camera frame) of the first surface hit
// through the pixel centre, or 0 where the ray misses the object.
#include <Eigen/Core>
#include <vector>

#include "core/common/image_png.h"
#include "core/geometry/camera.h"

namespace semgrasp {

struct DepthImage {
  Camera camera;
  std::vector<float> depth;  // row-major, width * height, 0 = background

  float at(int u, int v) const { return depth[static_cast<size_t>(v) * camera.width + u]; }
  bool hit(int u, int v) const { return at(u, v) > 0.0f; }
  size_t hitCount() const;
  // Back-projected surface point of pixel (u, v) in the camera frame.
  Eigen::Vector3d point(int u, int v) const { return camera.pixelRay(u, v) * at(u, v); }
};

// The depth in false colour, for looking at: light green (near) to red (far) over the image's own
// depth range, as the paper's Fig. 4; background black. The one colouring of depth in SemGrasp:
// the PNGs and the app's view detail both show it.
RgbImage depthFalseColour(const DepthImage& image);

// depthFalseColour written as a PNG (atomically).
void saveDepthPng(const DepthImage& image, const std::string& path);

}  // namespace semgrasp
