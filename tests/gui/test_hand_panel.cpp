// HandPanel on the offscreen platform: DOF and eigengrasp sliders, wrist fields, buttons, quality.
#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/hand/hand_model.h"
#include "tests/support/test_support.h"
#include "widgets/hand_panel.h"

namespace semgrasp::widgets {
namespace {

using test::barrett;

// DOF values the eigengrasp amplitudes a give: origin + sum a_k axis_k, clamped to the limits.
Eigen::VectorXd fromAmplitudes(const Eigen::VectorXd& a) {
  const HandModel& hand = *barrett();
  Eigen::VectorXd d = hand.eigengrasps().origin;
  for (Eigen::Index k = 0; k < a.size(); ++k)
    d += a[k] * hand.eigengrasps().axes[static_cast<size_t>(k)];
  for (Eigen::Index i = 0; i < d.size(); ++i)
    d[i] = std::clamp(d[i], hand.dofs()[static_cast<size_t>(i)].lower,
                      hand.dofs()[static_cast<size_t>(i)].upper);
  return d;
}

TEST(HandPanel, DofSliderEmitsTheMappedValue) {
  HandPanel panel(barrett());
  const HandDof& dof = barrett()->dofs()[1];
  Eigen::VectorXd seen;
  QObject::connect(&panel, &HandPanel::dofsChanged, [&](const Eigen::VectorXd& d) { seen = d; });
  QSignalSpy spy(&panel, &HandPanel::dofsChanged);
  const Eigen::VectorXd before = panel.dofs();
  panel.dofSlider(1)->setValue(250);
  ASSERT_EQ(spy.count(), 1);
  const double expected = dof.lower + 0.25 * (dof.upper - dof.lower);
  ASSERT_EQ(seen.size(), before.size());
  EXPECT_NEAR(seen[1], expected, 1e-12);  // exact arithmetic, not the spin box's rounding
  EXPECT_NEAR(panel.dofs()[1], expected, 1e-12);
  EXPECT_NEAR(panel.dofField(1)->value(), expected, 1e-4);  // shown to 4 decimals
  for (Eigen::Index i : {0, 2, 3}) EXPECT_EQ(seen[i], before[i]);
  // Typing into the spin box moves the slider.
  panel.dofField(0)->setValue(std::numbers::pi / 2);
  EXPECT_EQ(spy.count(), 2);
  EXPECT_NEAR(panel.dofSlider(0)->value(), 500, 1);  // spread spans [0, 3.1416]
}

TEST(HandPanel, EigengraspSliderMovesAlongItsAxisClamped) {
  HandPanel panel(barrett());
  ASSERT_EQ(barrett()->eigengrasps().axes.size(), 2u);
  Eigen::VectorXd seen;
  QObject::connect(&panel, &HandPanel::dofsChanged, [&](const Eigen::VectorXd& d) { seen = d; });
  // The panel starts at the origin, so every amplitude reads 0.
  EXPECT_TRUE(panel.dofs().isApprox(barrett()->eigengrasps().origin, 1e-12));
  EXPECT_EQ(panel.eigengraspSlider(0)->value(), 0);
  panel.eigengraspSlider(1)->setValue(500);
  EXPECT_TRUE(seen.isApprox(fromAmplitudes(Eigen::Vector2d(0, 0.5)), 1e-12)) << seen.transpose();
  // Amplitude -1 takes the fingers below 0 rad: they must stop at their lower limit.
  panel.eigengraspSlider(1)->setValue(-1000);
  const Eigen::VectorXd clamped = fromAmplitudes(Eigen::Vector2d(0, -1));
  EXPECT_EQ(clamped[1], barrett()->dofs()[1].lower);
  EXPECT_TRUE(seen.isApprox(clamped, 1e-12)) << seen.transpose();
  EXPECT_EQ(panel.dofSlider(1)->value(), 0);  // the DOF sliders follow
  panel.eigengraspSlider(0)->setValue(-1000);
  EXPECT_TRUE(seen.isApprox(fromAmplitudes(Eigen::Vector2d(-1, -1)), 1e-12)) << seen.transpose();
}

TEST(HandPanel, WristFieldsRoundTripAndEmit) {
  HandPanel panel(barrett());
  for (double pitch : {-0.4, std::numbers::pi / 2}) {  // a general pose, then gimbal lock
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(0.1, -0.05, 0.2);
    t.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    panel.setWrist(t);
    // 1e-6: the panel keeps the exact pose; only the fields round (to 1 um and 1e-4 degree).
    EXPECT_LT((panel.wrist().matrix() - t.matrix()).cwiseAbs().maxCoeff(), 1e-6)
        << "pitch " << pitch;
    EXPECT_NEAR(panel.wristField(0)->value(), 100.0, 1e-3);
    EXPECT_NEAR(panel.wristField(1)->value(), -50.0, 1e-3);
    EXPECT_NEAR(panel.wristField(4)->value(), pitch * 180 / std::numbers::pi, 1e-4);
  }
  panel.setWrist(Eigen::Isometry3d::Identity());
  EXPECT_NEAR(panel.wristField(5)->value(), 0.0, 1e-9);
  Eigen::Isometry3d seen = Eigen::Isometry3d::Identity();
  QObject::connect(&panel, &HandPanel::wristChanged, [&](const Eigen::Isometry3d& w) { seen = w; });
  panel.wristField(2)->setValue(250.0);  // z, mm
  EXPECT_NEAR(seen.translation().z(), 0.25, 1e-12);
  panel.wristField(5)->setValue(90.0);  // yaw: +x of the hand turns to +y of the object
  EXPECT_LT((seen.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
}

TEST(HandPanel, SettersDoNotEmit) {
  HandPanel panel(barrett());
  QSignalSpy dofSpy(&panel, &HandPanel::dofsChanged);
  QSignalSpy wristSpy(&panel, &HandPanel::wristChanged);
  const Eigen::Vector4d d(0.5, 1.0, 1.5, 9.0);  // the last beyond its limit: clamped
  panel.setDofs(d);
  Eigen::Isometry3d w = Eigen::Isometry3d::Identity();
  w.translation() = Eigen::Vector3d(0.01, 0.02, 0.03);
  w.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()));
  panel.setWrist(w);
  EXPECT_EQ(dofSpy.count(), 0);
  EXPECT_EQ(wristSpy.count(), 0);
  EXPECT_NEAR(panel.dofs()[2], 1.5, 1e-12);
  EXPECT_EQ(panel.dofs()[3], barrett()->dofs()[3].upper);
  EXPECT_EQ(panel.dofSlider(2)->value(),
            qRound(1.5 / barrett()->dofs()[2].upper * HandPanel::kDofSteps));
  // A wrong-sized vector is refused and leaves the DOFs alone.
  panel.setDofs(Eigen::VectorXd::Zero(3));
  EXPECT_NEAR(panel.dofs()[2], 1.5, 1e-12);
}

TEST(HandPanel, ButtonsRequestCloseAndOpen) {
  HandPanel panel(barrett());
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  QSignalSpy closeSpy(&panel, &HandPanel::closeRequested);
  QSignalSpy openSpy(&panel, &HandPanel::openRequested);
  EXPECT_EQ(panel.closeButton()->text(), "Close");
  EXPECT_EQ(panel.openButton()->text(), "Open");
  QTest::mouseClick(panel.closeButton(), Qt::LeftButton);
  EXPECT_EQ(closeSpy.count(), 1);
  EXPECT_EQ(openSpy.count(), 0);
  QTest::mouseClick(panel.openButton(), Qt::LeftButton);
  EXPECT_EQ(openSpy.count(), 1);
  EXPECT_EQ(closeSpy.count(), 1);
}

TEST(HandPanel, QualityLabelShowsEpsilonVolumeAndReason) {
  HandPanel panel(barrett());
  panel.setQuality(0.1234, 0.005678);
  EXPECT_EQ(panel.qualityLabel()->text(), "epsilon 0.1234   volume 0.005678");
  // The planning table's digits: four places, ties away from zero (0.03125 is exact in binary).
  panel.setQuality(0.03125, 0.0001234);
  EXPECT_EQ(panel.qualityLabel()->text(), "epsilon 0.0313   volume 0.0001234");
  panel.setQuality(0.0, 0.0, "no force closure");
  EXPECT_TRUE(panel.qualityLabel()->text().endsWith("(no force closure)"))
      << panel.qualityLabel()->text().toStdString();
}

}  // namespace
}  // namespace semgrasp::widgets
