// Depth frames as sensors write them (depth_frame.h): 16-bit grey PNGs and the camera file.
#include "core/render/depth_frame.h"

#include <png.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace semgrasp {

namespace {

constexpr const char* kCameraFormat = "semgrasp-camera";
constexpr int kCameraVersion = 1;

uint32_t bigEndian32(const unsigned char* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}

// libpng's simplified reader converts values when a file declares a non-linear encoding; a depth
// frame must be read as stored, so such a file is refused. The chunks before the image data are
// walked: a gAMA of exactly 1.0 (what a linear 16-bit writer, ours among them, declares) is fine.
void refuseNonLinearEncoding(const std::string& bytes, const std::string& path) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  for (size_t at = 8; at + 12 <= bytes.size();) {
    const uint32_t length = bigEndian32(b + at);
    const std::string type(bytes.data() + at + 4, 4);
    if (type == "IDAT" || type == "IEND") return;
    if (type == "sRGB" || type == "iCCP") throw FileError(path, "declares a colour encoding (" + type + " chunk): not a raw depth frame");
    if (type == "gAMA" && length == 4 && at + 12 <= bytes.size() && bigEndian32(b + at + 8) != 100000)
      throw FileError(path, "declares a gamma other than linear (gAMA chunk): its values would be rescaled, so it is not a raw depth frame");
    at += 12 + static_cast<size_t>(length);
  }
}

double finiteField(const nlohmann::json& j, const char* key, const std::string& path) {
  if (!j.contains(key) || !j.at(key).is_number()) throw FileError(path, std::string("needs the number \"") + key + "\"");
  const double v = j.at(key).get<double>();
  if (!std::isfinite(v)) throw FileError(path, std::string("\"") + key + "\" is not a finite number");
  return v;
}

std::vector<double> finiteArray(const nlohmann::json& j, const char* key, size_t n, const std::string& path) {
  if (!j.contains(key) || !j.at(key).is_array() || j.at(key).size() != n)
    throw FileError(path, std::string("\"") + key + "\" must be an array of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (const auto& v : j.at(key)) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) throw FileError(path, std::string("\"") + key + "\" holds a value that is not a finite number");
    out.push_back(v.get<double>());
  }
  return out;
}

// Reads a PNG's header from its bytes (kept alive by the caller), naming `path` if it is none.
png_image beginPngRead(const std::string& bytes, const std::string& path) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw FileError(path, "is not a PNG file");
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, bytes.data(), bytes.size()))
    throw FileError(path, std::string("cannot be read as a PNG: ") + img.message);
  return img;
}

}  // namespace

std::vector<float> readDepthPng16(const std::string& path, double metresPerUnit, int* width, int* height) {
  if (!(metresPerUnit > 0.0) || !std::isfinite(metresPerUnit)) throw InvalidArgument("the depth scale must be a positive number of metres per unit");
  const std::string bytes = readFileBytes(path);
  png_image img = beginPngRead(bytes, path);
  const bool grey = (img.format & PNG_FORMAT_FLAG_COLOR) == 0 && (img.format & PNG_FORMAT_FLAG_ALPHA) == 0;
  const bool sixteen = (img.format & PNG_FORMAT_FLAG_LINEAR) != 0;
  if (!grey || !sixteen) {
    png_image_free(&img);
    throw FileError(path, std::string("is a ") + (sixteen ? "16" : "8") + "-bit " + (grey ? "grey" : "colour") +
                              " PNG; a depth frame is a 16-bit grey PNG of depth units (0 = no reading)");
  }
  try {
    refuseNonLinearEncoding(bytes, path);
  } catch (...) {
    png_image_free(&img);  // begun reads hold libpng's state until freed
    throw;
  }
  img.format = PNG_FORMAT_LINEAR_Y;
  std::vector<uint16_t> units(static_cast<size_t>(img.width) * img.height);
  if (!png_image_finish_read(&img, nullptr, units.data(), 0, nullptr))
    throw FileError(path, std::string("is damaged or truncated: ") + img.message);
  *width = static_cast<int>(img.width);
  *height = static_cast<int>(img.height);
  std::vector<float> depth(units.size());
  for (size_t i = 0; i < units.size(); ++i) depth[i] = static_cast<float>(units[i] * metresPerUnit);
  return depth;
}

std::vector<uint8_t> readMaskPng(const std::string& path, int width, int height) {
  const std::string bytes = readFileBytes(path);
  png_image img = beginPngRead(bytes, path);
  if (static_cast<int>(img.width) != width || static_cast<int>(img.height) != height) {
    const std::string size = std::to_string(img.width) + " x " + std::to_string(img.height);
    png_image_free(&img);
    throw FileError(path, "is " + size + " pixels; a mask must be the frame's size, " + std::to_string(width) + " x " +
                              std::to_string(height));
  }
  // 16-bit masks are read as stored: conversion to 8 bits would turn a small non-zero value into 0.
  const bool sixteen = (img.format & PNG_FORMAT_FLAG_LINEAR) != 0;
  img.format = sixteen ? PNG_FORMAT_LINEAR_Y : PNG_FORMAT_GRAY;
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  std::vector<uint16_t> wide(sixteen ? n : 0);
  std::vector<uint8_t> mask(n);
  const png_color black{0, 0, 0};  // a transparent pixel is composed onto black: not the object
  if (!png_image_finish_read(&img, &black, sixteen ? static_cast<void*>(wide.data()) : static_cast<void*>(mask.data()), 0, nullptr))
    throw FileError(path, std::string("is damaged or truncated: ") + img.message);
  for (size_t i = 0; i < wide.size(); ++i) mask[i] = wide[i] != 0 ? 1 : 0;
  return mask;
}

void writeDepthPng16(const std::string& path, int width, int height, const std::vector<float>& depthM, double metresPerUnit) {
  if (!(metresPerUnit > 0.0) || !std::isfinite(metresPerUnit)) throw InvalidArgument("the depth scale must be a positive number of metres per unit");
  if (width < 1 || height < 1 || depthM.size() != static_cast<size_t>(width) * static_cast<size_t>(height))
    throw InvalidArgument("a depth frame needs width x height values");
  std::vector<uint16_t> units(depthM.size());
  for (size_t i = 0; i < depthM.size(); ++i) {
    const double u = std::round(static_cast<double>(depthM[i]) / metresPerUnit);
    if (!std::isfinite(u) || u < 0.0 || u > 65535.0)
      throw InvalidArgument(path + ": depth " + std::to_string(depthM[i]) + " m cannot be stored in 16 bits of " +
                            std::to_string(metresPerUnit) + " m");
    units[i] = static_cast<uint16_t>(u);
  }
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(width);
  img.height = static_cast<png_uint_32>(height);
  img.format = PNG_FORMAT_LINEAR_Y;  // 16 bits, declared linear (gAMA 1.0): read back as stored
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&img, nullptr, &size, 0, units.data(), 0, nullptr))
    throw FileError(path, std::string("PNG encoding failed: ") + img.message);
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&img, bytes.data(), &size, 0, units.data(), 0, nullptr))
    throw FileError(path, std::string("PNG encoding failed: ") + img.message);
  bytes.resize(size);
  writeFileAtomically(path, bytes);
}

SensorCamera readSensorCamera(const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readFileBytes(path));
  } catch (const nlohmann::json::exception& e) {
    throw FileError(path, std::string("is not valid JSON: ") + e.what());
  }
  // json::value() throws its own type error for a format that is not a string: read it by hand.
  const auto format = j.is_object() ? j.find("format") : j.end();
  if (format == j.end() || !format->is_string() || format->get<std::string>() != kCameraFormat)
    throw FileError(path, std::string("is not a camera file (format \"") + kCameraFormat + "\")");
  if (!j.contains("version") || !j.at("version").is_number_integer() || j.at("version").get<int>() != kCameraVersion)
    throw FileError(path, "has camera format version " + (j.contains("version") ? j.at("version").dump() : std::string("(none)")) +
                              "; this SemGrasp reads version " + std::to_string(kCameraVersion));
  SensorCamera c;
  const double w = finiteField(j, "width", path), h = finiteField(j, "height", path);
  if (w < 1 || h < 1 || w > 16384 || h > 16384 || w != std::floor(w) || h != std::floor(h))
    throw FileError(path, "width and height must be whole numbers of pixels in 1..16384");
  c.width = static_cast<int>(w);
  c.height = static_cast<int>(h);
  c.fx = finiteField(j, "fx", path);
  c.fy = finiteField(j, "fy", path);
  c.cx = finiteField(j, "cx", path);
  c.cy = finiteField(j, "cy", path);
  if (!(c.fx > 0.0) || !(c.fy > 0.0)) throw FileError(path, "fx and fy must be positive (pixels)");
  if (!j.contains("world_from_camera") || !j.at("world_from_camera").is_object())
    throw FileError(path, "needs \"world_from_camera\": the camera's pose in the table frame (position, quaternion_wxyz)");
  const auto& pose = j.at("world_from_camera");
  const auto p = finiteArray(pose, "position", 3, path), q = finiteArray(pose, "quaternion_wxyz", 4, path);
  const Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
  if (std::abs(quat.norm() - 1.0) > 1e-3) throw FileError(path, "\"quaternion_wxyz\" is not a unit quaternion");
  c.worldFromCamera.linear() = quat.normalized().toRotationMatrix();
  c.worldFromCamera.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return c;
}

void writeSensorCamera(const std::string& path, const SensorCamera& c) {
  const Eigen::Quaterniond q(c.worldFromCamera.linear());
  const Eigen::Vector3d t = c.worldFromCamera.translation();
  const nlohmann::json j = {{"format", kCameraFormat},
                            {"version", kCameraVersion},
                            {"units", "pixels; metres"},
                            {"frame", "x right, y down, z the depth axis; world_from_camera in the table frame, z up"},
                            {"width", c.width},
                            {"height", c.height},
                            {"fx", c.fx},
                            {"fy", c.fy},
                            {"cx", c.cx},
                            {"cy", c.cy},
                            {"world_from_camera", {{"position", {t.x(), t.y(), t.z()}}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}}}};
  writeFileAtomically(path, j.dump(2) + "\n");
}

DepthFrame frameOfView(const DepthImage& view) {
  DepthFrame f;
  const Camera& c = view.camera;
  f.camera.width = c.width;
  f.camera.height = c.height;
  f.camera.fx = c.fx();
  f.camera.fy = c.fy();
  f.camera.cx = c.cx();
  f.camera.cy = c.cy();
  f.camera.worldFromCamera = c.pose;
  f.depthM = view.depth;
  return f;
}

std::string cameraFileBeside(const std::string& pngPath) {
  std::filesystem::path camera(pngPath);
  camera.replace_extension(".json");
  std::error_code ec;
  return camera != std::filesystem::path(pngPath) && std::filesystem::is_regular_file(camera, ec) ? camera.string() : std::string();
}

DepthFrame loadDepthFrame(const std::string& pngPath, const std::string& cameraPath, double metresPerUnit) {
  DepthFrame f;
  f.camera = readSensorCamera(cameraPath);
  int w = 0, h = 0;
  f.depthM = readDepthPng16(pngPath, metresPerUnit, &w, &h);
  if (w != f.camera.width || h != f.camera.height)
    throw FileError(pngPath, "is " + std::to_string(w) + " x " + std::to_string(h) + " pixels but its camera (" + cameraPath +
                                 ") is " + std::to_string(f.camera.width) + " x " + std::to_string(f.camera.height));
  return f;
}

}  // namespace semgrasp
