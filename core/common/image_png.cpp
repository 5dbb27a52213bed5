#include "core/common/image_png.h"

#include <png.h>

#include <algorithm>
#include <cstdio>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/font5x7.h"

namespace semgrasp {

RgbImage::RgbImage(int width, int height, uint8_t r, uint8_t g, uint8_t b) : w_(width), h_(height) {
  if (width <= 0 || height <= 0) throw InvalidArgument("image size must be positive");
  px_.resize(static_cast<size_t>(width) * height * 3);
  for (size_t i = 0; i < px_.size(); i += 3) {
    px_[i] = r;
    px_[i + 1] = g;
    px_[i + 2] = b;
  }
}

void RgbImage::set(int x, int y, uint8_t r, uint8_t g, uint8_t b) {
  if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
  const size_t i = (static_cast<size_t>(y) * w_ + x) * 3;
  px_[i] = r;
  px_[i + 1] = g;
  px_[i + 2] = b;
}

void RgbImage::fillRect(int x0, int y0, int x1, int y1, uint8_t r, uint8_t g, uint8_t b) {
  for (int y = std::max(0, y0); y < std::min(h_, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(w_, x1); ++x) set(x, y, r, g, b);
  }
}

void RgbImage::drawText(int x, int y, const std::string& text, int scale, uint8_t r, uint8_t g, uint8_t b) {
  for (const char c : text) {
    const auto cols = glyph5x7(c);
    for (int cx = 0; cx < 5; ++cx) {
      for (int cy = 0; cy < 7; ++cy) {
        if ((cols[static_cast<size_t>(cx)] >> cy) & 1U) fillRect(x + cx * scale, y + cy * scale, x + (cx + 1) * scale, y + (cy + 1) * scale, r, g, b);
      }
    }
    x += 6 * scale;
  }
}

void RgbImage::savePng(const std::string& path) const {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(w_);
  img.height = static_cast<png_uint_32>(h_);
  img.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&img, nullptr, &size, 0, px_.data(), 0, nullptr)) {
    throw FileError(path, std::string("PNG encoding failed: ") + img.message);
  }
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&img, bytes.data(), &size, 0, px_.data(), 0, nullptr)) {
    throw FileError(path, std::string("PNG encoding failed: ") + img.message);
  }
  bytes.resize(size);
  writeFileAtomically(path, bytes);
}

}  // namespace semgrasp
