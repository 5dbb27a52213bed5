// A depth frame in grey with its kept pixels in orange (frame_picture.h).
#include "core/render/frame_picture.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"

namespace semgrasp {

namespace {

// Grey from 235 (the nearest reading) down to 60 (the furthest): the furthest stays apart from
// the black of no reading.
constexpr double kNearGrey = 235.0, kFarGrey = 60.0;
// The kept pixels' orange, scaled by the same near-to-far shade so the object's shape still reads.
constexpr double kKeptR = 255.0, kKeptG = 140.0, kKeptB = 0.0;

}  // namespace

RgbImage framePicture(const DepthFrame& frame, const std::vector<uint8_t>& kept) {
  const int w = frame.camera.width, h = frame.camera.height;
  if (frame.depthM.size() != static_cast<size_t>(w) * static_cast<size_t>(h)) throw InvalidArgument("a depth frame needs width x height depths");
  if (!kept.empty() && kept.size() != frame.depthM.size()) throw InvalidArgument("the kept pixels must be one per pixel of the frame");
  float nearM = 0.0f, farM = 0.0f;
  bool any = false;
  for (const float z : frame.depthM)
    if (z > 0.0f && std::isfinite(z)) {
      nearM = any ? std::min(nearM, z) : z;
      farM = any ? std::max(farM, z) : z;
      any = true;
    }
  RgbImage out(w, h);
  const double span = std::max(1e-9, static_cast<double>(farM - nearM));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
      const float z = frame.depthM[i];
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      const double t = (static_cast<double>(z - nearM)) / span;  // 0 near, 1 far
      const double grey = kNearGrey + t * (kFarGrey - kNearGrey);
      if (!kept.empty() && kept[i]) {
        const double shade = grey / kNearGrey;
        out.set(x, y, static_cast<uint8_t>(kKeptR * shade), static_cast<uint8_t>(kKeptG * shade), static_cast<uint8_t>(kKeptB * shade));
      } else {
        const auto g = static_cast<uint8_t>(grey);
        out.set(x, y, g, g, g);
      }
    }
  return out;
}

}  // namespace semgrasp
