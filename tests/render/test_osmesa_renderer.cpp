// The OSMesa depth backend on its own: known depths, the image convention, threads.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>

#include "core/common/error.h"
#include "core/render/depth_renderer.h"
#include "core/render/osmesa_loader.h"
#include "core/render/scene_renderer.h"
#include "core/geometry/view_sphere.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

// A camera at height `z` above the origin looking straight down (-z of the object): camera x is
// object +x, camera y (down the image) is object -y, so object +y appears in the upper rows.
Camera topCamera(double z, int w = 128, int h = 128) {
  Camera cam;
  cam.width = w;
  cam.height = h;
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitX();
  r.col(1) = -Eigen::Vector3d::UnitY();
  r.col(2) = -Eigen::Vector3d::UnitZ();
  cam.pose.linear() = r;
  cam.pose.translation() = Eigen::Vector3d(0, 0, z);
  cam.nearM = 0.3;
  cam.farM = 0.7;
  return cam;
}

// Depth error budget of the rasteriser: 24-bit depth over near..far = 0.3..0.7 m quantises z at
// 0.4 m to ~2e-8 m, and float vertex transforms add ~0.5 m * 6e-8 = 3e-8 m. 1 µm is 30x that.
constexpr double kDepthTolM = 1e-6;

TEST(OSMesaRenderer, BoxTopFaceHasKnownDepthAndBackgroundIsZero) {
  const TriangleMesh box = test::boxMesh({-0.05, -0.05, 0.0}, {0.05, 0.05, 0.1});
  auto renderer = makeOSMesaRenderer(box);
  EXPECT_EQ(renderer->kind(), RendererKind::OSMesa);
  const Camera cam = topCamera(0.5);
  const DepthImage img = renderer->render(cam);

  ASSERT_EQ(img.depth.size(), 128u * 128u);
  EXPECT_NEAR(img.at(64, 64), 0.4, kDepthTolM);  // top face z = 0.1 seen from z = 0.5
  EXPECT_NEAR(img.point(64, 64).z(), 0.4, kDepthTolM);
  EXPECT_EQ(img.at(0, 0), 0.0f);
  EXPECT_EQ(img.at(127, 0), 0.0f);
  EXPECT_EQ(img.at(0, 127), 0.0f);
  EXPECT_EQ(img.at(127, 127), 0.0f);

  // The silhouette is the top face: pixels whose centre ray lands more than half a pixel inside
  // it read 0.4, those more than half a pixel outside read 0 (the exact edge is a tie rule).
  const double halfPx = 0.5 * 0.4 / cam.fx();
  size_t checked = 0;
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector3d p = cam.pixelRay(u, v) * 0.4;
      const double inside = 0.05 - std::max(std::abs(p.x()), std::abs(p.y()));
      if (inside > halfPx) {
        ASSERT_NEAR(img.at(u, v), 0.4, kDepthTolM) << "pixel " << u << "," << v;
        ++checked;
      } else if (inside < -halfPx) {
        ASSERT_EQ(img.at(u, v), 0.0f) << "pixel " << u << "," << v;
      }
    }
  }
  EXPECT_GT(checked, 500u);
}

TEST(OSMesaRenderer, ImageIsNotFlippedOrMirrored) {
  // A small box at object +x, +y must appear right (u > cx) and up (v < cy), on a non-square
  // image whose size must be kept.
  const TriangleMesh box = test::boxMesh({0.02, 0.02, 0.0}, {0.06, 0.04, 0.05});
  auto renderer = makeOSMesaRenderer(box);
  const Camera cam = topCamera(0.5, 96, 64);
  const DepthImage img = renderer->render(cam);
  ASSERT_EQ(img.depth.size(), 96u * 64u);
  EXPECT_EQ(img.camera.width, 96);
  EXPECT_EQ(img.camera.height, 64);
  ASSERT_GT(img.hitCount(), 0u);
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      if (!img.hit(u, v)) continue;
      EXPECT_GT(u, cam.width / 2);
      EXPECT_LT(v, cam.height / 2);
      // Back-projection lands on the box (top face or the sides seen in perspective).
      const Eigen::Vector3d p = cam.pose * img.point(u, v);
      EXPECT_LT(box.bounds().exteriorDistance(p), kDepthTolM) << p.transpose();
    }
  }
}

TEST(OSMesaRenderer, EmptyMeshIsRejected) {
  EXPECT_THROW(makeOSMesaRenderer(TriangleMesh{}), InvalidArgument);
}

std::vector<Camera> someViews(const Eigen::AlignedBox3d& bounds) {
  std::vector<Camera> cams;
  for (const double lat : {0.0, 30.0, 60.0, 88.0}) {
    for (const double lon : {0.0, 70.0, 200.0}) cams.push_back(viewCamera(bounds, {lat, lon}, {}));
  }
  return cams;
}

TEST(OSMesaRenderer, SizeChangesGiveTheSameImagesAsFreshRenderers) {
  const TriangleMesh box = test::boxMesh({-0.04, -0.03, 0.0}, {0.04, 0.03, 0.12});
  CameraParams small;
  small.width = 64;
  small.height = 48;
  const Camera a = viewCamera(box.bounds(), {30, 40}, {});
  const Camera b = viewCamera(box.bounds(), {30, 40}, small);
  auto reused = makeOSMesaRenderer(box);
  const DepthImage a1 = reused->render(a);
  const DepthImage b1 = reused->render(b);
  const DepthImage a2 = reused->render(a);
  EXPECT_EQ(b1.depth.size(), 64u * 48u);
  EXPECT_EQ(a1.depth, a2.depth);
  EXPECT_EQ(b1.depth, makeOSMesaRenderer(box)->render(b).depth);
}

// Mesa loses about 200 bytes per context even when it is destroyed (tests/lsan.supp), so a
// leak report cannot show that ours are: the count of live contexts does.
TEST(OSMesaRenderer, EveryContextIsDestroyed) {
  const int before = osmesa::liveContexts();
  const TriangleMesh box = test::boxMesh({-0.04, -0.03, 0.0}, {0.04, 0.03, 0.12});
  {
    auto renderer = makeOSMesaRenderer(box);
    EXPECT_EQ(osmesa::liveContexts(), before + 1);
    renderer->render(viewCamera(box.bounds(), {30, 40}, {}));
  }
  EXPECT_EQ(osmesa::liveContexts(), before) << "the depth renderer's context";
  Scene scene;
  scene.meshes.push_back({&box, Eigen::Isometry3d::Identity(), {0.8f, 0.1f, 0.1f}, {}, 1.0f});
  renderScenePixels(scene, viewCamera(box.bounds(), {30, 40}, {}));
  EXPECT_EQ(osmesa::liveContexts(), before) << "the scene renderer's context";
}

TEST(OSMesaRenderer, TwoThreadsGiveTheSameImagesAsOne) {
  const TriangleMesh box = test::boxMesh({-0.04, -0.03, 0.0}, {0.04, 0.03, 0.12});
  const std::vector<Camera> cams = someViews(box.bounds());
  std::vector<DepthImage> reference;
  {
    auto r = makeOSMesaRenderer(box);
    for (const Camera& c : cams) reference.push_back(r->render(c));
  }
  // Each thread owns its renderer (contexts are created on the main thread, rendered on the
  // workers) and renders every view a few times, so the two really overlap.
  constexpr int kRounds = 5;
  std::vector<std::vector<DepthImage>> results(2);
  std::vector<std::unique_ptr<DepthRenderer>> renderers;
  renderers.push_back(makeOSMesaRenderer(box));
  renderers.push_back(makeOSMesaRenderer(box));
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      for (int round = 0; round < kRounds; ++round) {
        for (const Camera& c : cams) results[t].push_back(renderers[t]->render(c));
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < 2; ++t) {
    ASSERT_EQ(results[t].size(), cams.size() * kRounds);
    for (size_t i = 0; i < results[t].size(); ++i) {
      EXPECT_EQ(results[t][i].depth, reference[i % cams.size()].depth)
          << "thread " << t << " image " << i;
    }
  }
}

TEST(OSMesaRenderer, RenderTimeIsReported) {
  // Not a benchmark: prints the time per 128x128 view so a regression is visible in the log.
  const TriangleMesh box = test::boxMesh({-0.04, -0.03, 0.0}, {0.04, 0.03, 0.12});
  auto r = makeOSMesaRenderer(box);
  const std::vector<Camera> cams = someViews(box.bounds());
  r->render(cams[0]);  // first use compiles llvmpipe's shaders
  const auto t0 = std::chrono::steady_clock::now();
  for (const Camera& c : cams) r->render(c);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "OSMesa: " << ms / static_cast<double>(cams.size())
            << " ms per 128x128 view (box)\n";
  RecordProperty("ms_per_view", std::to_string(ms / static_cast<double>(cams.size())));
}

}  // namespace
}  // namespace semgrasp
