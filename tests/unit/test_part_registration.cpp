// The registration alternative to the part prior's rules (part_registration.h), its surface
// samples, and the agreement measure that compares them (part_agreement.h).
#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/surface_samples.h"
#include "core/planning/part_agreement.h"
#include "core/planning/part_registration.h"
#include "tools/shapes/handle_builder.h"
#include "tools/shapes/primitives.h"

namespace semgrasp {
namespace {

TriangleMesh boxOn(const Eigen::Vector3d& size, const Eigen::Vector3d& centreXY = Eigen::Vector3d::Zero()) {
  TriangleMesh m = shapes::roundedBox(size);
  m.transform(Eigen::Isometry3d(Eigen::Translation3d(centreXY + Eigen::Vector3d(0, 0, 0.5 * size.z()))));
  return m;
}

TEST(SurfaceSamples, AreOnTheSurfaceSpreadByAreaAndSeeded) {
  TriangleMesh two;  // two triangles in z = 0, areas 1 : 3
  two.vertices = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {2, 0, 0}, {5, 0, 0}, {2, 2, 0}};
  two.triangles = {{0, 1, 2}, {3, 4, 5}};
  const auto a = surfaceSamples(two, 4000, 3);
  ASSERT_EQ(a.size(), 4000u);
  int onSmall = 0;
  for (const auto& p : a) {
    EXPECT_EQ(p.z(), 0.0);
    const bool small = p.x() < 2.0 && p.y() <= 1.0 - 0.5 * p.x() + 1e-12;
    const bool large = p.x() >= 2.0 - 1e-12 && p.y() <= (5.0 - p.x()) * 2.0 / 3.0 + 1e-9;
    EXPECT_TRUE(small || large) << p.transpose();
    onSmall += small;
  }
  EXPECT_NEAR(onSmall / 4000.0, 0.25, 0.03);
  EXPECT_EQ(surfaceSamples(two, 4000, 3), a);
  EXPECT_NE(surfaceSamples(two, 4000, 4), a);
  EXPECT_TRUE(surfaceSamples(TriangleMesh{}, 10, 1).empty());
}

TEST(PartRegistration, RecoversAPerAxisScaleAndOffset) {
  const TriangleMesh source = boxOn({0.10, 0.04, 0.06});
  TriangleMesh target = boxOn({0.13, 0.032, 0.066}, {0.01, -0.005, 0});
  const SurfaceRegistration reg = registerSurfaces(source, target);
  EXPECT_NEAR(reg.map.scale.x(), 1.3, 0.02);
  EXPECT_NEAR(reg.map.scale.y(), 0.8, 0.02);
  EXPECT_NEAR(reg.map.scale.z(), 1.1, 0.02);
  EXPECT_NEAR(reg.map.offset.x(), 0.01, 1e-3);
  EXPECT_NEAR(reg.map.offset.y(), -0.005, 1e-3);
  EXPECT_EQ(reg.map.offset.z(), 0.0);
  EXPECT_LT(reg.rmsM, 1e-3);
}

// What proportions cannot do: a target with a piece the source lacks (as a bar's second post is
// to a lever). Its bounding box is longer, so proportions stretch the source's block over the
// plate; the trimmed registration leaves the rod unmatched and carries the block onto the block.
TEST(PartRegistration, CarriesAPartByItsSurfaceNotByTheBoundingBox) {
  TriangleMesh source = boxOn({0.10, 0.04, 0.01});
  source.append(boxOn({0.02, 0.04, 0.03}, {-0.04, 0, 0}));  // a block at -x, standing on the plate
  TriangleMesh target = source;
  target.append(boxOn({0.03, 0.004, 0.004}, {0.065, 0, 0}));  // a thin rod beyond the plate at +x
  const std::vector<PartRegion> parts{{"block", Eigen::AlignedBox3d(Eigen::Vector3d(-0.05, -0.02, 0.0), Eigen::Vector3d(-0.03, 0.02, 0.03))}};
  const SurfaceRegistration reg = registerSurfaces(source, target);
  EXPECT_NEAR(reg.map.scale.x(), 1.0, 0.01);  // proportions: 1.3
  const CarriedParts carried = carryPartsByLabels(source, parts, target, reg);
  ASSERT_EQ(carried.parts.size(), 1u);
  EXPECT_TRUE(carried.labelled[0]);
  const Eigen::AlignedBox3d& own = parts[0].box;
  EXPECT_NEAR(carried.parts[0].box.min().x(), own.min().x(), 0.002);
  EXPECT_NEAR(carried.parts[0].box.max().x(), own.max().x(), 0.002);  // proportions: -0.024
  EXPECT_NEAR(carried.parts[0].box.max().z(), own.max().z(), 0.002);
  // A box no target point matches is its box mapped.
  const std::vector<PartRegion> air{{"air", Eigen::AlignedBox3d(Eigen::Vector3d(0.0, -0.01, 0.05), Eigen::Vector3d(0.01, 0.01, 0.06))}};
  const CarriedParts none = carryPartsByLabels(source, air, target, reg);
  EXPECT_FALSE(none.labelled[0]);
  EXPECT_FALSE(none.parts[0].box.isEmpty());
}

TEST(PartAgreement, IsOneForTheSameBoxAndZeroForADisjointOne) {
  const TriangleMesh m = boxOn({0.10, 0.04, 0.06});
  const Eigen::AlignedBox3d left(Eigen::Vector3d(-0.06, -0.03, -0.01), Eigen::Vector3d(0.0, 0.03, 0.07));
  const Eigen::AlignedBox3d right(Eigen::Vector3d(0.0, -0.03, -0.01), Eigen::Vector3d(0.06, 0.03, 0.07));
  const auto same = partAgreement(m, {{"p", left}}, {{"p", left}, {"q", right}});
  ASSERT_EQ(same.size(), 1u);
  EXPECT_EQ(same[0].iou, 1.0);
  EXPECT_GT(same[0].ownSamples, 8000);
  const auto disjoint = partAgreement(m, {{"p", left}}, {{"p", right}});
  EXPECT_EQ(disjoint[0].iou, 0.0);
  EXPECT_NEAR(disjoint[0].centreErrorM, 0.06, 1e-9);
  EXPECT_TRUE(partAgreement(m, {{"p", left}}, {{"q", right}}).empty());  // matched by name only
}

}  // namespace
}  // namespace semgrasp
