// The one start of a hand from outside the object (approachFromViewSphere): clear at its start
// distance from five directions around the mug, then moved in to contact along the approach axis.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/contact/grasp_placement.h"
#include "core/contact/view_sphere_approach.h"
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

TEST(ViewSphereApproach, TheStartDistanceIsTheBoundingRadiusPlusTheClearancePlusTheAimsOffset) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.03, -0.04, 0.0), Eigen::Vector3d(0.03, 0.04, 0.24));
  const double radius = 0.5 * std::sqrt(0.06 * 0.06 + 0.08 * 0.08 + 0.24 * 0.24);
  EXPECT_NEAR(approachStartDistance(box, box.center()), radius + kApproachClearM, 1e-12);
  EXPECT_NEAR(approachStartDistance(box, box.center() + Eigen::Vector3d(0, 0.05, 0)), radius + kApproachClearM + 0.05, 1e-12);
}

TEST(ViewSphereApproach, StartsClearAndStopsWithinTheGapFromFiveDirections) {
  const ObjectModel mug = loadObject("ycb_025_mug", test::modelsDir());
  const GraspWorld world(test::barrett(), mug.mesh, {});
  const Eigen::AlignedBox3d box = mug.mesh.bounds();
  const Eigen::VectorXd open = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(test::barrett()->dofs().size()));
  const double gap = 1e-3;
  for (const ViewDirection dir : {ViewDirection{0, 0}, ViewDirection{30, 90}, ViewDirection{60, 200}, ViewDirection{90, 0},
                                  ViewDirection{-45, 300}}) {
    const ViewSphereApproach a{dir, box.center(), 0.3, approachStartDistance(box, box.center())};
    const HandState start = world.hand().stateFromDofs(wristOnViewSphere(world.hand(), a.aim, a.direction, a.distance, a.rollRad), open);
    EXPECT_GT(handGap(world, start), 0.01) << dir.latDeg << ", " << dir.lonDeg << ": the open hand starts clear";
    bool touched = false;
    const HandState s = approachFromViewSphere(world, a, open, gap, &touched);
    EXPECT_TRUE(touched) << dir.latDeg << ", " << dir.lonDeg;
    EXPECT_LE(handGap(world, s), gap + 1e-6) << dir.latDeg << ", " << dir.lonDeg;
    EXPECT_TRUE(world.collidingLinks(s).empty()) << dir.latDeg << ", " << dir.lonDeg;
    // It moved only along the approach axis: the palm's orientation is the start's.
    EXPECT_TRUE(palmPose(world.hand(), s).linear().isApprox(palmPose(world.hand(), start).linear(), 1e-12));
  }
}

}  // namespace
}  // namespace semgrasp
