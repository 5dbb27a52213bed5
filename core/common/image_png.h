#pragma once
// A small 8-bit RGB image with PNG output (libpng), for depth views, plots and test images.
#include <cstdint>
#include <string>
#include <vector>

namespace semgrasp {

class RgbImage {
 public:
  RgbImage(int width, int height, uint8_t r = 0, uint8_t g = 0, uint8_t b = 0);
  int width() const { return w_; }
  int height() const { return h_; }
  void set(int x, int y, uint8_t r, uint8_t g, uint8_t b);
  void fillRect(int x0, int y0, int x1, int y1, uint8_t r, uint8_t g, uint8_t b);
  // Text in a built-in 5x7 pixel font (digits, letters, a few signs), scaled by `scale`.
  void drawText(int x, int y, const std::string& text, int scale, uint8_t r, uint8_t g, uint8_t b);
  void savePng(const std::string& path) const;  // atomic
  // The pixels, row-major, 3 bytes (r, g, b) each, rows not padded: for handing to a GUI toolkit.
  const uint8_t* data() const { return px_.data(); }

 private:
  int w_, h_;
  std::vector<uint8_t> px_;
};

}  // namespace semgrasp
