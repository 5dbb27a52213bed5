#pragma once
// A depth frame from a real sensor, or one written in the same format: a 16-bit grey PNG of depth
// units (millimetres by default, as Kinect, RealSense and the TUM RGB-D benchmark write them; 0 =
// no reading) beside a camera file holding the pinhole intrinsics and the camera's pose in the
// table frame (z up). The camera frame is Camera's (camera.h): x right, y down, z the depth axis.
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/render/depth_image.h"

namespace semgrasp {

struct SensorCamera {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels; pixel (u, v)'s centre is at (u + 0.5, v + 0.5)
  Eigen::Isometry3d worldFromCamera = Eigen::Isometry3d::Identity();  // the table frame, z up

  // Direction (camera frame, z = 1) of the ray through the centre of pixel (u, v).
  Eigen::Vector3d pixelRay(int u, int v) const { return {(u + 0.5 - cx) / fx, (v + 0.5 - cy) / fy, 1.0}; }
};

struct DepthFrame {
  SensorCamera camera;
  std::vector<float> depthM;  // row-major, width * height: z in metres (camera frame), 0 = no reading

  float at(int u, int v) const { return depthM[static_cast<size_t>(v) * static_cast<size_t>(camera.width) + static_cast<size_t>(u)]; }
  // Back-projected point of pixel (u, v), camera frame.
  Eigen::Vector3d point(int u, int v) const { return camera.pixelRay(u, v) * at(u, v); }
};

constexpr double kMillimetre = 0.001;  // metres per depth unit of a Kinect, RealSense or TUM frame

// The depth of a 16-bit grey PNG, in metres (`metresPerUnit` per stored unit). Throws FileError
// naming the file for what is not one: not a PNG, truncated, 8-bit, colour, or with a gamma chunk
// other than linear (libpng would rescale its values).
std::vector<float> readDepthPng16(const std::string& path, double metresPerUnit, int* width, int* height);

// A mask of the frame's object: a PNG of `width` x `height` pixels (grey or colour, 8 or 16 bits),
// a non-zero value (after conversion to grey, transparent pixels as black) marking the object.
// Returns one byte per pixel, row-major, non-zero for the object. Throws FileError naming the file
// for what is not a PNG, a damaged one, or one of another size than the frame.
std::vector<uint8_t> readMaskPng(const std::string& path, int width, int height);

// Writes depth (metres) as a 16-bit grey PNG of `metresPerUnit` units, atomically. Throws
// InvalidArgument for a negative or non-finite depth, or one beyond 65535 units.
void writeDepthPng16(const std::string& path, int width, int height, const std::vector<float>& depthM, double metresPerUnit);

// The camera file (JSON, format "semgrasp-camera" version 1): width, height, fx, fy, cx, cy and
// "world_from_camera" {position [x, y, z] in metres, quaternion_wxyz}. Throws FileError naming the
// file and the field for a missing, non-finite or out-of-range value, or another format or version.
SensorCamera readSensorCamera(const std::string& path);
void writeSensorCamera(const std::string& path, const SensorCamera& camera);  // atomically

// A rendered view as a sensor would have taken it: its camera's intrinsics and pose (the rendered
// object's frame is the table frame), its depths as they are.
DepthFrame frameOfView(const DepthImage& view);

// The camera file a frame's writer puts beside it (render --camera-out, resources/frames): the same
// folder and name, ending .json. Empty when there is no such file.
std::string cameraFileBeside(const std::string& pngPath);

// A frame and its camera file; the PNG's size must be the camera's.
DepthFrame loadDepthFrame(const std::string& pngPath, const std::string& cameraPath, double metresPerUnit = kMillimetre);

}  // namespace semgrasp
