// Closing the hand: contact on every finger, breakaway, no interpenetration, start collisions
// reported, links wholly inside the object detected.
#include <gtest/gtest.h>

#include <random>

#include "core/contact/pregrasp_spec.h"
#include "core/contact/auto_grasp.h"
#include "core/contact/grasp_placement.h"
#include "core/mesh/object_model.h"
#include "tests/support/test_support.h"

using namespace semgrasp;

namespace {

using test::barrett;

// The palm above the box, approach straight down, fingers open; then moved in until touching.
HandState fromAbove(const GraspWorld& w, double spread = 0.0) {
  const HandModel& h = *barrett();
  Eigen::VectorXd d = Eigen::VectorXd::Zero(4);
  d[0] = spread;
  HandState s = h.stateFromDofs(wristOnViewSphere(h, w.object().mesh().bounds().center(), {90, 0}, 0.25, 0.0), d);
  bool touched = false;
  approachToContact(w, s, 0.3, kContactGapM, &touched);
  EXPECT_TRUE(touched);
  return s;
}

double joint(const HandState& s, const char* name) {
  const HandModel& h = *barrett();
  return s.joints[h.joints()[static_cast<size_t>(h.jointIndex(name))].stateIndex];
}

}  // namespace

TEST(AutoGrasp, ClosesEveryFingerOnABoxWithoutPenetrating) {
  const GraspWorld w(barrett(), test::boxMesh({-0.03, -0.03, 0}, {0.03, 0.03, 0.16}), {true, 0.0});
  const GraspResult r = autoGrasp(w, fromAbove(w));
  EXPECT_TRUE(r.startCollisions.empty());
  ASSERT_EQ(r.fingers.size(), 3u);
  for (const auto& f : r.fingers) EXPECT_NE(f.stoppedBy.find("contact"), std::string::npos) << f.dof << ": " << f.stoppedBy;
  EXPECT_TRUE(w.collidingLinks(r.state).empty());
  int fingertipContacts = 0, palmContacts = 0;
  for (const Contact& c : r.contacts) {
    EXPECT_LE(c.gap, 1.0e-3);
    EXPECT_NEAR(c.normal.norm(), 1.0, 1e-9);
    // Every contact lies on the box surface and its normal points into the box.
    const Eigen::Vector3d inward = -c.position.cwiseProduct(Eigen::Vector3d(1, 1, 0)).normalized();
    if (c.linkName == "bh_base_link") {
      ++palmContacts;
      EXPECT_NEAR(c.position.z(), 0.16, 1e-6);
      EXPECT_LT(c.normal.z(), -0.8);  // the face, or its edge
    } else {
      if (c.linkName.find("3_link") != std::string::npos) ++fingertipContacts;
      EXPECT_GT(c.normal.dot(inward), 0.5) << c.linkName;
    }
  }
  EXPECT_GE(palmContacts, 1);
  EXPECT_GE(fingertipContacts, 3);
  EXPECT_TRUE(r.tableContacts.empty());
}

TEST(AutoGrasp, ProximalStoppedByContactLetsTheDistalCloseOn) {
  // A box wider than the finger's reach: the proximal links land on its top edges first.
  const GraspWorld w(barrett(), test::boxMesh({-0.05, -0.05, 0}, {0.05, 0.05, 0.16}), {true, 0.0});
  const GraspResult r = autoGrasp(w, fromAbove(w));
  int breakaways = 0;
  for (const auto& f : r.fingers)
    if (f.stoppedBy.rfind("proximal contact", 0) == 0) ++breakaways;
  EXPECT_GE(breakaways, 1);
  // Finger 3 at least: its distal joint has gone past where the coupling alone would put it.
  EXPECT_GT(joint(r.state, "bh_j33_joint"), 0.344262295 * joint(r.state, "bh_j32_joint") + 0.05);
  EXPECT_TRUE(w.collidingLinks(r.state).empty());
}

TEST(AutoGrasp, NoLinkEndsInsideTheMugFromManyApproaches) {
  const ObjectModel mug = loadObject("ycb_025_mug", test::modelsDir());
  const GraspWorld w(barrett(), mug.mesh, {true, 0.0});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> lat(5, 85), lon(0, 360), roll(0, 180), spread(0, 1.5);
  for (int trial = 0; trial < 6; ++trial) {
    const HandModel& h = *barrett();
    Eigen::VectorXd d = Eigen::VectorXd::Zero(4);
    d[0] = spread(rng);
    const ViewDirection dir{lat(rng), lon(rng)};
    HandState s = PregraspSpec::onViewSphere(h, dir, mug.mesh.bounds().center(), roll(rng) * M_PI / 180, 0.25, d).moveIn(w);
    const GraspResult r = autoGrasp(w, s);
    EXPECT_TRUE(w.collidingLinks(r.state).empty()) << "trial " << trial;
    for (const Contact& c : r.contacts) EXPECT_LE(c.gap, 1.0e-3);
    // The FCL distance of every link is positive: the fingers stop short of the surface.
    const auto poses = h.linkPoses(r.state);
    for (size_t l = 0; l < poses.size(); ++l) EXPECT_GT(w.linkDistance(static_cast<int>(l), poses[l]).distance, 0.0);
  }
}

// The hints a closing finger carries from step to step, and the early stop, change the work and
// not the bound: along a path from far off into contact, every link's bound is the plain one, and
// a search stopped early says only "below", truthfully.
TEST(AutoGrasp, DistanceHintsAndTheEarlyStopKeepTheBound) {
  const ObjectModel mug = loadObject("ycb_025_mug", test::modelsDir());
  const GraspWorld w(barrett(), mug.mesh, {true, 0.0});
  const HandModel& h = *barrett();
  const HandState start =
      h.stateFromDofs(wristOnViewSphere(h, mug.mesh.bounds().center(), {20, 180}, 0.25, M_PI / 2), Eigen::VectorXd::Zero(4));
  std::vector<DistanceHints> hints(h.links().size());
  int stoppedEarly = 0, nearZero = 0;
  for (int k = 0; k <= 60; ++k) {
    HandState s = start;
    s.wrist.pretranslate(s.wrist.linear().col(2) * (0.004 * k));  // 24 cm in 4 mm steps, into the mug
    const auto poses = h.linkPoses(s);
    for (size_t l = 0; l < poses.size(); ++l) {
      const int link = static_cast<int>(l);
      const double plain = w.distanceLowerBound(link, poses[l]);
      EXPECT_EQ(w.distanceLowerBound(link, poses[l], &hints[l]), plain) << "step " << k << " link " << l;
      const double stopBelow = 0.01;
      const double quick = w.distanceLowerBound(link, poses[l], &hints[l], stopBelow);
      if (quick < stopBelow) {
        EXPECT_LT(plain, stopBelow) << "step " << k << " link " << l;
        ++stoppedEarly;
      } else {
        EXPECT_EQ(quick, plain) << "step " << k << " link " << l;
      }
      if (plain == 0.0) ++nearZero;
    }
  }
  EXPECT_GT(stoppedEarly, 0);  // the path does reach the object, so both branches ran
  EXPECT_GT(nearZero, 0);
}

TEST(AutoGrasp, TheWorldCountsTheWorkOfItsCollisionTests) {
  // collisionWork, which budgets the planner's restart: none before a test, the same again for
  // the same test, and more for a link near the surface (FCL descends its hierarchy there) than
  // for one far off, where the roots' boxes are already apart.
  const GraspWorld w(barrett(), test::boxMesh({-0.03, -0.03, 0}, {0.03, 0.03, 0.16}));
  EXPECT_EQ(w.collisionWork(), 0u);
  const HandState s = fromAbove(w);
  const int palm = barrett()->linkIndex("bh_base_link");
  ASSERT_GE(palm, 0);
  const Eigen::Isometry3d near = barrett()->linkPoses(s)[static_cast<size_t>(palm)];
  Eigen::Isometry3d far = near;
  far.translation().z() += 1.0;
  const uint64_t start = w.collisionWork();
  w.linkTouches(palm, near);
  const uint64_t nearWork = w.collisionWork() - start;
  w.linkTouches(palm, near);
  EXPECT_EQ(w.collisionWork() - start, 2 * nearWork);
  const uint64_t before = w.collisionWork();
  w.linkTouches(palm, far);
  const uint64_t farWork = w.collisionWork() - before;
  EXPECT_GE(farWork, 1u);
  EXPECT_GT(nearWork, farWork);
}

TEST(AutoGrasp, StartCollisionsAreReportedNotFixed) {
  const GraspWorld w(barrett(), test::boxMesh({-0.03, -0.03, 0}, {0.03, 0.03, 0.06}), {true, 0.0});
  const HandModel& h = *barrett();
  // The palm's face 1 cm below the box top.
  HandState s = h.stateFromDofs(wristOnViewSphere(h, Eigen::Vector3d(0, 0, 0.03), {90, 0}, 0.02, 0.0),
                                Eigen::VectorXd::Zero(4));
  const GraspResult r = autoGrasp(w, s);
  ASSERT_FALSE(r.startCollisions.empty());
  EXPECT_EQ(r.startCollisions.front(), "bh_base_link");
  EXPECT_TRUE(r.state.wrist.isApprox(s.wrist));  // not moved out of the way
}

TEST(AutoGrasp, AHandWhollyInsideTheObjectCollides) {
  const GraspWorld w(barrett(), test::boxMesh({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}));
  const HandState s = barrett()->stateFromDofs(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(4));
  EXPECT_EQ(w.collidingLinks(s).size(), barrett()->links().size());
}

TEST(AutoGrasp, ApproachStopsWithinTheGap) {
  const GraspWorld w(barrett(), test::boxMesh({-0.03, -0.03, 0}, {0.03, 0.03, 0.06}));
  const HandModel& h = *barrett();
  HandState s = h.stateFromDofs(wristOnViewSphere(h, Eigen::Vector3d(0, 0, 0.03), {90, 0}, 0.2, 0.0),
                                Eigen::VectorXd::Zero(4));
  bool touched = false;
  const double travel = approachToContact(w, s, 0.3, 1e-3, &touched);
  EXPECT_TRUE(touched);
  // Palm face starts 0.17 m above the top face; it ends within 1 mm of it (fingers lie flat at the
  // palm's height, so the palm or the flat fingers touch first).
  const double palmZ = (s.wrist * h.palmFrame()).translation().z();
  EXPECT_NEAR(travel, 0.17 - (palmZ - 0.06), 1e-12);
  EXPECT_GT(palmZ - 0.06, 0.0);
  EXPECT_LT(palmZ - 0.06, 2e-3);
}

// Any URDF hand with a sidecar loads and closes the same way: a two-finger test gripper.
TEST(AutoGrasp, AnotherHandFromItsOwnUrdfAndSidecar) {
  const auto gripper = HandModel::load(test::dataDir() + "/hands/gripper/gripper.hand.json");
  EXPECT_EQ(gripper->links().size(), 3u);
  EXPECT_EQ(gripper->reportedJoints().size(), 1u);  // right follows left
  EXPECT_TRUE(gripper->tactileCells().empty());
  // A 30 mm cube between the fingers, the palm just above it: both fingers swing in to touch.
  const GraspWorld w(gripper, test::boxMesh({-0.015, -0.015, 0.0}, {0.015, 0.015, 0.03}));
  Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
  wrist.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // palm down
  wrist.translation() = Eigen::Vector3d(0, 0, 0.09);
  const GraspResult r = autoGrasp(w, gripper->stateFromDofs(wrist, Eigen::VectorXd::Zero(1)));
  ASSERT_EQ(r.fingers.size(), 1u);
  EXPECT_EQ(r.fingers[0].stoppedBy, "contact");
  EXPECT_TRUE(w.collidingLinks(r.state).empty());
  bool left = false, right = false;
  for (const Contact& c : r.contacts) {
    left |= c.linkName == "left";
    right |= c.linkName == "right";
  }
  EXPECT_TRUE(left && right);
}
