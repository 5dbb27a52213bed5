// A trial view from a far sensor (far_sensor_view.h): its camera has the sensor's focal length
// and sees the whole object, the object covers fewer pixels the further the sensor stands (as
// 1 / distance^2), and its points read as a frame's come back to the map's distance.
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/map/far_sensor_view.h"
#include "core/mesh/object_model.h"
#include "core/render/depth_renderer.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

size_t objectPixels(const DepthImage& img) {
  size_t n = 0;
  for (const float z : img.depth) n += z > 0.0f;
  return n;
}

TEST(FarSensorView, TheCameraHasTheSensorsFocalLengthAndSeesTheWholeObject) {
  const ObjectModel mug = loadObject("mujoco_mug", test::modelsDir());
  const Eigen::AlignedBox3d box = mug.mesh.bounds();
  const ViewDirection dir{30.0, 120.0};
  const Camera cam = farSensorCamera(box, dir, {.distanceM = 1.0});
  EXPECT_NEAR(cam.fx(), kKinectPixelsPerRad, 1e-6);  // exact by construction; 1e-6 px for the tan/atan round trip
  EXPECT_NEAR(cam.fy(), kKinectPixelsPerRad, 1e-6);
  EXPECT_NEAR((cam.pose.translation() - box.center()).norm(), 1.0, 1e-12);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c = cam.pose.inverse() * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    EXPECT_LT(std::abs(cam.fx() * c.x() / c.z()), 0.5 * cam.width) << k;
    EXPECT_LT(std::abs(cam.fy() * c.y() / c.z()), 0.5 * cam.height) << k;
  }
  // A mug some 10 cm across, 1 m from a Kinect, spans fewer pixels than the 128 of the map's views.
  EXPECT_LT(cam.width, 128);
  EXPECT_THROW(farSensorCamera(box, dir, {.distanceM = 0.01}), InvalidArgument);  // inside the mug's box
  EXPECT_THROW(farSensorCamera(box, dir, {.distanceM = 1.0, .pixelsPerRad = 0.0}), InvalidArgument);
}

TEST(FarSensorView, FurtherAwayTheObjectCoversFewerPixelsAndComesBackToTheMapsDistance) {
  const ObjectModel mug = loadObject("mujoco_mug", test::modelsDir());
  auto renderer = makeEmbreeRenderer(mug.mesh);
  const ViewDirection dir{30.0, 120.0};
  const size_t at1 = objectPixels(renderer->render(farSensorCamera(mug.mesh.bounds(), dir, {.distanceM = 1.0})));
  const size_t at15 = objectPixels(renderer->render(farSensorCamera(mug.mesh.bounds(), dir, {.distanceM = 1.5})));
  // Pixels on the object fall as 1 / distance^2: 2.25 times fewer at 1.5 m; 10 % for the
  // silhouette's pixels, which do not scale exactly.
  EXPECT_NEAR(static_cast<double>(at1) / static_cast<double>(at15), 2.25, 0.225);
  const CameraParams mapCamera;  // the map's own: 128 x 128 pixels, backed off to fit the box
  const FrameView far = farSensorView(*renderer, mug.mesh, dir, {.distanceM = 1.0}, SensorNoise{}, 0);
  EXPECT_NEAR(far.direction.latDeg, dir.latDeg, 3.0);  // from the visible points' centre: within 3 deg (frame_estimate.h)
  const std::vector<Eigen::Vector3d> moved = atMapDistance(far, mapCamera);
  double seen = 0, back = 0;
  for (size_t i = 0; i < moved.size(); ++i) {
    seen += far.points[i].z();
    back += moved[i].z();
  }
  const double mapDistance = (viewCamera(mug.mesh.bounds(), dir, mapCamera).pose.translation() - mug.mesh.bounds().center()).norm();
  EXPECT_GT(seen / static_cast<double>(moved.size()), 0.9);  // as seen: about a metre away
  EXPECT_NEAR(back / static_cast<double>(moved.size()), mapDistance, 0.3 * mapDistance);  // moved: at the map's distance, give or take the mug's depth
}

}  // namespace
}  // namespace semgrasp
