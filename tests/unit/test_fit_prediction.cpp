// The planner's fit prediction (the source's parts carried over) reads the target's own surface
// where a check needs the object's geometry: a hook's bar section. From the placed boxes alone,
// a lever's grip band reaches down its neck, the bar's centre line lands below the bar, and every
// strong hook from above is predicted not to fit.
#include <gtest/gtest.h>

#include "core/contact/grasp_placement.h"
#include "core/grasp/grasp_outcome.h"
#include "core/grasp/task_constraints.h"
#include "core/planning/fit_prediction.h"
#include "core/mesh/surface_extent.h"
#include "core/planning/part_prior.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

using test::barrett;

struct LeverHooks {
  ObjectModel lever = loadObject("handle_lever", test::modelsDir());
  PartPrior prior = sourcePartPrior(loadObject("gazebo_door_handle", test::modelsDir()));
  PlacedParts placed = placeParts(prior, lever.mesh, 0.0);
  Eigen::Vector3d margin = mappingMargin(prior, placed, 0.15);
  FitPrediction withSurface{*barrett(), "push-sideways", "handle", placed, margin, 0.0, lever.mesh};
  FitPrediction boxesOnly{*barrett(), "push-sideways", "handle", placed, margin, 0.0};
};

Contact on(const char* link, const Eigen::Vector3d& p) { return test::contactOn(link, p); }

}  // namespace

// The strongest hook `semgrasp search` finds on handle_lever (its #1 on 2026-12-23, epsilon 0.063):
// the palm 57 degrees above the bar on its -y side, fingers 1 and 2 curled under it.
TEST(FitPrediction, AHookFromAboveIsPredictedByTheTargetsSurface) {
  const LeverHooks h;
  const GraspWorld world(barrett(), h.lever.mesh, {true, 0.0});
  const Eigen::Isometry3d wrist(Eigen::Translation3d(-0.00461, -0.09636, 0.18420) *
                                Eigen::Quaterniond(-0.281310, 0.959565, 0.000655, 0.009977).normalized());
  const HandState start = barrett()->stateFromJoints(wrist, {0.0609, 0.9395, 0.3234, 0.9395, 0.3234, 0.9395, 0.3234});
  const GraspOutcome g = closeAndEvaluate(world, start);
  ASSERT_GT(g.quality.epsilon, 0.03);
  const ConstraintCheck own = checkTaskConstraint("push-sideways", h.lever, *barrett(), g.grasp.state, g.grasp.contacts);
  ASSERT_TRUE(own.ok) << own.detail;  // by the lever's own parts it is a hook
  const FitVerdict v = h.withSurface.judge(g.grasp.state, g.grasp.contacts);
  EXPECT_TRUE(v.predictable);
  EXPECT_TRUE(v.fits) << v.detail;
  EXPECT_EQ(v.shortfall, 0.0);
  // Why the surface is read: the placed box's own section puts the bar's centre too low.
  const FitVerdict b = h.boxesOnly.judge(g.grasp.state, g.grasp.contacts);
  EXPECT_FALSE(b.fits) << b.detail;
  EXPECT_NE(b.detail.find("0 curl behind the bar"), std::string::npos) << b.detail;
}

// A person would not call a fingertip pinch across the lever's bar a hook, and the prediction,
// reading the same surface, does not either.
TEST(FitPrediction, APinchOnTheLeverIsPredictedNotToFit) {
  const LeverHooks h;
  const Eigen::AlignedBox3d bar = h.lever.part("grip_mid")->box;
  const Eigen::Vector3d mid = bar.center();
  const double top = bar.max().z(), bottom = bar.min().z();
  Eigen::Isometry3d palm = Eigen::Isometry3d::Identity();  // 4 cm in front of the bar, facing it (+y)
  palm.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()).toRotationMatrix();
  palm.translation() = mid - Eigen::Vector3d(0, 0.04, 0);
  const HandState s = barrett()->stateFromDofs(palm * barrett()->palmFrame().inverse(), Eigen::VectorXd::Zero(4));
  const std::vector<Contact> pinch = {on("bh_finger_13_link", {mid.x() - 0.015, mid.y(), top}),
                                      on("bh_finger_23_link", {mid.x() + 0.015, mid.y(), top}),
                                      on("bh_finger_33_link", {mid.x(), mid.y(), bottom})};
  ASSERT_FALSE(checkTaskConstraint("push-sideways", h.lever, *barrett(), s, pinch).ok);
  const FitVerdict v = h.withSurface.judge(s, pinch);
  EXPECT_TRUE(v.predictable);
  EXPECT_FALSE(v.fits) << v.detail;
  EXPECT_GT(v.shortfall, 0.0);
}

// The cordless drill's taller battery put its grip 33 mm low by proportions, and its side handle
// stretched the grip's box across (108 mm in y), so the prediction shortened it across instead of
// along its height. A Table 1 grasp with its palm on the battery's shoulder (77-79 mm) and one with
// a fingertip on the body's lip (160-164 mm) were predicted to fit and failed the check. The
// same wrap, on the grip, is predicted to fit and passes.
TEST(FitPrediction, AWrapOnACordlessDrillsBatteryOrBodyIsNotOnItsGrip) {
  const ObjectModel drill = loadObject("gazebo_cordless_drill", test::modelsDir());
  const PartPrior prior = sourcePartPrior(loadObject("ycb_035_power_drill", test::modelsDir()));
  const PlacedParts placed = placeParts(prior, drill.mesh, 0.0);
  const FitPrediction predict(*barrett(), "hold-and-drill", "drill", placed, mappingMargin(prior, placed, 0.15), 0.0, drill.mesh);
  const Eigen::AlignedBox3d grip = drill.part("grip")->box;
  const double back = grip.min().x(), front = grip.max().x(), y = grip.center().y();
  const HandState s = barrett()->stateFromDofs(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(4));
  // Palm on the grip's back, fingers round its front: at heights hPalm and hFingers.
  auto wrap = [&](double hPalm, double hFingers) {
    return std::vector<Contact>{on("bh_base_link", {back, y, hPalm}), on("bh_finger_13_link", {front, y - 0.01, hFingers}),
                                on("bh_finger_23_link", {front, y + 0.01, hFingers}), on("bh_finger_33_link", {front, y, hFingers})};
  };
  const std::vector<Contact> onGrip = wrap(0.11, 0.12), onShoulder = wrap(0.078, 0.11), onLip = wrap(0.12, 0.162);
  ASSERT_TRUE(checkTaskConstraint("hold-and-drill", drill, *barrett(), s, onGrip).ok);
  for (const auto* c : {&onShoulder, &onLip}) ASSERT_FALSE(checkTaskConstraint("hold-and-drill", drill, *barrett(), s, *c).ok);
  EXPECT_TRUE(predict.judge(s, onGrip).fits) << predict.judge(s, onGrip).detail;
  EXPECT_FALSE(predict.judge(s, onShoulder).fits) << predict.judge(s, onShoulder).detail;
  EXPECT_FALSE(predict.judge(s, onLip).fits) << predict.judge(s, onLip).detail;
}

}  // namespace semgrasp

namespace semgrasp {

// A handset the planner has not seen, phone_fat_short stretched 1.2 times along its length and
// 0.9 across (docs/method.md, "Stretched, not scaled"): its grip is 40 % as long as the source
// handset's. Carried by proportions and shortened by the mapping margin, the predicted grip still
// reached 7 mm onto the mouthpiece's cup, and a Table 1 grasp with two contacts there failed the
// check. Kept inside the handset's waist, a pinch with a fingertip on the cup is predicted not to
// fit; the same pinch on the grip is.
TEST(FitPrediction, APinchOnAHandsetsCupIsNotOnItsGrip) {
  ObjectModel phone = loadObject("phone_fat_short", test::modelsDir());
  const Eigen::Vector3d stretch(1.2, 0.9, 1.0);
  for (Eigen::Vector3d& v : phone.mesh.vertices) v = v.cwiseProduct(stretch);
  for (PartRegion& r : phone.info.parts) r.box = Eigen::AlignedBox3d(r.box.min().cwiseProduct(stretch), r.box.max().cwiseProduct(stretch));
  const PartPrior prior = sourcePartPrior(loadObject("phone_handset", test::modelsDir()));
  const PlacedParts placed = placeParts(prior, phone.mesh, 0.0);
  const FitPrediction predict(*barrett(), "answer-call", "phone", placed, mappingMargin(prior, placed, 0.15), 0.0, phone.mesh);
  const Eigen::AlignedBox3d grip = phone.part("grip")->box;
  const double z = grip.center().z();
  const auto sides = surfaceExtent(phone.mesh, Eigen::Isometry3d::Identity(), grip, 1);  // the grip's surface across it
  ASSERT_TRUE(sides);
  const HandState s = barrett()->stateFromDofs(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(4));
  // Fingers 1 and 2 on the -y side at x1 and x2, the thumb (finger 3) on the +y side at x3.
  auto pinch = [&](double x1, double x2, double x3) {
    return std::vector<Contact>{on("bh_finger_13_link", {x1, sides->min, z}), on("bh_finger_23_link", {x2, sides->min, z}),
                                on("bh_finger_33_link", {x3, sides->max, z})};
  };
  const double cup = grip.min().x() - 0.0065;  // 1.5 mm beyond the check's slack
  const std::vector<Contact> onGrip = pinch(-0.006, 0.006, 0.0), onCup = pinch(cup, 0.006, 0.0);
  ASSERT_TRUE(checkTaskConstraint("answer-call", phone, *barrett(), s, onGrip).ok);
  ASSERT_FALSE(checkTaskConstraint("answer-call", phone, *barrett(), s, onCup).ok);
  EXPECT_TRUE(predict.judge(s, onGrip).fits) << predict.judge(s, onGrip).detail;
  EXPECT_FALSE(predict.judge(s, onCup).fits) << predict.judge(s, onCup).detail;
}

}  // namespace semgrasp
