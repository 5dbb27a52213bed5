// The colour scene renderer: what is drawn where (pinhole projection, depth test, framing,
// image orientation), colours and shading, translucency, determinism across threads. Every
// test saves its image to the test output folder (scene_*.png) for looking at.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "core/common/error.h"
#include "core/mesh/object_model.h"
#include "core/render/scene_renderer.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

const Eigen::Vector3f kRed{1, 0, 0}, kGreen{0, 1, 0}, kBlue{0, 0, 1}, kGrey{0.6f, 0.6f, 0.6f};

// At the origin looking along world +z (the camera frame is the world frame).
Camera forwardCamera(int w = 160, int h = 120) {
  Camera cam;
  cam.width = w;
  cam.height = h;
  cam.fovYRad = 40.0 * M_PI / 180.0;
  cam.fovXRad = 2.0 * std::atan(std::tan(0.5 * cam.fovYRad) * w / h);
  cam.nearM = 0.05;
  cam.farM = 5.0;
  return cam;
}

double srgbToLinear(uint8_t s) {
  const double c = s / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

bool isWhite(const uint8_t* px) { return px[0] == 255 && px[1] == 255 && px[2] == 255; }

void save(const SceneImage& img, const std::string& name) {
  img.toRgbImage().savePng(test::outputDir() + "/scene_" + name + ".png");
}

// Coverage-weighted centroid (pixel-centre coordinates) of a red shape on white: red keeps
// G = 0 under any shading, so 1 - linear G is the fraction of the pixel covered.
Eigen::Vector2d redCentroid(const SceneImage& img) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double total = 0;
  for (int v = 0; v < img.height; ++v) {
    for (int u = 0; u < img.width; ++u) {
      const double w = 1.0 - srgbToLinear(img.at(u, v)[1]);
      sum += w * Eigen::Vector2d(u + 0.5, v + 0.5);
      total += w;
    }
  }
  return total > 0 ? Eigen::Vector2d(sum / total) : Eigen::Vector2d(-1, -1);
}

TEST(SceneRenderer, RedCubeIsRedAtTheCentreWithLambertShadingAndBackgroundAtTheCorners) {
  const TriangleMesh cube = test::boxMesh({-0.05, -0.05, 0.45}, {0.05, 0.05, 0.55});
  Scene scene;
  scene.meshes.push_back({&cube, Eigen::Isometry3d::Identity(), kRed, {}, 1.0f});
  const Camera cam = forwardCamera();
  const SceneImage img = renderScenePixels(scene, cam);
  save(img, "red_cube");
  ASSERT_EQ(img.width, 160);
  ASSERT_EQ(img.height, 120);
  const uint8_t* c = img.at(80, 60);
  // The face toward the camera: ambient 0.25 + diffuse 0.75 cos(light, normal), the light
  // direction (-0.35, -0.5, -1) normalised, gives 0.890 linear = 242 in sRGB.
  EXPECT_NEAR(c[0], 242, 3);
  EXPECT_EQ(c[1], 0);
  EXPECT_EQ(c[2], 0);
  for (const auto& [u, v] : {std::pair{0, 0}, {159, 0}, {0, 119}, {159, 119}}) {
    EXPECT_TRUE(isWhite(img.at(u, v))) << u << "," << v;
  }
}

TEST(SceneRenderer, DepthTestHidesWhatIsBehindWhateverTheDrawingOrder) {
  const TriangleMesh wall = test::boxMesh({-0.1, -0.1, 0.6}, {0.1, 0.1, 0.62});
  Scene scene;
  scene.meshes.push_back({&wall, Eigen::Isometry3d::Identity(), kGrey, {}, 1.0f});
  scene.spheres.push_back({{0, 0, 0.4}, 0.03, kBlue});  // spheres are drawn after meshes
  const SceneImage front = renderScenePixels(scene, forwardCamera());
  save(front, "sphere_in_front");
  EXPECT_LT(front.at(80, 60)[0], 20);
  EXPECT_GT(front.at(80, 60)[2], 150);
  EXPECT_EQ(front.at(80, 20)[0], front.at(80, 20)[2]);  // grey wall around the sphere

  scene.spheres[0].centre.z() = 0.8;  // behind the wall: drawn last, yet hidden
  const SceneImage behind = renderScenePixels(scene, forwardCamera());
  save(behind, "sphere_behind");
  EXPECT_EQ(behind.at(80, 60)[0], behind.at(80, 60)[2]);
  EXPECT_GT(behind.at(80, 60)[0], 100);
}

TEST(SceneRenderer, ProjectionMatchesThePinholeCamera) {
  // Non-square pixels (fx != fy), an off-centre principal axis, a turned and moved camera.
  Camera cam = forwardCamera(200, 120);
  cam.fovXRad = 60.0 * M_PI / 180.0;
  cam.pose = Eigen::Translation3d(0.1, -0.2, 0.3) *
             Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized());
  for (const Eigen::Vector3d& pc : {Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(0.08, -0.05, 0.4),
                                    Eigen::Vector3d(-0.2, 0.1, 0.6)}) {
    Scene scene;
    scene.spheres.push_back({cam.pose * pc, 0.004, kRed});
    const SceneImage img = renderScenePixels(scene, cam);
    const Eigen::Vector2d expected(cam.fx() * pc.x() / pc.z() + cam.cx(),
                                   cam.fy() * pc.y() / pc.z() + cam.cy());
    const Eigen::Vector2d got = redCentroid(img);
    EXPECT_LT((got - expected).norm(), 0.2)
        << "expected " << expected.transpose() << " got " << got.transpose();
    if (pc.x() > 0) save(img, "pinhole_point");
  }
}

TEST(SceneRenderer, FramedCameraSeesTheWholeObject) {
  const ObjectModel mug = loadObject("mug_wide", test::modelsDir());
  Scene scene;
  scene.meshes.push_back({&mug.mesh, Eigen::Isometry3d::Identity(), kGrey, {}, 1.0f});
  int index = 0;
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(1, 0, 0.3), Eigen::Vector3d(-1, -1, 1),
                                     Eigen::Vector3d(0.2, -1, -0.5), Eigen::Vector3d(0, 0, 1)}) {
    const Camera cam = frameScene(scene, dir, 160, 120);
    EXPECT_NEAR(cam.fx(), cam.fy(), 1e-9);
    const SceneImage img = renderScenePixels(scene, cam);
    save(img, "framed_" + std::to_string(index++));
    size_t object = 0;
    for (int v = 0; v < img.height; ++v) {
      for (int u = 0; u < img.width; ++u) {
        if (isWhite(img.at(u, v))) continue;
        ++object;
        const bool border = u == 0 || v == 0 || u == img.width - 1 || v == img.height - 1;
        EXPECT_FALSE(border) << "object pixel on the border at " << u << "," << v;
      }
    }
    EXPECT_GT(object, img.rgb.size() / 3 / 8) << "the object fills too little of the view";
  }
}

// Mean position of the pixels of a saturated primary colour (channel 0 red, 1 green, 2 blue).
Eigen::Vector2d centroidOf(const SceneImage& img, int channel) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double n = 0;
  for (int v = 0; v < img.height; ++v) {
    for (int u = 0; u < img.width; ++u) {
      const uint8_t* px = img.at(u, v);
      bool match = px[channel] > 150;
      for (int ch = 0; ch < 3; ++ch) match = match && (ch == channel || px[ch] < 60);
      if (match) sum += Eigen::Vector2d(u, v), ++n;
    }
  }
  return n > 0 ? Eigen::Vector2d(sum / n) : Eigen::Vector2d(-1, -1);
}

TEST(SceneRenderer, FramedCameraHasWorldZUp) {
  Scene scene;
  scene.spheres.push_back({{0, 0, 0.1}, 0.01, kRed});
  scene.spheres.push_back({{0, 0, 0}, 0.01, kBlue});
  int index = 0;
  for (const Eigen::Vector3d& dir :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 2, 1.5), Eigen::Vector3d(0.3, -1, -0.8)}) {
    const SceneImage img = renderScenePixels(scene, frameScene(scene, dir, 100, 100));
    save(img, "z_up_" + std::to_string(index++));
    const Eigen::Vector2d red = centroidOf(img, 0), blue = centroidOf(img, 2);
    ASSERT_GE(red.minCoeff(), 0);
    ASSERT_GE(blue.minCoeff(), 0);
    EXPECT_NEAR(red.x(), blue.x(), 1.0);  // the vertical stays vertical
    EXPECT_LT(red.y() + 20, blue.y()) << "world +z is not up in the image";
  }
}

TEST(SceneRenderer, StraightDownViewHasWorldXRightAndYUp) {
  Scene scene;
  scene.spheres.push_back({{0.1, 0, 0}, 0.01, kRed});
  scene.spheres.push_back({{0, 0.1, 0}, 0.01, kBlue});
  scene.spheres.push_back({{0, 0, 0}, 0.01, kGreen});
  const Camera cam = frameScene(scene, {0, 0, 1}, 120, 120);
  const SceneImage img = renderScenePixels(scene, cam);
  save(img, "top_down_axes");
  const Eigen::Vector2d origin = (cam.pose.inverse() * Eigen::Vector3d::Zero()).hnormalized();
  const Eigen::Vector2d o(cam.fx() * origin.x() + cam.cx(), cam.fy() * origin.y() + cam.cy());
  EXPECT_GT(img.at(static_cast<int>(o.x()) + 30, static_cast<int>(o.y()))[0], 150);  // red right
  EXPECT_GT(img.at(static_cast<int>(o.x()), static_cast<int>(o.y()) - 30)[2], 150);  // blue up
}

TEST(SceneRenderer, PerTriangleColoursAppear) {
  const TriangleMesh box = test::boxMesh({-0.05, -0.05, 0}, {0.05, 0.05, 0.1});
  SceneMesh m{&box, Eigen::Isometry3d::Identity(), kGrey, {}, 1.0f};
  for (const Eigen::Vector3i& t : box.triangles) {
    const bool top = box.vertices[t[0]].z() > 0.05 && box.vertices[t[1]].z() > 0.05 &&
                     box.vertices[t[2]].z() > 0.05;
    m.triangleColours.push_back(top ? kGreen : kGrey);
  }
  Scene scene;
  scene.meshes.push_back(m);
  const SceneImage top = renderScenePixels(scene, frameScene(scene, {0, 0, 1}, 100, 100));
  save(top, "triangle_colours_top");
  EXPECT_GT(top.at(50, 50)[1], 150);
  EXPECT_LT(top.at(50, 50)[0], 20);
  const SceneImage side = renderScenePixels(scene, frameScene(scene, {1, 0.3, 0.6}, 100, 100));
  save(side, "triangle_colours_side");
  bool green = false, grey = false;
  for (int v = 0; v < side.height; ++v) {
    for (int u = 0; u < side.width; ++u) {
      const uint8_t* px = side.at(u, v);
      green |= px[1] > 150 && px[0] < 20;
      grey |= !isWhite(px) && px[0] == px[1] && px[1] == px[2];
    }
  }
  EXPECT_TRUE(green && grey);

  m.triangleColours.pop_back();
  scene.meshes[0] = m;
  EXPECT_THROW(renderScenePixels(scene, forwardCamera()), InvalidArgument);
}

TEST(SceneRenderer, TranslucentMeshShowsWhatIsInside) {
  const TriangleMesh box = test::boxMesh({-0.06, -0.06, 0.4}, {0.06, 0.06, 0.52});
  Scene scene;
  scene.meshes.push_back({&box, Eigen::Isometry3d::Identity(), kRed, {}, 0.4f});
  scene.spheres.push_back({{0, 0, 0.46}, 0.03, kBlue});
  const SceneImage img = renderScenePixels(scene, forwardCamera());
  save(img, "translucent");
  const uint8_t* c = img.at(80, 60);
  EXPECT_GT(c[0], 100);  // the red box in front ...
  EXPECT_GT(c[2], 100);  // ... over the blue sphere inside
  EXPECT_LT(c[1], 60);
  const uint8_t* side = img.at(80, 20);  // box without the sphere: red over white
  EXPECT_GT(side[0], 200);
  EXPECT_GT(side[1], 60);
}

// A crude two-finger hand on a translucent mug, its contacts and friction cones, on the table.
Scene graspScene(const TriangleMesh& mug, const std::vector<TriangleMesh>& hand) {
  Scene scene;
  const Eigen::Vector3f skin{0.85f, 0.6f, 0.35f};
  for (const TriangleMesh& link : hand) {
    scene.meshes.push_back({&link, Eigen::Isometry3d::Identity(), skin, {}, 1.0f});
  }
  scene.meshes.push_back({&mug, Eigen::Isometry3d::Identity(), {0.3f, 0.5f, 0.9f}, {}, 0.45f});
  for (const double side : {-1.0, 1.0}) {
    const Eigen::Vector3d contact(-0.022, side * 0.052, 0.035), inward(0, -side, 0);
    scene.spheres.push_back({contact, 0.004, kRed});
    scene.segments.push_back({contact, contact + 0.03 * inward, 0.0012, kGreen});
    for (int k = 0; k < 8; ++k) {
      const double a = k * M_PI / 4;
      const Eigen::Vector3d edge = inward + 0.4 * Eigen::Vector3d(std::cos(a), 0, std::sin(a));
      scene.segments.push_back(
          {contact, contact + 0.025 * edge.normalized(), 0.0, {0.1f, 0.6f, 0.1f}});
    }
  }
  scene.drawGroundGrid = true;
  return scene;
}

std::vector<TriangleMesh> crudeHand() {
  return {test::boxMesh({-0.047, -0.08, 0.10}, {0.003, 0.08, 0.115}),     // palm
          test::boxMesh({-0.032, -0.068, 0.02}, {-0.012, -0.056, 0.10}),  // fingers
          test::boxMesh({-0.032, 0.056, 0.02}, {-0.012, 0.068, 0.10})};
}

TEST(SceneRenderer, SameSceneGivesTheSamePixelsOnAnyThread) {
  const ObjectModel mug = loadObject("mug_wide", test::modelsDir());
  const std::vector<TriangleMesh> hand = crudeHand();
  const Scene scene = graspScene(mug.mesh, hand);
  const Camera cam = frameScene(scene, {1, -1.4, 0.9}, 320, 240);
  const SceneImage a = renderScenePixels(scene, cam);
  save(a, "grasp_demo");
  EXPECT_EQ(a.rgb, renderScenePixels(scene, cam).rgb);
  std::vector<SceneImage> results(2);
  std::vector<std::thread> threads;
  threads.reserve(2);
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] { results[t] = renderScenePixels(scene, cam); });
  }
  for (auto& th : threads) th.join();
  for (const SceneImage& r : results) EXPECT_EQ(r.rgb, a.rgb);
  // The RgbImage form is the same image.
  renderScene(scene, frameScene(scene, {-1, 0.5, 0.4}, 320, 240))
      .savePng(test::outputDir() + "/scene_grasp_demo_2.png");
}

TEST(SceneRenderer, BadInputIsRejected) {
  Scene scene;
  EXPECT_THROW(frameScene(scene, {1, 0, 0}, 100, 100), InvalidArgument);  // empty
  scene.spheres.push_back({});
  EXPECT_THROW(frameScene(scene, {0, 0, 0}, 100, 100), InvalidArgument);
  EXPECT_THROW(frameScene(scene, {1, 0, 0}, 0, 100), InvalidArgument);
  scene.meshes.push_back({});
  EXPECT_THROW(renderScenePixels(scene, forwardCamera()), InvalidArgument);  // null mesh
}

}  // namespace
}  // namespace semgrasp
