// "Estimate from a depth image…" in the main window, driven as a person drives it: the planning
// panel's button opens the frame window; the shipped frame, cut by the README's box, estimates as
// `semgrasp estimate --depth` does on the same map, shows the cut-out object in orange and marks
// the estimate on both view spheres; a bad frame is said naming its file and nothing is lost;
// "Plan from this frame" plans with the frame's estimate on the target turned by its heading.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>
#include <functional>
#include <nlohmann/json.hpp>

#include "app/gui/main_window.h"
#include "core/common/atomic_file.h"
#include "core/map/approach_methods.h"
#include "core/planning/plan_report.h"
#include "tests/gui/gui_support.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_support.h"
#include "widgets/frame_estimate_window.h"
#include "widgets/frame_inputs.h"
#include "widgets/planning_panel.h"
#include "widgets/view_sphere_3d.h"
#include "widgets/view_sphere_browser.h"

namespace semgrasp {
namespace {

using test::barrett;
using Cut = widgets::FrameInputs::Cut;

// The frame window, opened from the planning panel's button.
widgets::FrameEstimateWindow* openFrameWindow(app::MainWindow& w) {
  QTest::mouseClick(w.planningPanel()->frameButton(), Qt::LeftButton);
  EXPECT_NE(w.frameWindow(), nullptr);
  return w.frameWindow();
}

// The shipped frame picked as a person picks it: the PNG (its camera comes beside it) and the box cut.
void pickShippedFrame(widgets::FrameInputs* in) {
  in->setDepthFile(QString::fromStdString(test::shippedMugFrame().depthPng));
  in->cutBox()->setCurrentIndex(static_cast<int>(Cut::Box));
}

TEST(FrameEstimateGui, TheShippedFrameEstimatesAsTheCommandLineDoes) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  w.show();
  const std::string mapPath = test::mugMapWithExemplar(w, "frame-cli");
  widgets::FrameEstimateWindow* fw = openFrameWindow(w);
  ASSERT_NE(fw, nullptr);
  EXPECT_TRUE(fw->isVisible());
  EXPECT_FALSE(fw->planButton()->isEnabled()) << "nothing to plan from yet";
  widgets::FrameInputs* in = fw->inputs();
  pickShippedFrame(in);
  const FrameSource shipped = test::shippedMugFrame();
  EXPECT_EQ(in->cameraEdit()->text().toStdString(), shipped.cameraJson) << "the camera file beside the PNG, by default";
  EXPECT_EQ(in->method(), kFramePlanMethod) << "plan --depth's method by default";
  ASSERT_TRUE(in->source().box.has_value());
  EXPECT_TRUE(in->source().box->isApprox(*shipped.box)) << "the README's box around the mug, by default";
  QTest::mouseClick(fw->estimateButton(), Qt::LeftButton);
  ASSERT_TRUE(w.frameSession()->hasEstimate()) << w.lastError().toStdString();
  EXPECT_TRUE(fw->errorText().isEmpty()) << fw->errorText().toStdString();
  const ApproachEstimate& est = w.frameSession()->approach();

  // The same inputs on the command line, on the same map file.
  const std::string json = test::tempDir("frame-gui-cli") + "/estimate.json";
  const test::CliRun run = test::runCli({"estimate", "--map", mapPath, "--depth", shipped.depthPng, "--camera", shipped.cameraJson, "--box",
                                         "-0.07,-0.08,0,0.07,0.08,0.15", "--method", kFramePlanMethod, "--json", json});
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json cli = nlohmann::json::parse(readFileBytes(json));
  EXPECT_DOUBLE_EQ(cli.at("estimate").at("lat_deg").get<double>(), est.direction.latDeg);
  EXPECT_DOUBLE_EQ(cli.at("estimate").at("lon_deg").get<double>(), est.direction.lonDeg);
  EXPECT_DOUBLE_EQ(cli.at("heading_deg").get<double>(), w.frameSession()->headingDeg());
  EXPECT_EQ(cli.at("chosen").get<size_t>(), est.chosen);
  EXPECT_EQ(cli.at("kept").get<size_t>(), w.frameSession()->view().points.size());
  ASSERT_EQ(cli.at("neighbours").size(), est.neighbours.size());
  // And the core function the command calls, on the window's own map.
  const ApproachEstimate core = estimateFromFrame(*w.document()->map(), loadFrameView(shipped).view, approachMethod(kFramePlanMethod, w.document()->map()->meta.sphere.stepDeg));
  EXPECT_EQ(core.entry, est.entry);
  EXPECT_EQ(core.direction.lonDeg, est.direction.lonDeg);

  // What the window shows: the cut-out object in orange, the neighbours, the estimate in words.
  EXPECT_EQ(test::orangePixels(fw->picture()), static_cast<long>(w.frameSession()->view().points.size()));
  EXPECT_GT(test::orangePixels(fw->picture()), 500);
  ASSERT_EQ(fw->neighbours()->rowCount(), static_cast<int>(est.neighbours.size()));
  for (int r = 0; r < fw->neighbours()->rowCount(); ++r) {
    EXPECT_EQ(fw->neighbours()->item(r, 2)->text().toDouble(), cli.at("neighbours")[static_cast<size_t>(r)].at("lon_deg").get<double>());
    EXPECT_EQ(fw->neighbours()->item(r, 4)->text() == "chosen", static_cast<size_t>(r) == est.chosen);
  }
  EXPECT_TRUE(fw->summary()->text().contains(QString("turned %1°").arg(w.frameSession()->headingDeg(), 0, 'f', 1)))
      << fw->summary()->text().toStdString();
  // The estimate marked on the view spheres, its entry selected.
  ASSERT_TRUE(w.viewSphere()->markedDirection().has_value());
  EXPECT_EQ(w.viewSphere()->markedDirection()->lonDeg, est.direction.lonDeg);
  EXPECT_EQ(w.viewSphere()->selected(), static_cast<long>(est.entry));
  ASSERT_TRUE(w.viewSphere3d()->markedPoint().has_value());
  EXPECT_NEAR(w.viewSphere3d()->markedPoint()->x(), w.viewSphere3d()->pointOf(static_cast<long>(est.entry)).x(), 1e-9)
      << "the chosen entry's point: Algorithm 1's estimate is an entry's direction";
  ASSERT_TRUE(fw->sphere()->markedDirection().has_value());
  EXPECT_FALSE(fw->sphere()->markedPosition().isNull());
  EXPECT_TRUE(fw->planButton()->isEnabled());
}

TEST(FrameEstimateGui, ABadFrameIsSaidNamingItsFileAndNothingIsLost) {
  SEMGRASP_NEED_GL_PLATFORM();
  {  // no map yet: said, not a crash
    app::MainWindow bare(barrett());
    bare.show();
    widgets::FrameEstimateWindow* fw = openFrameWindow(bare);
    pickShippedFrame(fw->inputs());
    QTest::mouseClick(fw->estimateButton(), Qt::LeftButton);
    EXPECT_TRUE(fw->errorText().contains("open a map")) << fw->errorText().toStdString();
    EXPECT_FALSE(bare.frameSession()->hasEstimate());
  }
  app::MainWindow w(barrett());
  w.show();
  test::mugMapWithExemplar(w, "frame-bad");
  widgets::FrameEstimateWindow* fw = openFrameWindow(w);
  widgets::FrameInputs* in = fw->inputs();
  pickShippedFrame(in);
  QTest::mouseClick(fw->estimateButton(), Qt::LeftButton);
  ASSERT_TRUE(w.frameSession()->hasEstimate()) << w.lastError().toStdString();
  const size_t entry = w.frameSession()->approach().entry;
  const QString summary = fw->summary()->text();
  const QImage picture = fw->picture();
  const std::string dir = test::tempDir("frame-gui-bad");
  const QString png = in->depthEdit()->text(), camera = in->cameraEdit()->text();

  struct Case {
    const char* what;
    std::function<void()> set;
    QString says;
  };
  const std::vector<Case> cases{
      {"an 8-bit PNG", [&] { in->depthEdit()->setText(QString::fromStdString(test::eightBitPng(dir))); }, "eight_bit.png: is a 8-bit"},
      {"a camera without fx", [&] { in->cameraEdit()->setText(QString::fromStdString(test::cameraWithoutFx(dir))); }, "no_fx.json"},
      {"a cut that keeps nothing",
       [&] {
         in->cutBox()->setCurrentIndex(static_cast<int>(Cut::DepthRange));
         in->findChild<QDoubleSpinBox*>("frameNear")->setValue(5.0);
         in->findChild<QDoubleSpinBox*>("frameFar")->setValue(6.0);
       },
       "mug_on_table.png: the cut keeps no point"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    in->depthEdit()->setText(png);
    in->cameraEdit()->setText(camera);
    in->cutBox()->setCurrentIndex(static_cast<int>(Cut::Box));
    c.set();
    const FrameSource asked = in->source();
    QTest::mouseClick(fw->estimateButton(), Qt::LeftButton);
    EXPECT_TRUE(fw->errorText().contains(c.says)) << fw->errorText().toStdString();
    EXPECT_EQ(w.lastError(), fw->errorText());
    // The last estimate stays, shown as it was, and the person's inputs stay as they typed them.
    ASSERT_TRUE(w.frameSession()->hasEstimate());
    EXPECT_EQ(w.frameSession()->approach().entry, entry);
    EXPECT_EQ(fw->summary()->text(), summary);
    EXPECT_EQ(fw->picture(), picture);
    EXPECT_EQ(in->source().depthPng, asked.depthPng);
    EXPECT_EQ(in->source().cameraJson, asked.cameraJson);
    EXPECT_EQ(in->cut(), asked.depthRangeM ? Cut::DepthRange : Cut::Box);
  }
  // A mask cut without its mask is said, not taken for no cut.
  in->cutBox()->setCurrentIndex(static_cast<int>(Cut::Mask));
  in->maskEdit()->clear();
  QTest::mouseClick(fw->estimateButton(), Qt::LeftButton);
  EXPECT_TRUE(fw->errorText().contains("choose the mask PNG")) << fw->errorText().toStdString();
  EXPECT_EQ(w.frameSession()->approach().entry, entry);
  // Put right, the error goes.
  in->depthEdit()->setText(png);
  in->cameraEdit()->setText(camera);
  in->cutBox()->setCurrentIndex(static_cast<int>(Cut::Box));
  QTest::mouseClick(fw->estimateButton(), Qt::LeftButton);
  EXPECT_TRUE(fw->errorText().isEmpty()) << fw->errorText().toStdString();
}

// The shipped frame shows the MuJoCo mug turned 90°: "Plan from this frame" plans on it turned by
// the heading the frame's estimate says (the window offers it; the person may change it), as
// `plan --depth ... --yaw` plans on the mug turned as the frame shows it.
TEST(FrameEstimateGui, PlanFromThisFramePlansOnTheTargetTurnedByTheFramesHeading) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  test::openMugMapToPlan(w, "frame-plan");
  ASSERT_TRUE(w.setPlanTarget("mujoco_mug")) << w.lastError().toStdString();
  widgets::FrameEstimateWindow* fw = openFrameWindow(w);
  pickShippedFrame(fw->inputs());
  EXPECT_FALSE(fw->planYawBox()->isEnabled()) << "no heading to plan at yet";
  QTest::mouseClick(fw->estimateButton(), Qt::LeftButton);
  ASSERT_TRUE(w.frameSession()->hasEstimate()) << w.lastError().toStdString();
  const double heading = w.frameSession()->headingDeg();
  // The frame shows the mug turned 90°; on this 10-degree map the estimate reads it within a step
  // and a half (the full map's reads 94°: README).
  EXPECT_NEAR(heading, 90.0, 15.0);
  EXPECT_NEAR(fw->planYawDeg(), heading, 0.05) << "offered as the yaw to plan at, to the box's tenth of a degree";
  EXPECT_EQ(w.planningPanel()->yawDeg(), 0.0) << "the panel's yaw is the person's until they plan from the frame";

  // A yaw the person puts in its place is the one planned at (the plan is cancelled at once).
  fw->planYawBox()->setValue(100.0);
  QTest::mouseClick(fw->planButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->running()) << w.lastError().toStdString();
  EXPECT_EQ(w.planningPanel()->yawDeg(), 100.0);
  EXPECT_EQ(w.planSession()->targetYawDeg(), 100.0);
  QTest::mouseClick(w.planningPanel()->cancelButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->waitForJob(120000));

  // The heading back, then the whole plan.
  fw->planYawBox()->setValue(heading);
  ASSERT_TRUE(fw->planButton()->isEnabled());
  QTest::mouseClick(fw->planButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->running()) << w.lastError().toStdString();
  EXPECT_FALSE(fw->planButton()->isEnabled()) << "one job at a time";
  ASSERT_TRUE(w.planSession()->waitForJob(300000));
  ASSERT_NE(w.planSession()->report(), nullptr) << w.planningPanel()->summary()->text().toStdString();
  ASSERT_FALSE(w.planSession()->report()->result.grasps.empty()) << w.planningPanel()->summary()->text().toStdString();
  const double yaw = w.planningPanel()->yawDeg();
  EXPECT_NEAR(yaw, heading, 0.05);
  EXPECT_EQ(w.planSession()->resultYawDeg(), yaw);
  EXPECT_EQ(nlohmann::json::parse(w.planSession()->report()->json).at("yaw_deg").get<double>(), yaw) << "planned at it, as plan --yaw";
  EXPECT_EQ(w.planSession()->report()->result.estimate.entry, w.frameSession()->approach().entry) << "step 2 is the frame's";
  // The planner's heading is the frame's estimate on a mug turned as the frame says: it agrees
  // with the yaw to the map's step.
  EXPECT_NEAR(w.planSession()->report()->result.headingDeg, yaw, 10.0);
  // Shown on the mug turned so.
  EXPECT_EQ(w.session()->object()->contentHash(), yawedMesh(loadObject("mujoco_mug", test::modelsDir()).mesh, yaw).contentHash());
  EXPECT_EQ(w.planningPanel()->results()->rowCount(), static_cast<int>(w.planSession()->report()->result.grasps.size()));
  const QString summary = w.planningPanel()->summary()->text();
  EXPECT_TRUE(summary.contains(QString("on the target turned %1°").arg(yaw, 0, 'f', 1))) << summary.toStdString();
  EXPECT_TRUE(summary.contains("from the frame mug_on_table.png")) << summary.toStdString();
  EXPECT_FALSE(w.planningPanel()->approachButton()->isEnabled()) << "no rendered step-2 views to page through";
  EXPECT_TRUE(fw->planButton()->isEnabled());
}

}  // namespace
}  // namespace semgrasp
