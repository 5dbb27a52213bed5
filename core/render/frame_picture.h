#pragma once
// A sensor's depth frame for looking at, with the pixels a cut kept: depth in grey (near light,
// far dark, over the frame's own range of readings; black where there is no reading) and the kept
// pixels in orange over it, lighter where nearer, so the object stands out from what was cut away.
#include <cstdint>
#include <vector>

#include "core/common/image_png.h"
#include "core/render/depth_frame.h"

namespace semgrasp {

// `kept`: one per pixel (row-major), non-zero for a kept pixel; empty: none. Throws
// InvalidArgument when it has another size than the frame.
RgbImage framePicture(const DepthFrame& frame, const std::vector<uint8_t>& kept);

}  // namespace semgrasp
