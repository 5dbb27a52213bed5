// A depth frame for looking at (frame_picture.h): grey by depth, near lighter, black where there is
// no reading, the kept pixels orange; and the camera file found beside a frame (depth_frame.h).
#include <gtest/gtest.h>

#include <array>
#include <filesystem>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/render/depth_frame.h"
#include "core/render/frame_picture.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

// Reads back a pixel through the PNG writer's bytes: RgbImage keeps them row-major, 3 per pixel.
std::array<uint8_t, 3> pixel(const RgbImage& im, int x, int y) {
  const uint8_t* p = im.data() + 3 * (static_cast<size_t>(y) * static_cast<size_t>(im.width()) + static_cast<size_t>(x));
  return {p[0], p[1], p[2]};
}

TEST(FramePicture, GreyByDepthBlackWithoutAReadingKeptPixelsOrange) {
  DepthFrame f;
  f.camera.width = 4;
  f.camera.height = 1;
  f.depthM = {0.0f, 0.5f, 1.0f, 0.75f};
  const RgbImage plain = framePicture(f, {});
  EXPECT_EQ(pixel(plain, 0, 0), (std::array<uint8_t, 3>{0, 0, 0})) << "no reading";
  const auto nearest = pixel(plain, 1, 0), furthest = pixel(plain, 2, 0);
  EXPECT_EQ(nearest[0], nearest[1]);
  EXPECT_EQ(nearest[1], nearest[2]) << "grey";
  EXPECT_GT(nearest[0], furthest[0]) << "near lighter";
  EXPECT_GT(furthest[0], 0) << "the furthest reading stays apart from no reading";
  const RgbImage kept = framePicture(f, {0, 0, 0, 1});
  const auto k = pixel(kept, 3, 0);
  EXPECT_GT(k[0], k[1]);
  EXPECT_GT(k[1], k[2]) << "orange";
  EXPECT_EQ(pixel(kept, 1, 0), nearest) << "what is not kept stays grey";
  EXPECT_THROW(framePicture(f, {1, 0}), InvalidArgument);
}

TEST(FramePicture, TheCameraFileBesideAFrameIsFoundByItsName) {
  const std::string dir = test::tempDir("frame-picture-beside");
  writeFileAtomically(dir + "/scan.png", "x");
  EXPECT_EQ(cameraFileBeside(dir + "/scan.png"), "") << "no camera file yet";
  writeFileAtomically(dir + "/scan.json", "{}");
  EXPECT_EQ(cameraFileBeside(dir + "/scan.png"), dir + "/scan.json");
  EXPECT_EQ(cameraFileBeside(dir + "/scan.json"), "") << "a camera file is not its own frame's camera";
  EXPECT_EQ(cameraFileBeside(dir + "/other.png"), "");
}

}  // namespace
}  // namespace semgrasp
