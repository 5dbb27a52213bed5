#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/geometry/view_sphere.h"

namespace semgrasp {
namespace {

TEST(ViewSphere, DefaultIsThePapers8100Directions) {
  const auto dirs = sampleViewSphere({});
  ASSERT_EQ(dirs.size(), 8100u);  // 45 latitudes (0..88) x 180 longitudes (0..358)
  EXPECT_DOUBLE_EQ(dirs.front().latDeg, 0.0);
  EXPECT_DOUBLE_EQ(dirs.front().lonDeg, 0.0);
  EXPECT_DOUBLE_EQ(dirs[1].lonDeg, 2.0);
  EXPECT_DOUBLE_EQ(dirs[180].latDeg, 2.0);
  EXPECT_DOUBLE_EQ(dirs.back().latDeg, 88.0);
  EXPECT_DOUBLE_EQ(dirs.back().lonDeg, 358.0);
}

TEST(ViewSphere, StepAndRangeAreParameters) {
  ViewSphereParams p;
  p.stepDeg = 10;
  p.latMinDeg = -90;
  p.latMaxDeg = 90;
  p.lonMaxDeg = 350;
  EXPECT_EQ(sampleViewSphere(p).size(), 19u * 36u);
}

TEST(ViewSphere, BadRangesAreRejected) {
  ViewSphereParams p;
  p.stepDeg = 0;
  EXPECT_THROW(sampleViewSphere(p), InvalidArgument);
  p = {};
  p.latMaxDeg = 95;
  EXPECT_THROW(sampleViewSphere(p), InvalidArgument);
  p = {};
  p.lonMaxDeg = 360;
  EXPECT_THROW(sampleViewSphere(p), InvalidArgument);
}

TEST(ViewSphere, DirectionConvention) {
  // lat 0 lon 0 looks from +x; lon 90 from +y; lat 90 from the zenith.
  EXPECT_LT((ViewDirection{0, 0}.unit() - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  EXPECT_LT((ViewDirection{0, 90}.unit() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_NEAR((ViewDirection{90, 0}.unit() - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(angleBetweenDeg(ViewDirection{0, 0}.unit(), ViewDirection{0, 30}.unit()), 30.0, 1e-9);
}

TEST(ViewSphere, CameraLooksAtTheCentreWithItsXAxisAlongTheLatitudeLine) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.05, -0.04, 0.0), Eigen::Vector3d(0.05, 0.04, 0.12));
  for (const ViewDirection d : {ViewDirection{0, 0}, ViewDirection{30, 125}, ViewDirection{88, 300}}) {
    const Camera cam = viewCamera(box, d, {});
    const Eigen::Matrix3d r = cam.pose.linear();
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12) << "right-handed";
    const Eigen::Vector3d toCentre = (box.center() - cam.pose.translation()).normalized();
    EXPECT_LT((r.col(2) - toCentre).norm(), 1e-12) << "depth axis along the radius at the centre";
    const double lo = d.lonDeg * M_PI / 180;
    EXPECT_LT((r.col(0) - Eigen::Vector3d(-std::sin(lo), std::cos(lo), 0)).norm(), 1e-12) << "x along the latitude line";
  }
}

TEST(ViewSphere, BackOffFitsTheBoxTightly) {
  // Every corner projects inside the field of view, and at least one touches its edge: the camera
  // is no farther than needed.
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.05, -0.04, 0.0), Eigen::Vector3d(0.07, 0.04, 0.2));
  for (const ViewDirection d : {ViewDirection{0, 0}, ViewDirection{44, 77}, ViewDirection{80, 190}}) {
    const Camera cam = viewCamera(box, d, {});
    const Eigen::Isometry3d toCam = cam.pose.inverse();
    double worst = 0;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d c = toCam * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
      ASSERT_GT(c.z(), cam.nearM);
      ASSERT_LT(c.z(), cam.farM);
      const double ux = std::abs(c.x() / c.z()) / std::tan(cam.fovXRad / 2);
      const double uy = std::abs(c.y() / c.z()) / std::tan(cam.fovYRad / 2);
      EXPECT_LE(ux, 1 + 1e-9);
      EXPECT_LE(uy, 1 + 1e-9);
      worst = std::max({worst, ux, uy});
    }
    EXPECT_NEAR(worst, 1.0, 1e-9);
  }
}

}  // namespace
}  // namespace semgrasp
