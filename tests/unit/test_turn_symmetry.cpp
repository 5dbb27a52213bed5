// The turn symmetry an approach error is judged up to: measured from a mesh, it must find a bar's
// and a box's half turn and a can's many, and none on a mug (its handle) or a lever (one neck).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/common/error.h"
#include "core/map/approach_eval.h"
#include "core/mesh/object_model.h"
#include "core/mesh/turn_symmetry.h"
#include "tests/support/test_support.h"
#include "tools/shapes/handle_builder.h"
#include "tools/shapes/mesh_ops.h"
#include "tools/shapes/primitives.h"

namespace semgrasp {
namespace {

const Eigen::Isometry3d kId = Eigen::Isometry3d::Identity();

}  // namespace

TEST(TurnSymmetry, FindsTheHalfTurnOfABarAndABoxAndNoneOfALever) {
  shapes::BarHandleParams bp;  // other dimensions than the bundled bar's
  bp.barLength = 0.21;
  bp.postSpacing = 0.17;
  bp.barRadius = 0.012;
  const auto bar = shapes::buildBarHandle(bp, "bar", "target", "");
  EXPECT_GE(turnAgreement(bar.mesh, kId, M_PI), kTurnSymmetric);
  EXPECT_LT(turnAgreement(bar.mesh, kId, M_PI / 2), 0.5);  // a quarter turn puts the bar across itself
  EXPECT_EQ(turnSymmetryOrder(bar.mesh), 2);
  // Off the origin and turned: the axis is the box's vertical, wherever the object stands.
  const Eigen::Isometry3d placed = shapes::translation({0.3, -0.2, 0.0}) * shapes::rotation(Eigen::Vector3d::UnitZ(), 0.4);
  EXPECT_EQ(turnSymmetryOrder(bar.mesh, placed), 2);
  // As a scan would give it: every vertex moved by a seeded 0.5 mm error.
  TriangleMesh scanned = bar.mesh;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.0005);
  for (Eigen::Vector3d& v : scanned.vertices) v += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  EXPECT_EQ(turnSymmetryOrder(scanned), 2);
  const TriangleMesh box = shapes::roundedBox({0.05, 0.12, 0.02}, 0.004);
  EXPECT_EQ(turnSymmetryOrder(box), 2);
  const TriangleMesh cube = shapes::roundedBox({0.06, 0.06, 0.04}, 0.004);
  EXPECT_EQ(turnSymmetryOrder(cube, kId, 6), 4);  // a quarter turn, not a sixth
  // A three-sided prism: its axis is not its box's centre, and a third of a turn maps it onto itself.
  const TriangleMesh prism = shapes::lathe({{0.0, 0.0}, {0.04, 0.0}, {0.04, 0.05}, {0.0, 0.05}}, 3);
  EXPECT_EQ(turnSymmetryOrder(prism), 3);
  shapes::LeverHandleParams lp;
  const auto lever = shapes::buildLeverHandle(lp, "lever", "target", "");
  EXPECT_EQ(turnSymmetryOrder(lever.mesh), 1);
  EXPECT_LT(turnAgreement(lever.mesh, kId, M_PI), 0.8);
}

TEST(TurnSymmetry, ACanHasEveryTurnAndAMugsHandleBreaksThem) {
  const TriangleMesh can = shapes::cylinder(0.035, 0.12, 64);
  EXPECT_EQ(turnSymmetryOrder(can), kAnyTurnOrder);
  // A knob (a head on a neck on a rose) too; a box or a prism, whose turns are few, is not.
  const auto knob = shapes::buildKnobHandle(shapes::KnobHandleParams{}, "knob", "trial", "");
  EXPECT_EQ(turnSymmetryOrder(knob.mesh), kAnyTurnOrder);
  EXPECT_EQ(turnSymmetryOrder(shapes::roundedBox({0.05, 0.05, 0.05}), kId, 8), 4);
  // Up to it, only the latitude is wrong: every heading is right.
  const Eigen::Vector3d truth = ViewDirection{30, 0}.unit(), est = ViewDirection{35, 123}.unit();
  EXPECT_NEAR(angleUpToTurnsDeg(est, truth, kAnyTurnOrder), 5.0, 0.3);
  EXPECT_GE(turnAgreement(can, kId, 0.3), kTurnSymmetric);
  for (const char* mug : {"ycb_025_mug", "mujoco_mug", "mug_wide", "mug_thin_concave"}) {
    const ObjectModel m = loadObject(mug, test::modelsDir());
    EXPECT_EQ(turnSymmetryOrder(m.mesh), 1) << mug;
    for (int n = 2; n <= 8; ++n) EXPECT_LT(turnAgreement(m.mesh, kId, 2 * M_PI / n), 0.96) << mug << " turn 360/" << n;
  }
}

TEST(TurnSymmetry, TheBundledObjectsThatLookTheSameAfterAHalfTurn) {
  for (const char* name : {"handle_bar", "handle_lever", "gazebo_door_handle", "phone_fat_short", "phone_thin_grip",
                           "phone_handset", "drill_compact", "gazebo_cordless_drill", "ycb_035_power_drill"}) {
    const ObjectModel m = loadObject(name, test::modelsDir());
    std::printf("%s: half turn %.3f, order %d\n", name, turnAgreement(m.mesh, kId, M_PI), turnSymmetryOrder(m.mesh));  // for docs/method.md
  }
  EXPECT_EQ(turnSymmetryOrder(loadObject("handle_bar", test::modelsDir()).mesh), 2);
  EXPECT_EQ(turnSymmetryOrder(loadObject("phone_fat_short", test::modelsDir()).mesh), 2);
  EXPECT_EQ(turnSymmetryOrder(loadObject("handle_lever", test::modelsDir()).mesh), 1);
  EXPECT_EQ(turnSymmetryOrder(loadObject("gazebo_cordless_drill", test::modelsDir()).mesh), 1);
}

TEST(TurnSymmetry, TheErrorUpToTurnsIsTheNearestTurnedTruth) {
  const Eigen::Vector3d truth = Eigen::Vector3d(1, 0, 1).normalized();
  const Eigen::Vector3d opposite = Eigen::Vector3d(-1, 0, 1).normalized();  // the truth after a half turn
  EXPECT_NEAR(angleUpToTurnsDeg(opposite, truth, 1), 90.0, 1e-9);
  EXPECT_NEAR(angleUpToTurnsDeg(opposite, truth, 2), 0.0, 1e-6);
  EXPECT_NEAR(angleUpToTurnsDeg(truth, truth, 2), 0.0, 1e-6);
  const Eigen::Vector3d side = Eigen::Vector3d(0, 1, 1).normalized();  // a quarter turn: no help from a half turn
  EXPECT_NEAR(angleUpToTurnsDeg(side, truth, 2), 60.0, 1e-6);
  EXPECT_NEAR(angleUpToTurnsDeg(side, truth, 4), 0.0, 1e-6);
  EXPECT_THROW(angleUpToTurnsDeg(side, truth, 0), InvalidArgument);
}

}  // namespace semgrasp
