// Depth frames as sensors write them (depth_frame.h): the 16-bit PNG and the camera file round
// trip, what is not a depth frame is refused naming the file, and the shape context of a frame's
// points is the rendered view's.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/image_png.h"
#include "core/features/shape_context.h"
#include "core/geometry/view_sphere.h"
#include "core/mesh/object_model.h"
#include "core/render/depth_frame.h"
#include "core/render/depth_renderer.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

DepthImage mugView(const ViewDirection& dir) {
  const ObjectModel mug = loadObject("mujoco_mug", test::modelsDir());
  auto r = makeEmbreeRenderer(mug.mesh);
  return r->render(viewCamera(mug.mesh.bounds(), dir, CameraParams{}));
}

// `message` of what `f` throws as FileError, or "" when it throws nothing.
template <class F>
std::string fileError(F f) {
  try {
    f();
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

// PNG's chunk CRC (ISO 3309, as zlib's crc32), bit by bit.
uint32_t crc32Of(const std::string& bytes) {
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xFFFFFFFFu;
}

// The PNG's bytes with one more chunk after IHDR (its CRC computed as a writer would).
std::string withChunk(const std::string& png, const std::string& type, const std::string& data) {
  std::string chunk;
  const uint32_t n = static_cast<uint32_t>(data.size());
  for (int s = 24; s >= 0; s -= 8) chunk += static_cast<char>((n >> s) & 0xFF);
  const std::string body = type + data;
  chunk += body;
  const uint32_t crc = crc32Of(body);
  for (int s = 24; s >= 0; s -= 8) chunk += static_cast<char>((crc >> s) & 0xFF);
  const size_t afterHeader = 8 + 8 + 13 + 4;  // signature, IHDR's length and type, its 13 bytes, CRC
  return png.substr(0, afterHeader) + chunk + png.substr(afterHeader);
}

TEST(DepthFrame, APngAndItsCameraRoundTripToTheMillimetre) {
  const DepthImage view = mugView({30.0, 60.0});
  const DepthFrame f = frameOfView(view);
  const std::string dir = test::tempDir("depth-frame");
  writeDepthPng16(dir + "/f.png", f.camera.width, f.camera.height, f.depthM, kMillimetre);
  writeSensorCamera(dir + "/c.json", f.camera);
  const DepthFrame back = loadDepthFrame(dir + "/f.png", dir + "/c.json");
  ASSERT_EQ(back.depthM.size(), f.depthM.size());
  size_t hits = 0;
  for (size_t i = 0; i < f.depthM.size(); ++i) {
    EXPECT_NEAR(back.depthM[i], f.depthM[i], 0.5e-3 + 1e-6) << "pixel " << i;
    EXPECT_EQ(back.depthM[i] > 0.0f, f.depthM[i] > 0.0f) << "pixel " << i;
    hits += f.depthM[i] > 0.0f;
  }
  EXPECT_GT(hits, 1000u);
  EXPECT_DOUBLE_EQ(back.camera.fx, f.camera.fx);
  EXPECT_DOUBLE_EQ(back.camera.cy, f.camera.cy);
  EXPECT_TRUE(back.camera.worldFromCamera.isApprox(f.camera.worldFromCamera, 1e-12));
  // A pixel's back-projection lands where the rendered view's does.
  for (int v = 0; v < f.camera.height; v += 7)
    for (int u = 0; u < f.camera.width; u += 7)
      if (view.hit(u, v)) {
        EXPECT_LT((back.point(u, v) - view.point(u, v)).norm(), 1e-3);
      }
}

TEST(DepthFrame, ThePointsFeatureIsTheRenderedViews) {
  const DepthImage view = mugView({40.0, 200.0});
  std::vector<Eigen::Vector3d> pts;
  for (int v = 0; v < view.camera.height; ++v)
    for (int u = 0; u < view.camera.width; ++u)
      if (view.hit(u, v)) pts.push_back(view.point(u, v));
  const Feature a = shapeContext(view), b = shapeContextOfPoints(pts);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_LT(chi2Distance(a.data(), b.data(), static_cast<int>(a.size())), 1e-3);
  // Another view's feature is far from it: the comparison can fail.
  const Feature c = shapeContext(mugView({40.0, 20.0}));
  EXPECT_GT(chi2Distance(a.data(), c.data(), static_cast<int>(a.size())), 0.02);
}

TEST(DepthFrame, WhatIsNotADepthFrameIsRefusedNamingTheFile) {
  const std::string dir = test::tempDir("depth-frame-bad");
  const DepthFrame f = frameOfView(mugView({30.0, 60.0}));
  writeDepthPng16(dir + "/good.png", f.camera.width, f.camera.height, f.depthM, kMillimetre);
  writeSensorCamera(dir + "/c.json", f.camera);
  const std::string good = readFileBytes(dir + "/good.png");
  int w = 0, h = 0;
  auto read = [&](const std::string& name) { return fileError([&] { readDepthPng16(dir + "/" + name, kMillimetre, &w, &h); }); };
  RgbImage(8, 8).savePng(dir + "/rgb.png");
  EXPECT_NE(read("rgb.png").find("8-bit colour PNG"), std::string::npos) << read("rgb.png");
  writeFileAtomically(dir + "/half.png", good.substr(0, good.size() / 2));
  EXPECT_NE(read("half.png").find("half.png"), std::string::npos);
  EXPECT_NE(read("half.png").find("truncated"), std::string::npos) << read("half.png");
  writeFileAtomically(dir + "/text.png", "depth in millimetres\n");
  EXPECT_NE(read("text.png").find("is not a PNG"), std::string::npos);
  writeFileAtomically(dir + "/srgb.png", withChunk(good, "sRGB", std::string(1, '\0')));
  EXPECT_NE(read("srgb.png").find("sRGB"), std::string::npos) << read("srgb.png");
  std::string gamma = {0, 0, static_cast<char>(0xB1), static_cast<char>(0x8F)};  // 45455: gamma 1/2.2
  writeFileAtomically(dir + "/gamma.png", withChunk(good, "gAMA", gamma));
  EXPECT_NE(read("gamma.png").find("gamma"), std::string::npos) << read("gamma.png");
  EXPECT_EQ(read("good.png"), "");
  // The frame's size must be its camera's.
  writeDepthPng16(dir + "/small.png", 4, 4, std::vector<float>(16, 0.5f), kMillimetre);
  EXPECT_NE(fileError([&] { loadDepthFrame(dir + "/small.png", dir + "/c.json"); }).find("4 x 4"), std::string::npos);
  // Depths a 16-bit millimetre frame cannot hold are refused, not wrapped.
  EXPECT_THROW(writeDepthPng16(dir + "/far.png", 1, 1, {70.0f}, kMillimetre), InvalidArgument);
  EXPECT_THROW(writeDepthPng16(dir + "/nan.png", 1, 1, {std::nanf("")}, kMillimetre), InvalidArgument);
}

// Masks as segmenters write them: 8-bit grey, 16-bit grey with small values, colour with an alpha
// channel (a transparent pixel is not the object); one of another size than the frame is refused.
TEST(DepthFrame, AMaskIsReadAsWrittenAndMustBeTheFramesSize) {
  const std::string seeds = test::dataDir() + "/../fuzz/corpus/mask_png/";
  auto count = [](const std::vector<uint8_t>& m) { return std::count_if(m.begin(), m.end(), [](uint8_t b) { return b != 0; }); };
  const auto grey = readMaskPng(seeds + "grey8.png", 16, 16);
  EXPECT_EQ(count(grey), 64);  // the 8 x 8 patch
  EXPECT_NE(grey[static_cast<size_t>(4 * 16 + 4)], 0);
  EXPECT_EQ(grey[0], 0);
  EXPECT_EQ(count(readMaskPng(seeds + "grey16.png", 16, 16)), 4 * 16) << "a 16-bit value of 1 marks the object";
  const auto rgba = readMaskPng(seeds + "rgba8.png", 16, 16);
  EXPECT_EQ(count(rgba), 8 * 16) << "the opaque red half only";
  EXPECT_NE(rgba[0], 0);
  EXPECT_EQ(rgba[15], 0);
  EXPECT_NE(fileError([&] { readMaskPng(seeds + "small.png", 16, 16); }).find("is 8 x 8 pixels; a mask must be the frame's size, 16 x 16"),
            std::string::npos);
}

TEST(DepthFrame, ABadCameraFileIsRefusedNamingTheField) {
  const std::string dir = test::tempDir("depth-camera-bad");
  auto camera = [&](const std::string& text) {
    writeFileAtomically(dir + "/c.json", text);
    return fileError([&] { readSensorCamera(dir + "/c.json"); });
  };
  const std::string pose = R"("world_from_camera": {"position": [0, 0, 1], "quaternion_wxyz": [1, 0, 0, 0]})";
  const std::string head = R"({"format": "semgrasp-camera", "version": 1, "width": 640, "height": 480, )";
  EXPECT_EQ(camera(head + R"("fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5, )" + pose + "}"), "");
  EXPECT_NE(camera(head + R"("fy": 525, "cx": 319.5, "cy": 239.5, )" + pose + "}").find("\"fx\""), std::string::npos);
  EXPECT_NE(camera(head + R"("fx": -1, "fy": 525, "cx": 319.5, "cy": 239.5, )" + pose + "}").find("positive"), std::string::npos);
  EXPECT_NE(camera(head + R"("fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5})").find("world_from_camera"), std::string::npos);
  EXPECT_NE(camera(head + R"("fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5, "world_from_camera": {"position": [0, 0, 1], "quaternion_wxyz": [2, 0, 0, 0]}})")
                .find("unit quaternion"),
            std::string::npos);
  EXPECT_NE(camera(R"({"format": "semgrasp-camera", "version": 2})").find("version 2"), std::string::npos);
  EXPECT_NE(camera(R"({"fx": 525})").find("not a camera file"), std::string::npos);
  // fuzz_camera_json's finding: a format that is not a string escaped as the JSON library's own
  // type error, naming no file.
  EXPECT_NE(camera(R"({"format": 727, "version": 1})").find("not a camera file"), std::string::npos);
  EXPECT_NE(camera(R"([1, 2])").find("not a camera file"), std::string::npos);
  EXPECT_NE(camera(head + R"("fx": NaN})").find("not valid JSON"), std::string::npos);
}

}  // namespace
}  // namespace semgrasp
