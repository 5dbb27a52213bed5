// Tactile cells: readings only where the object presses the pad, bitwise repeatable, mirrored
// for a mirrored grasp, and contacts derived from them in the hand frame.
#include <gtest/gtest.h>

#include "core/contact/pregrasp_spec.h"
#include "core/common/error.h"
#include "core/contact/auto_grasp.h"
#include "core/contact/grasp_placement.h"
#include "core/tactile/tactile_sensor.h"
#include "tests/support/test_support.h"

using namespace semgrasp;

namespace {

using test::barrett;

// A box centred under the palm, grasped from above: the scene is symmetric under x -> -x,
// which swaps fingers 1 and 2.
struct BoxGrasp {
  GraspWorld world{barrett(), test::boxMesh({-0.03, -0.03, 0}, {0.03, 0.03, 0.16}), {true, 0.0}};
  GraspResult result;
  BoxGrasp() {
    const HandModel& h = *barrett();
    HandState s = PregraspSpec::onViewSphere(h, {90, 0}, Eigen::Vector3d(0, 0, 0.08), 0.0, 0.25, Eigen::VectorXd::Zero(4)).moveIn(world);
    result = autoGrasp(world, s);
  }
};

const BoxGrasp& boxGrasp() {
  static BoxGrasp g;
  return g;
}

}  // namespace

TEST(Tactile, ReadsNothingInTheAir) {
  const GraspWorld w(barrett(), test::boxMesh({-0.03, -0.03, 0}, {0.03, 0.03, 0.16}));
  const HandModel& h = *barrett();
  const HandState s = h.stateFromDofs(wristOnViewSphere(h, Eigen::Vector3d(0, 0, 0.08), {90, 0}, 0.4, 0.0),
                                      Eigen::VectorXd::Zero(4));
  const auto r = readTactile(w, s);
  ASSERT_EQ(r.size(), 96u);
  for (double f : r) EXPECT_EQ(f, 0.0);
  EXPECT_TRUE(tactileContacts(h, s, r).empty());
}

TEST(Tactile, SameGraspSameReadingsBitwise) {
  const auto& g = boxGrasp();
  const auto a = readTactile(g.world, g.result.state);
  const auto b = readTactile(g.world, g.result.state);
  EXPECT_EQ(a, b);
  double total = 0;
  for (double f : a) total += f;
  EXPECT_GT(total, 0.0);
}

TEST(Tactile, PalmAndFingertipsPressedOnABox) {
  const auto& g = boxGrasp();
  const HandModel& h = *barrett();
  const auto r = readTactile(g.world, g.result.state);
  for (const TactilePad& pad : h.tactilePads()) {
    double sum = 0;
    for (int i = 0; i < pad.cellCount; ++i) sum += r[static_cast<size_t>(pad.firstCell + i)];
    EXPECT_GT(sum, 0.0) << pad.name;
    // A reading is at most stiffness x full layer (plus the 1 mm look-behind) x cell area.
    const TactileCell& c = h.tactileCells()[static_cast<size_t>(pad.firstCell)];
    const double bound = h.tactileModel().stiffnessNPerM3 * (h.tactileModel().thicknessM + 1e-3) * c.width * c.height;
    for (int i = 0; i < pad.cellCount; ++i) EXPECT_LE(r[static_cast<size_t>(pad.firstCell + i)], bound);
  }
  // Palm cells over the box's top face (|x|, |y| < 30 mm minus half a cell) are all pressed;
  // cells beyond its edge are not.
  for (int i = 0; i < 24; ++i) {
    const TactileCell& c = h.tactileCells()[static_cast<size_t>(i)];
    const Eigen::Vector3d p = h.linkPoses(g.result.state)[0] * c.centre;
    if (std::abs(p.x()) < 0.024 && std::abs(p.y()) < 0.024) {
      EXPECT_GT(r[static_cast<size_t>(i)], 0.0) << i;
    }
    if (std::abs(p.x()) > 0.036 || std::abs(p.y()) > 0.036) {
      EXPECT_EQ(r[static_cast<size_t>(i)], 0.0) << i;
    }
  }
}

TEST(Tactile, MirroredGraspGivesMirroredReadings) {
  const auto& g = boxGrasp();
  const HandModel& h = *barrett();
  const auto r = readTactile(g.world, g.result.state);
  const auto poses = h.linkPoses(g.result.state);
  auto world = [&](size_t i) {
    const TactileCell& c = h.tactileCells()[i];
    return Eigen::Vector3d(poses[0].inverse() * poses[static_cast<size_t>(c.link)] * c.centre);  // hand frame
  };
  // Each cell of fingers 1 and 2, and of the palm, against the cell at its mirror image.
  int compared = 0;
  for (size_t i = 0; i < 72; ++i) {
    const Eigen::Vector3d p = world(i), m(-p.x(), p.y(), p.z());  // the hand's mirror plane x = 0
    size_t best = 0;
    double bestD = 1e9;
    for (size_t k = 0; k < 72; ++k)
      if ((world(k) - m).norm() < bestD) {
        bestD = (world(k) - m).norm();
        best = k;
      }
    ASSERT_LT(bestD, 1.5e-3) << "cell " << i << " has no mirror image";
    // The palm is flat and symmetric: its mirrored cells agree to rounding. Fingers 1 and 2 carry
    // the same fingertip mesh (not a mirrored one) and it is not quite symmetric across the
    // finger (z from -10.9 to +12.1 mm), so their cells agree to 20 % or 0.05 N.
    const double tol = i < 24 ? 1e-9 : std::max(0.05, 0.2 * r[i]);
    EXPECT_NEAR(r[i], r[best], tol) << "cell " << i << " vs " << best;
    compared += r[i] > 0;
  }
  EXPECT_GT(compared, 10);
}

TEST(Tactile, ContactsDerivedInTheHandFrame) {
  const auto& g = boxGrasp();
  const HandModel& h = *barrett();
  const auto r = readTactile(g.world, g.result.state);
  const auto tcs = tactileContacts(h, g.result.state, r);
  bool palm = false;
  for (const auto& t : tcs) {
    EXPECT_GT(t.force, 0.0);
    EXPECT_NEAR(t.normal.norm(), 1.0, 1e-9);
    if (t.padName == "palm") {
      palm = true;
      EXPECT_NEAR(t.position.z(), 0.060, 1e-5);  // on the palm face, hand frame
      EXPECT_GT(t.normal.z(), 0.999);
      EXPECT_LT(t.position.head<2>().norm(), 0.01);  // centred: the box is centred under the palm
    }
  }
  EXPECT_TRUE(palm);
  EXPECT_THROW(tactileContacts(h, g.result.state, std::vector<double>(5, 0.0)), InvalidArgument);
}
