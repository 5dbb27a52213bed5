#pragma once
// A depth image: per pixel the z coordinate (metres, camera frame) of the first surface hit
// through the pixel centre, or 0 where the ray misses the object.
#include <Eigen/Core>
#include <vector>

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

// Writes a false-colour PNG (near = light, far = dark, background black), for looking at.
void saveDepthPng(const DepthImage& image, const std::string& path);

}  // namespace semgrasp
