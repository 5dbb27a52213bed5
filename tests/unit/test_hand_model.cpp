// The Barrett model: structure, forward kinematics against hand-computed positions, coupling,
// limits, bad input, and the tactile layout.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/hand/hand_model.h"
#include "tests/support/test_support.h"

using namespace semgrasp;

namespace {

using test::barrett;

Eigen::Vector3d jointOrigin(const HandModel& h, const HandState& s, const std::string& joint) {
  const auto poses = h.linkPoses(s);
  const HandJoint& j = h.joints()[static_cast<size_t>(h.jointIndex(joint))];
  return poses[static_cast<size_t>(j.parentLink)] * j.origin.translation();
}

HandState dofs(double spread, double f1, double f2, double f3) {
  Eigen::VectorXd d(4);
  d << spread, f1, f2, f3;
  return barrett()->stateFromDofs(Eigen::Isometry3d::Identity(), d);
}

}  // namespace

TEST(HandModel, BarrettStructure) {
  const auto& h = *barrett();
  EXPECT_EQ(h.links().size(), 10u);
  EXPECT_EQ(h.movableCount(), 8);  // spread of F1 and F2, three proximal, three distal
  EXPECT_EQ(h.dofs().size(), 4u);
  ASSERT_EQ(h.reportedJoints().size(), 7u);  // the paper's 7 joint angles
  EXPECT_EQ(h.tactileCells().size(), 96u);
  ASSERT_EQ(h.tactilePads().size(), 4u);
  for (const auto& p : h.tactilePads()) EXPECT_EQ(p.cellCount, 24);
  EXPECT_EQ(h.links()[0].name, "bh_base_link");
  EXPECT_NEAR(h.palmFrame().translation().z(), 0.060, 1e-12);
}

// Hand-computed from the URDF: finger 3's knuckle frame is Rz(-pi/2) at z = 0.0252; the proximal
// joint sits at (-0.05, 0, 0.0339) in it, so at (0, 0.05, 0.0591) in the palm; flexion turns the
// finger about +x (palm frame); the distal joint is (-0.069936, 0.003, 0) further along.
TEST(HandModel, ForwardKinematicsMatchesHandComputedPositions) {
  const auto& h = *barrett();
  for (double th : {0.0, 0.5, M_PI / 2, 2.0}) {
    const HandState s = dofs(0, 0, 0, th);
    const Eigen::Vector3d prox = jointOrigin(h, s, "bh_j32_joint");
    EXPECT_NEAR((prox - Eigen::Vector3d(0, 0.05, 0.0591)).norm(), 0, 1e-6);
    const Eigen::Vector3d dist = jointOrigin(h, s, "bh_j33_joint");
    const Eigen::Vector3d expect(0, 0.05 + 0.069936 * std::cos(th) - 0.003 * std::sin(th),
                                 0.0591 + 0.069936 * std::sin(th) + 0.003 * std::cos(th));
    EXPECT_NEAR((dist - expect).norm(), 0, 1e-5) << "flexion " << th;
  }
  // Spread pi/2 swings fingers 1 and 2 out to -x and +x.
  const HandState s = dofs(M_PI / 2, 0, 0, 0);
  EXPECT_NEAR((jointOrigin(h, s, "bh_j12_joint") - Eigen::Vector3d(-0.075, 0, 0.0591)).norm(), 0, 1e-4);
  EXPECT_NEAR((jointOrigin(h, s, "bh_j22_joint") - Eigen::Vector3d(0.075, 0, 0.0591)).norm(), 0, 1e-4);
}

TEST(HandModel, FingersOneAndTwoAreMirrorImagesForAnySpread) {
  const auto& h = *barrett();
  for (double spread : {0.0, 0.4, 1.3, 3.0}) {
    const HandState s = dofs(spread, 0.9, 0.9, 0.0);
    for (const auto& [a, b] : {std::pair{"bh_j12_joint", "bh_j22_joint"}, std::pair{"bh_j13_joint", "bh_j23_joint"}}) {
      const Eigen::Vector3d pa = jointOrigin(h, s, a), pb = jointOrigin(h, s, b);
      EXPECT_NEAR((pa - Eigen::Vector3d(-pb.x(), pb.y(), pb.z())).norm(), 0, 1e-4) << spread;
    }
  }
}

TEST(HandModel, DistalFollowsProximalAtTheChosenRatioAndStopsAtItsLimit) {
  const auto& h = *barrett();
  const HandState s = dofs(0.3, 1.0, 2.0, 2.44);
  auto joint = [&](const char* n) { return s.joints[h.joints()[static_cast<size_t>(h.jointIndex(n))].stateIndex]; };
  EXPECT_DOUBLE_EQ(joint("bh_j11_joint"), 0.3);
  EXPECT_DOUBLE_EQ(joint("bh_j21_joint"), 0.3);  // locked to finger 1's spread
  EXPECT_NEAR(joint("bh_j13_joint"), 0.344262295, 1e-9);
  EXPECT_NEAR(joint("bh_j23_joint"), 2.0 * 0.344262295, 1e-9);
  EXPECT_NEAR(joint("bh_j33_joint"), 0.84, 1e-6);  // 2.44 x 0.3443 = 0.84: the ranges agree
}

TEST(HandModel, StateFromJointsRejectsBadValuesByName) {
  const auto& h = *barrett();
  const std::vector<double> ok{0.5, 1.0, 0.3, 1.0, 0.3, 1.0, 0.3};
  const HandState s = h.stateFromJoints(Eigen::Isometry3d::Identity(), ok);
  EXPECT_DOUBLE_EQ(s.joints[h.joints()[static_cast<size_t>(h.jointIndex("bh_j21_joint"))].stateIndex], 0.5);
  auto bad = ok;
  bad[2] = 1.5;  // distal beyond 0.84
  try {
    h.stateFromJoints(Eigen::Isometry3d::Identity(), bad);
    FAIL() << "out-of-range joint accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("bh_j13_joint"), std::string::npos) << e.what();
  }
  bad = ok;
  bad[0] = std::nan("");
  EXPECT_THROW(h.stateFromJoints(Eigen::Isometry3d::Identity(), bad), InvalidArgument);
  EXPECT_THROW(h.stateFromJoints(Eigen::Isometry3d::Identity(), {0.1, 0.2}), InvalidArgument);
  Eigen::Isometry3d nanPose = Eigen::Isometry3d::Identity();
  nanPose.translation().x() = std::nan("");
  EXPECT_THROW(h.stateFromJoints(nanPose, ok), InvalidArgument);
  EXPECT_THROW(h.linkIndex("bh_finger_99_link"), InvalidArgument);
}

TEST(HandModel, TactileCellsLieOnThePadsAndFaceOutward) {
  const auto& h = *barrett();
  for (int i = 0; i < 24; ++i) {
    const TactileCell& c = h.tactileCells()[static_cast<size_t>(i)];
    EXPECT_NEAR(c.centre.z(), 0.060, 1e-6);  // the mesh is stored in single precision
    EXPECT_NEAR(c.normal.z(), 1.0, 1e-6);
  }
  // Half-closed fingers: every fingertip cell faces the palm's axis (the grasped object).
  const HandState s = dofs(0, 1.2, 1.2, 1.2);
  const auto poses = h.linkPoses(s);
  for (size_t i = 24; i < 96; ++i) {
    const TactileCell& c = h.tactileCells()[i];
    const Eigen::Vector3d p = poses[static_cast<size_t>(c.link)] * c.centre;
    const Eigen::Vector3d n = poses[static_cast<size_t>(c.link)].linear() * c.normal;
    const Eigen::Vector3d toAxis(-p.x(), -p.y(), 0.0);
    EXPECT_GT(n.dot(toAxis.normalized()), 0.3) << "cell " << i;
  }
}

namespace {
std::string copyHandWith(const std::string& name, const std::string& from, const std::string& to, bool urdf) {
  namespace fs = std::filesystem;
  const fs::path src = fs::path(HandModel::defaultPath()).parent_path();
  const fs::path dir = test::tempDir(name);
  fs::copy(src, dir, fs::copy_options::recursive);
  const fs::path file = dir / (urdf ? "bh282.urdf" : "bh282.hand.json");
  std::string text = readFileBytes(file.string());
  EXPECT_NE(text.find(from), std::string::npos) << from;
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  writeFileAtomically(file.string(), text);
  return (dir / "bh282.hand.json").string();
}

void expectFileError(const std::string& sidecar, const std::string& mention) {
  try {
    HandModel::load(sidecar);
    FAIL() << "loaded a broken hand";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(mention), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(HandModel, BrokenFilesGiveClearErrors) {
  expectFileError("/nonexistent/hand.json", "cannot open");
  expectFileError(copyHandWith("hand_version", "\"version\": 1", "\"version\": 7", false), "version 7");
  // Whole numbers that do not fit an int are refused, not cast (found by fuzzing a grasp file).
  expectFileError(copyHandWith("hand_version_big", "\"version\": 1", "\"version\": 1e35", false), "version must be a whole number");
  expectFileError(copyHandWith("hand_samples", "\"samples_per_side\": 3", "\"samples_per_side\": 2.5", false),
                  "samples_per_side must be a whole number");
  expectFileError(copyHandWith("hand_ratio", "0.344262295]", "0.5]", false), "mimics");
  expectFileError(copyHandWith("hand_json", "\"dofs\"", "\"dofs\" x", false), "not valid JSON");
  expectFileError(copyHandWith("hand_mesh", "meshes/finger.dae", "meshes/missing.dae", true), "missing.dae");
  expectFileError(copyHandWith("hand_joint", "[\"bh_j12_joint\", 1.0]", "[\"bh_j99_joint\", 1.0]", false), "bh_j99_joint");
}
