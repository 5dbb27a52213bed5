// The windowless planning session on its own: targets a person brings (an object folder, a bare
// mesh), plan and search on a worker thread, the result on the very object that was planned on,
// its exemplar, Accept into a database, Cancel, an empty plan, what it refuses, and a target
// turned about +z as plan --yaw turns it.
#include <QCoreApplication>
#include <QSignalSpy>
#include <gtest/gtest.h>

#include "app/session/plan_session.h"
#include "app/session/grasp_session.h"
#include "core/database/grasp_database.h"
#include "core/grasp/grasp_record.h"
#include "core/features/shape_context.h"
#include "core/geometry/view_sphere.h"
#include "core/planning/search_report.h"
#include "core/map/approach_methods.h"
#include "core/map/view_estimate.h"
#include "core/planning/plan_report.h"
#include "core/render/depth_renderer.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

const AffordanceMap& mugMap() {
  static const AffordanceMap map = test::coarseMugMapWithExemplar();
  return map;
}

TEST(PlanSession, OpensAFolderAndABareMeshAndKeepsEachObject) {
  app::PlanSession s(test::barrett());
  QString error;
  const std::string dir = test::tempDir("plan-session-targets");
  const QString folder = QString::fromStdString(test::folderMugTarget(dir));
  ASSERT_TRUE(s.openTarget(folder, &mugMap(), &error)) << error.toStdString();
  ASSERT_NE(s.target(), nullptr);
  EXPECT_EQ(s.target()->info.name, "my_mug") << "the folder's own object, not the bundled mug_wide";
  EXPECT_FALSE(s.target()->info.parts.empty());
  const ObjectModel* folderObject = s.target().get();
  EXPECT_TRUE(s.openTarget(folder, &mugMap(), &error));
  EXPECT_EQ(s.target().get(), folderObject) << "opened once, not reloaded";
  const QString scan = QString::fromStdString(test::bareMugScan(dir));
  ASSERT_TRUE(s.openTarget(scan, &mugMap(), &error)) << error.toStdString();
  EXPECT_EQ(s.target()->info.name, "my_scan");
  EXPECT_EQ(s.target()->info.objectClass, "mug") << "a bare scan takes the map's class";
  EXPECT_EQ(s.targetKey(), scan);
  // A target of another class than the map's is refused, naming both; the target stays.
  EXPECT_FALSE(s.openTarget("phone_handset", &mugMap(), &error));
  EXPECT_TRUE(error.contains("phone") && error.contains("mug")) << error.toStdString();
  EXPECT_EQ(s.target()->info.name, "my_scan");
  // A path that is not there names itself, and the target stays.
  EXPECT_FALSE(s.openTarget(QString::fromStdString(dir + "/nothing.obj"), &mugMap(), &error));
  EXPECT_TRUE(error.contains("nothing.obj")) << error.toStdString();
  EXPECT_EQ(s.target()->info.name, "my_scan");
}

// A scan written in millimetres is opened as one (its scale named in the note), the same mug as
// the scan in metres to the file's 6 significant digits (0.1 mm of 25 mm: 1e-6 m covers it).
TEST(PlanSession, OpensAScanInMillimetresInMillimetres) {
  app::PlanSession s(test::barrett());
  QString error;
  const std::string dir = test::tempDir("plan-session-mm");
  ASSERT_TRUE(s.openTarget(QString::fromStdString(test::bareMugScan(dir)), &mugMap(), &error)) << error.toStdString();
  EXPECT_TRUE(s.targetNote().isEmpty()) << "in metres already";
  const Eigen::AlignedBox3d metres = s.target()->mesh.bounds();
  ASSERT_TRUE(s.openTarget(QString::fromStdString(test::bareMugScanInMillimetres(dir)), &mugMap(), &error)) << error.toStdString();
  EXPECT_EQ(s.target()->info.name, "my_scan_mm");
  EXPECT_EQ(s.target()->info.scale, 0.001);
  EXPECT_EQ(s.target()->info.objectClass, "mug") << "a bare scan takes the map's class";
  EXPECT_TRUE(s.targetNote().contains("millimetres")) << s.targetNote().toStdString();
  EXPECT_LT((s.target()->mesh.bounds().min() - metres.min()).norm(), 1e-6);
  EXPECT_LT((s.target()->mesh.bounds().max() - metres.max()).norm(), 1e-6);
}

TEST(PlanSession, PlansShowsAndAcceptsOnAFolderTargetWithoutAWindow) {
  app::PlanSession s(test::barrett());
  s.setPlannerParams(test::quickPlan());
  QString error;
  const std::string dir = test::tempDir("plan-session-folder");
  ASSERT_TRUE(s.openTarget(QString::fromStdString(test::folderMugTarget(dir)), &mugMap(), &error));
  QSignalSpy finished(&s, &app::PlanSession::finished);
  QSignalSpy progressed(&s, &app::PlanSession::progressed);
  auto map = std::make_shared<const AffordanceMap>(mugMap());
  ASSERT_TRUE(s.startPlan(map, "mug.sgmap", "pour-water", &error)) << error.toStdString();
  EXPECT_TRUE(s.running());
  EXPECT_FALSE(s.startSearch("pour-water", tableCeilingSweep(), &error)) << "one job at a time";
  EXPECT_TRUE(error.contains("running")) << error.toStdString();
  ASSERT_TRUE(s.waitForJob(300000));
  EXPECT_EQ(finished.count(), 1);
  EXPECT_GE(progressed.count(), 1) << "progress arrives without polling";
  ASSERT_NE(s.report(), nullptr) << s.status().toStdString();
  ASSERT_GE(s.resultCount(), 1) << s.status().toStdString();
  EXPECT_EQ(s.resultTarget()->info.name, "my_mug");
  EXPECT_EQ(s.resultTarget()->contentHash(), s.target()->contentHash()) << "the result is on the object planned on";
  EXPECT_EQ(s.resultMap(), map);
  EXPECT_TRUE(s.status().contains("grasps in")) << s.status().toStdString();
  ASSERT_TRUE(s.approachView().has_value());
  EXPECT_TRUE(s.status().contains(QString("estimated from %1 views").arg(s.approachView()->views.size())))
      << "the summary names all of step 2's views, not one: " << s.status().toStdString();
  EXPECT_EQ(s.shown(), -1);
  EXPECT_FALSE(s.show(s.resultCount()));
  ASSERT_TRUE(s.show(0));
  EXPECT_EQ(s.shown(), 0);
  const auto ex = s.exemplarOf(0);
  ASSERT_TRUE(ex.has_value());
  EXPECT_EQ(ex->grasp.label, "pour-water");
  EXPECT_NEAR(ex->direction.lonDeg, 270.0, 10.0) << "the exemplar's entry: authored at lon 270 on a 10-degree map";
  const std::string db = test::tempDir("plan-session-db") + "/sub/grasps.db";
  ASSERT_TRUE(s.accept(0, QString::fromStdString(db), &error)) << error.toStdString();
  const auto rows = GraspDatabase(db).find("my_mug", "pour-water");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].epsilon, s.report()->result.grasps[0].outcome.quality.epsilon);
  EXPECT_FALSE(s.accept(s.resultCount() + 5, QString::fromStdString(db), &error));
}

// A search keeps only grasps that fit the task by the target's own parts: a folder has them (a
// bare scan has none, so its search finds nothing to offer).
TEST(PlanSession, SearchesAFolderTargetAndAcceptsWhatItFinds) {
  app::PlanSession s(test::barrett());
  QString error;
  ASSERT_TRUE(s.openTarget(QString::fromStdString(test::folderMugTarget(test::tempDir("plan-session-search"))), &mugMap(), &error));
  // A few side approaches, as the window's search test uses.
  ASSERT_TRUE(s.startSearch("pour-water", test::sideSearch(), &error)) << error.toStdString();
  ASSERT_TRUE(s.waitForJob(300000));
  ASSERT_NE(s.report(), nullptr) << s.status().toStdString();
  ASSERT_GE(s.resultCount(), 1) << s.status().toStdString();
  EXPECT_TRUE(s.report()->search);
  EXPECT_EQ(s.resultMap(), nullptr);
  EXPECT_FALSE(s.exemplarOf(0).has_value()) << "a search's grasp has no exemplar";
  EXPECT_FALSE(s.approachView().has_value()) << "a search has no step 2";
  EXPECT_TRUE(s.status().startsWith("search:")) << s.status().toStdString();
  const std::string db = test::tempDir("plan-session-search-db") + "/grasps.db";
  ASSERT_TRUE(s.accept(0, QString::fromStdString(db), &error)) << error.toStdString();
  EXPECT_EQ(GraspDatabase(db).find("my_mug", "pour-water").size(), 1u);
}

TEST(PlanSession, CancelLeavesNoReportAndAnEmptyPlanSaysWhy) {
  app::PlanSession s(test::barrett());
  QString error;
  auto map = std::make_shared<const AffordanceMap>(mugMap());
  EXPECT_FALSE(s.startPlan(map, "", "pour-water", &error)) << "no target yet";
  ASSERT_TRUE(s.openTarget("mug_wide", map.get(), &error)) << error.toStdString();
  EXPECT_FALSE(s.startPlan(map, "", "answer-phone", &error)) << "the map has no such exemplar";
  EXPECT_TRUE(error.contains("pour-water")) << "the map's labels are named: " << error.toStdString();
  EXPECT_FALSE(s.startPlan(nullptr, "", "pour-water", &error));
  ASSERT_TRUE(s.startPlan(map, "", "pour-water", &error)) << error.toStdString();
  s.cancel();
  ASSERT_TRUE(s.waitForJob(120000));
  EXPECT_EQ(s.report(), nullptr);
  EXPECT_FALSE(s.approachView().has_value());
  EXPECT_EQ(s.status(), "cancelled");
  EXPECT_FALSE(s.show(0));
  // No samples and one annealing step (too few to close the hand): no grasp, and the report says why.
  s.setPlannerParams(test::withoutStepThree(test::quickPlan()));
  ASSERT_TRUE(s.startPlan(map, "", "pour-water", &error)) << error.toStdString();
  ASSERT_TRUE(s.waitForJob(120000));
  ASSERT_NE(s.report(), nullptr) << s.status().toStdString();
  EXPECT_EQ(s.resultCount(), 0);
  EXPECT_FALSE(s.status().isEmpty()) << "an empty result has a reason";
  EXPECT_EQ(s.status().toStdString(), s.report()->result.reason);
  EXPECT_TRUE(s.approachView().has_value()) << "step 2 ran even though step 3 found nothing";
}

// Step 2 as the session shows it: every view the estimate took of the target (the initial hand
// direction, then each orbit motion), its feature, the entry that view is matched to and their
// chi-square, recomputed here from the core's own pieces; the chi-squares add up to the
// estimator's score of the chosen entry.
TEST(PlanSession, KeepsEachOfStepTwosViewsAndItsChiSquareToItsEntry) {
  app::PlanSession s(test::barrett());
  const PlannerParams none = test::withoutStepThree(test::quickPlan());  // step 3 does nothing: this is about step 2
  s.setPlannerParams(none);
  QString error;
  auto map = std::make_shared<const AffordanceMap>(mugMap());
  ASSERT_TRUE(s.openTarget("mug_wide", map.get(), &error)) << error.toStdString();
  ASSERT_TRUE(s.startPlan(map, "", "pour-water", &error)) << error.toStdString();
  ASSERT_TRUE(s.waitForJob(120000));
  ASSERT_NE(s.report(), nullptr) << s.status().toStdString();
  ASSERT_TRUE(s.approachView().has_value());
  const app::PlanSession::ApproachView& a = *s.approachView();
  const ApproachEstimate& est = s.report()->result.estimate;
  EXPECT_EQ(a.entry, est.entry) << "the entry the planner chose";
  EXPECT_EQ(a.estimateDistance, est.neighbours[est.chosen].distance);
  // The default method's views: the initial direction and its orbit motions, one each.
  const ApproachMethod method = approachMethod(kDefaultPlanMethod, map->meta.sphere.stepDeg);
  ASSERT_EQ(a.views.size(), 1 + method.extraViews.size());
  EXPECT_GT(a.views.size(), 1u) << "the default estimator orbits";
  const std::vector<ViewDirection> dirs = viewsOfTrial(none.initial, method.extraViews, map->meta.sphere.stepDeg);
  const ObjectModel& target = *s.resultTarget();
  const auto renderer = makeEmbreeRenderer(target.mesh);
  double sum = 0.0;
  for (size_t v = 0; v < a.views.size(); ++v) {
    const app::PlanSession::EstimateView& view = a.views[v];
    EXPECT_EQ(view.from.latDeg, dirs[v].latDeg) << v;
    EXPECT_EQ(view.from.lonDeg, dirs[v].lonDeg) << v;
    const auto motion = v == 0 ? std::pair{0, 0} : method.extraViews[v - 1];
    EXPECT_EQ(view.dLatSteps, motion.first) << v;
    EXPECT_EQ(view.dLonSteps, motion.second) << v;
    // The view again: the target as planned (yaw 0) from that direction with the map's camera.
    const DepthImage live = renderer->render(viewCamera(target.mesh.bounds(), dirs[v], map->meta.camera));
    EXPECT_EQ(view.live.hitCount(), live.hitCount()) << v;
    const Feature f = shapeContext(live, map->meta.feature);
    ASSERT_EQ(view.liveFeature.size(), f.size());
    for (size_t i = 0; i < f.size(); ++i) ASSERT_EQ(view.liveFeature[i], f[i]) << "view " << v << " bin " << i << ": the same render gives the same floats";
    // Its entry: the chosen one moved on the map's grid as the hand was.
    ASSERT_EQ(static_cast<long>(view.entry), map->shiftedIndex(est.entry, motion.first, motion.second)) << v;
    const double chi2 = chi2Distance(f.data(), map->feature(view.entry), map->featureSize());
    EXPECT_EQ(view.chi2, chi2) << v;
    sum += chi2;
  }
  EXPECT_EQ(a.views[0].entry, est.entry) << "the first view is matched to the chosen entry itself";
  EXPECT_GT(a.views[0].chi2, 0.0) << "a different mug from another direction is not the entry exactly";
  // The estimator's score is the views' chi-squares summed. It computes each one by the map's
  // bin-major form (map_query.cpp: a + b - 4ab/(a+b), accumulated in float), so it parts from the
  // plain double chi2Distance by float rounding on features of unit mass: 1e-5 per view is
  // a hundred floats' epsilon, far below the 0.01s that separate entries.
  EXPECT_NEAR(sum, a.estimateDistance, 1e-5 * static_cast<double>(a.views.size())) << "differs by " << sum - a.estimateDistance;
}

// The stored record of `row` as a hand state (as the database panel's Preview reads it).
HandState storedState(const DbGrasp& row) { return recordState(readGraspRecord(row.grasp, "row"), *test::barrett(), "row"); }

// A plan at yaw 90 is plan --yaw 90's (planAndReport at 90 with the same params and seed, on the
// same map and target): the same grasps with the same epsilon, on the target turned 90 degrees as
// the planner poses it, and kept for the database on the unturned target, turned back by 90.
TEST(PlanSession, PlansATurnedTargetAsPlanYawDoes) {
  app::PlanSession s(test::barrett());
  s.setPlannerParams(test::quickPlan());
  QString error;
  auto map = std::make_shared<const AffordanceMap>(mugMap());
  ASSERT_TRUE(s.openTarget("mujoco_mug", map.get(), &error)) << error.toStdString();
  EXPECT_EQ(s.posedTarget(), s.target()) << "unturned by default";
  s.setTargetYawDeg(90.0);
  ASSERT_NE(s.posedTarget(), nullptr);
  EXPECT_EQ(s.posedTarget()->contentHash(), yawedMesh(s.target()->mesh, 90.0).contentHash()) << "what the next plan stands on";
  ASSERT_TRUE(s.startPlan(map, "mug.sgmap", "pour-water", &error)) << error.toStdString();
  ASSERT_TRUE(s.waitForJob(300000));
  ASSERT_NE(s.report(), nullptr) << s.status().toStdString();
  ASSERT_GE(s.resultCount(), 1) << s.status().toStdString();
  EXPECT_EQ(s.resultYawDeg(), 90.0);
  EXPECT_TRUE(s.status().contains("on the target turned 90.0°")) << s.status().toStdString();

  PlannerParams p = test::quickPlan();  // as cmd_plan.cpp sets them for --samples 800 --iterations 800 --robust-candidates 2
  p.estimator = approachMethod(kDefaultPlanMethod, map->meta.sphere.stepDeg);
  const ObjectModel& target = *s.resultTarget();
  const PlanReport cli = planAndReport(*map, "mug.sgmap", test::barrett(), target, "pour-water", 90.0, p, kDefaultPlanMethod, {}, {},
                                       partPriorFor(*map, target, 90.0, "source", defaultModelsDir()));
  const PlanReport& mine = *s.report();
  EXPECT_EQ(mine.result.headingDeg, cli.result.headingDeg);
  ASSERT_EQ(mine.result.grasps.size(), cli.result.grasps.size());
  ASSERT_EQ(mine.rows.size(), cli.rows.size());
  for (size_t i = 0; i < cli.result.grasps.size(); ++i) {
    const GraspOutcome& a = mine.result.grasps[i].outcome;
    const GraspOutcome& b = cli.result.grasps[i].outcome;
    EXPECT_EQ(a.quality.epsilon, b.quality.epsilon) << i << ": the same computation, bit for bit";
    EXPECT_TRUE(a.grasp.state.wrist.isApprox(b.grasp.state.wrist, 1e-12)) << i;
    EXPECT_EQ(test::untimedRecord(mine.rows[i].grasp), test::untimedRecord(cli.rows[i].grasp)) << i << ": the database row plan --yaw 90 --db stores";
    EXPECT_EQ(mine.rows[i].objectHash, target.contentHash()) << i << ": stored on the unturned target";
  }

  // Shown on the target as the planner posed it, which is not an object of its own to change.
  const ObjectModel& posed = *s.resultPosedTarget();
  EXPECT_EQ(posed.info.name, target.info.name);
  EXPECT_EQ(posed.contentHash(), yawedMesh(target.mesh, 90.0).contentHash());
  EXPECT_NE(posed.contentHash(), target.contentHash());
  EXPECT_TRUE(s.isTurnedResult(&posed));
  EXPECT_FALSE(s.isTurnedResult(&target));
  // The part boxes turned with it: a quarter turn takes x to y exactly (to rounding).
  ASSERT_EQ(posed.info.parts.size(), target.info.parts.size());
  for (size_t k = 0; k < posed.info.parts.size(); ++k) {
    const Eigen::AlignedBox3d& own = target.info.parts[k].box;
    EXPECT_NEAR(posed.info.parts[k].box.min().y(), own.min().x(), 1e-12) << target.info.parts[k].name;
    EXPECT_NEAR(posed.info.parts[k].box.max().x(), -own.min().y(), 1e-12) << target.info.parts[k].name;
  }
  // The shown grasp is the stored one turned by 90: judged on each of the two, it is the same
  // grasp (rotation changes the coordinates only in their last digits: 1e-9 is far above that).
  const HandState shown = mine.result.grasps[0].outcome.grasp.state;
  const HandState stored = storedState(mine.rows[0]);
  const Eigen::Isometry3d quarter(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE((quarter * stored.wrist).isApprox(shown.wrist, 1e-9));
  const GraspOutcome onPosed = evaluateState(*app::makeSessionWorld(test::barrett(), posed.mesh), shown);
  const GraspOutcome onOwn = evaluateState(*app::makeSessionWorld(test::barrett(), target.mesh), stored);
  EXPECT_GT(onPosed.quality.epsilon, 0.0);
  EXPECT_NEAR(onPosed.quality.epsilon, onOwn.quality.epsilon, 1e-9);
  EXPECT_EQ(onPosed.grasp.contacts.size(), onOwn.grasp.contacts.size());
  // Accept stores the unturned row, and Preview finds the unturned target by it.
  const std::string db = test::tempDir("plan-session-yaw-db") + "/grasps.db";
  ASSERT_TRUE(s.accept(0, QString::fromStdString(db), &error)) << error.toStdString();
  const auto rows = GraspDatabase(db).find("mujoco_mug", "pour-water");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(test::untimedRecord(rows[0].grasp), test::untimedRecord(cli.rows[0].grasp));
  EXPECT_EQ(s.heldObject(rows[0].object, rows[0].objectHash), s.resultTarget());
}

// A search at a yaw sweeps the unturned target, as `semgrasp search` does (the table turns with
// the target, so one sweep serves every yaw), and turns its grasps with the target.
TEST(PlanSession, SearchesATurnedTargetUnturnedAndTurnsItsGrasps) {
  app::PlanSession s(test::barrett());
  QString error;
  ASSERT_TRUE(s.openTarget("mug_wide", &mugMap(), &error)) << error.toStdString();
  const SweepParams small = test::sideSearch();  // as the search test above
  s.setTargetYawDeg(200.0);
  ASSERT_TRUE(s.startSearch("pour-water", small, &error)) << error.toStdString();
  ASSERT_TRUE(s.waitForJob(300000));
  ASSERT_NE(s.report(), nullptr) << s.status().toStdString();
  ASSERT_GE(s.resultCount(), 1) << s.status().toStdString();
  EXPECT_EQ(s.resultYawDeg(), 200.0);
  const PlanReport own = searchAndReport(test::barrett(), *s.resultTarget(), "pour-water", small);
  ASSERT_EQ(own.result.grasps.size(), s.report()->result.grasps.size());
  const Eigen::Isometry3d turn(Eigen::AngleAxisd(200.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  for (size_t i = 0; i < own.result.grasps.size(); ++i) {
    const GraspOutcome& a = s.report()->result.grasps[i].outcome;
    const GraspOutcome& b = own.result.grasps[i].outcome;
    EXPECT_EQ(a.quality.epsilon, b.quality.epsilon) << i;
    EXPECT_TRUE(a.grasp.state.wrist.isApprox(turn * b.grasp.state.wrist, 1e-12)) << i;
    ASSERT_EQ(a.grasp.contacts.size(), b.grasp.contacts.size()) << i;
    for (size_t c = 0; c < a.grasp.contacts.size(); ++c)
      EXPECT_TRUE(a.grasp.contacts[c].position.isApprox(turn * b.grasp.contacts[c].position, 1e-12)) << i << " contact " << c;
    EXPECT_EQ(test::untimedRecord(s.report()->rows[i].grasp), test::untimedRecord(own.rows[i].grasp)) << i << ": stored as semgrasp search finds it";
  }
  EXPECT_EQ(s.resultPosedTarget()->contentHash(), yawedMesh(s.resultTarget()->mesh, 200.0).contentHash());
}

}  // namespace
}  // namespace semgrasp
