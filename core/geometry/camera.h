#pragma once
// A pinhole depth camera. Frame convention (right-handed, as OpenCV): x to the right along the
// image rows, y down the image columns, z the depth axis looking into the scene. In the eye-on-hand
// setting of the method this is also the palm frame: the hand approaches along +z.
#include <Eigen/Geometry>

namespace semgrasp {

struct Camera {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // object-from-camera
  int width = 128;
  int height = 128;
  double fovXRad = 48.0 * M_PI / 180.0;  // full horizontal field of view
  double fovYRad = 40.0 * M_PI / 180.0;  // full vertical field of view
  double nearM = 0.01;                    // depth range the renderers must cover, metres
  double farM = 10.0;

  double fx() const { return 0.5 * width / std::tan(0.5 * fovXRad); }
  double fy() const { return 0.5 * height / std::tan(0.5 * fovYRad); }
  double cx() const { return 0.5 * width; }
  double cy() const { return 0.5 * height; }
  // Direction (camera frame, z = 1) of the ray through the centre of pixel (u, v).
  Eigen::Vector3d pixelRay(int u, int v) const {
    return {(u + 0.5 - cx()) / fx(), (v + 0.5 - cy()) / fy(), 1.0};
  }
};

}  // namespace semgrasp
