#include "core/render/depth_image.h"

#include <algorithm>

#include "core/common/image_png.h"

namespace semgrasp {

size_t DepthImage::hitCount() const {
  return static_cast<size_t>(std::count_if(depth.begin(), depth.end(), [](float d) { return d > 0.0f; }));
}

RgbImage depthFalseColour(const DepthImage& image) {
  float lo = 1e30f, hi = 0.0f;
  for (const float d : image.depth) {
    if (d > 0.0f) {
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
  }
  const int w = image.camera.width, h = image.camera.height;
  RgbImage out(w, h);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float d = image.at(u, v);
      if (d <= 0.0f) continue;
      const float t = hi > lo ? (d - lo) / (hi - lo) : 0.0f;
      out.set(u, v, static_cast<uint8_t>(120 + 135 * t), static_cast<uint8_t>(230 * (1 - t) + 20),
              static_cast<uint8_t>(60 * (1 - t)));
    }
  }
  return out;
}

void saveDepthPng(const DepthImage& image, const std::string& path) { depthFalseColour(image).savePng(path); }

}  // namespace semgrasp
