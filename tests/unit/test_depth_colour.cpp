// The one depth colouring (depthFalseColour), shown by the PNGs and the app's view detail.
#include <gtest/gtest.h>

#include <array>

#include "core/render/depth_image.h"

namespace semgrasp {
namespace {

std::array<uint8_t, 3> pixel(const RgbImage& im, int u, int v) {
  const uint8_t* p = im.data() + 3 * (static_cast<size_t>(v) * im.width() + u);
  return {p[0], p[1], p[2]};
}

TEST(DepthColour, NearIsLightGreenFarIsRedAndTheBackgroundBlack) {
  DepthImage d;
  d.camera.width = 3;
  d.camera.height = 2;
  d.depth = {0.5f, 0.75f, 1.0f,  //
             0.0f, 0.5f, 1.0f};
  const RgbImage im = depthFalseColour(d);
  ASSERT_EQ(im.width(), 3);
  ASSERT_EQ(im.height(), 2);
  EXPECT_EQ(pixel(im, 0, 0), (std::array<uint8_t, 3>{120, 250, 60}));  // nearest
  EXPECT_EQ(pixel(im, 2, 0), (std::array<uint8_t, 3>{255, 20, 0}));    // farthest
  EXPECT_EQ(pixel(im, 0, 1), (std::array<uint8_t, 3>{0, 0, 0}));       // a miss
  // Halfway in depth is halfway in colour: red rises and green falls with depth.
  const auto mid = pixel(im, 1, 0);
  EXPECT_NEAR(mid[0], 187, 1);
  EXPECT_NEAR(mid[1], 135, 1);
  EXPECT_NEAR(mid[2], 30, 1);
  EXPECT_EQ(pixel(im, 1, 1), pixel(im, 0, 0));  // the range is the image's own
}

TEST(DepthColour, OneDepthEverywhereIsAllNearColour) {
  DepthImage d;
  d.camera.width = 2;
  d.camera.height = 1;
  d.depth = {0.3f, 0.3f};
  const RgbImage im = depthFalseColour(d);
  EXPECT_EQ(pixel(im, 0, 0), (std::array<uint8_t, 3>{120, 250, 60}));
  EXPECT_EQ(pixel(im, 1, 0), pixel(im, 0, 0));
}

}  // namespace
}  // namespace semgrasp
