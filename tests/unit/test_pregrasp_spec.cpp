// The one pre-grasp (PregraspSpec): on the view sphere, clear at its start distance from five
// directions around the mug, then moved in to contact along the approach axis; backed off from
// a grasp, the same wrist as the arithmetic it replaced.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/error.h"
#include "core/contact/grasp_placement.h"
#include "core/contact/pregrasp_spec.h"
#include "core/mesh/object_model.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

// The smallest distance from any hand link to the object.
double handGap(const GraspWorld& world, const HandState& s) {
  const std::vector<Eigen::Isometry3d> poses = world.hand().linkPoses(s);
  double gap = std::numeric_limits<double>::infinity();
  for (size_t l = 0; l < poses.size(); ++l)  // a link with no geometry is infinitely far
    gap = std::min(gap, world.linkDistance(static_cast<int>(l), poses[l]).distance);
  return gap;
}

TEST(PregraspSpec, TheStartDistanceIsTheBoundingRadiusPlusTheClearancePlusTheAimsOffset) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.03, -0.04, 0.0), Eigen::Vector3d(0.03, 0.04, 0.24));
  const double radius = 0.5 * std::sqrt(0.06 * 0.06 + 0.08 * 0.08 + 0.24 * 0.24);
  EXPECT_NEAR(approachStartDistance(box, box.center()), radius + kApproachClearM, 1e-12);
  EXPECT_NEAR(approachStartDistance(box, box.center() + Eigen::Vector3d(0, 0.05, 0)), radius + kApproachClearM + 0.05, 1e-12);
}

TEST(PregraspSpec, StartsClearAndStopsWithinTheGapFromFiveDirections) {
  const ObjectModel mug = loadObject("ycb_025_mug", test::modelsDir());
  const GraspWorld world(test::barrett(), mug.mesh, {});
  const Eigen::AlignedBox3d box = mug.mesh.bounds();
  const Eigen::VectorXd open = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(test::barrett()->dofs().size()));
  for (const ViewDirection dir : {ViewDirection{0, 0}, ViewDirection{30, 90}, ViewDirection{60, 200}, ViewDirection{90, 0},
                                  ViewDirection{-45, 300}}) {
    const double distance = approachStartDistance(box, box.center());
    const PregraspSpec spec = PregraspSpec::onViewSphere(world.hand(), dir, box.center(), 0.3, distance, open);
    EXPECT_EQ(spec.travel, distance);
    EXPECT_EQ(spec.gap, kContactGapM);
    const HandState start = spec.start(world.hand());
    EXPECT_TRUE(start.wrist.isApprox(wristOnViewSphere(world.hand(), box.center(), dir, distance, 0.3), 0.0)) << "the same wrist";
    EXPECT_GT(handGap(world, start), 0.01) << dir.latDeg << ", " << dir.lonDeg << ": the open hand starts clear";
    bool touched = false;
    const HandState s = spec.moveIn(world, &touched);
    EXPECT_TRUE(touched) << dir.latDeg << ", " << dir.lonDeg;
    EXPECT_LE(handGap(world, s), kContactGapM + 1e-6) << dir.latDeg << ", " << dir.lonDeg;
    EXPECT_TRUE(world.collidingLinks(s).empty()) << dir.latDeg << ", " << dir.lonDeg;
    // It moved only along the approach axis: the palm's orientation is the start's.
    EXPECT_TRUE(palmPose(world.hand(), s).linear().isApprox(palmPose(world.hand(), start).linear(), 1e-12));
  }
  // An empty DOF vector is the open hand; one of the wrong size is refused.
  PregraspSpec bare = PregraspSpec::onViewSphere(world.hand(), {30, 90}, box.center(), 0.0, 0.3, {});
  EXPECT_EQ(bare.start(world.hand()).joints, world.hand().stateFromDofs(bare.wrist, open).joints);
  bare.dofs = Eigen::VectorXd::Zero(2);
  EXPECT_ANY_THROW(bare.start(world.hand()));
  EXPECT_THROW(PregraspSpec::onViewSphere(world.hand(), {30, 90}, box.center(), 0.0, -0.1, {}), InvalidArgument);
}

// Backed off from a grasp along its approach and moved in again: the hand comes back to the
// surface it left, as a robot re-placing a grasp does; a negative distance is refused.
TEST(PregraspSpec, BackedOffFromAGraspComesBackToItsSurface) {
  const ObjectModel mug = loadObject("ycb_025_mug", test::modelsDir());
  const GraspWorld world(test::barrett(), mug.mesh, {});
  const HandModel& hand = world.hand();
  const Eigen::AlignedBox3d box = mug.mesh.bounds();
  const HandState touching =
      PregraspSpec::onViewSphere(hand, {20, 180}, box.center(), M_PI / 2, approachStartDistance(box, box.center()), {}).moveIn(world);
  const Eigen::Isometry3d palm = palmPose(hand, touching);
  const PregraspSpec back = PregraspSpec::backedOff(hand, palm, 0.05, 0.02, {});
  EXPECT_DOUBLE_EQ(back.travel, 0.07);
  const Eigen::Isometry3d startPalm = palmPose(hand, back.start(hand));
  EXPECT_NEAR((startPalm.translation() - palm.translation()).norm(), 0.05, 1e-12);
  EXPECT_NEAR((palm.translation() - startPalm.translation()).normalized().dot(palm.linear().col(2)), 1.0, 1e-12) << "back along -z";
  bool touched = false;
  const HandState again = back.moveIn(world, &touched);
  EXPECT_TRUE(touched);
  EXPECT_NEAR((palmPose(hand, again).translation() - palm.translation()).norm(), 0.0, 0.2e-3) << "back on the surface it left";
  EXPECT_THROW(PregraspSpec::backedOff(hand, palm, -0.01, 0.0, {}), InvalidArgument);
}

}  // namespace
}  // namespace semgrasp
