// The main window's planning: the planner runs on a worker thread over a copy of the map (the
// person may keep editing); a timer shows its progress; Cancel stops it at its next progress
// report. Results are checked against the task from the target's part regions, as eval-plan does.
#include <QDir>
#include <QFileInfo>
#include <QStatusBar>

#include "app/gui/main_window.h"
#include "app/session/worker_job.h"
#include "core/common/error.h"
#include "core/database/grasp_database.h"
#include "core/grasp/grasp_record.h"
#include "core/map/approach_methods.h"
#include "core/planning/search_report.h"
#include "widgets/database_panel.h"
#include "widgets/planning_panel.h"
#include "widgets/scene_view.h"

namespace semgrasp::app {

bool MainWindow::planning() const { return planJob_ != nullptr; }

std::shared_ptr<const ObjectModel> MainWindow::loadJobTarget(const QString& target) {
  try {
    ObjectModel o = loadAnyObject(target.toStdString());
    if (doc_->map()) adoptMapClass(o, *doc_->map());  // a bare scan takes the map's class
    return std::make_shared<const ObjectModel>(std::move(o));
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    planning_->setResults({}, lastError_);
    return nullptr;
  }
}

void MainWindow::startPlanning(const QString& target, const QString& task) {
  if (planJob_ || !doc_->map()) return;
  const std::shared_ptr<const ObjectModel> object = loadJobTarget(target);
  if (!object) return;
  planning_->setRunning(true);
  planning_->setResults({}, QString("planning %1 on %2…").arg(task, target));
  // A copy: the person may keep editing the map, and the results refer to this one's exemplars.
  auto map = std::make_shared<const AffordanceMap>(*doc_->map());
  PlannerParams p;
  p.estimator = approachMethod(kDefaultPlanMethod, map->meta.sphere.stepDeg);
  pendingPlanTarget_ = object;
  pendingPlanMap_ = map;
  // As Table 1 is measured: the source's part regions carried over to the target.
  planJob_ = std::make_unique<WorkerJob<PlanReport>>(
      [map, object, p, hand = hand_, mapPath = doc_->path().toStdString(), taskName = task.toStdString()](const Progress& progress) {
        const PriorChoice prior = partPriorFor(*map, *object, 0.0, "source", defaultModelsDir());
        return planAndReport(*map, mapPath, hand, *object, taskName, 0.0, p, kDefaultPlanMethod, progress, {}, prior);
      });
  jobPoll_->start();
}

void MainWindow::startSearch(const QString& target, const QString& task) {
  if (planJob_) return;
  const std::shared_ptr<const ObjectModel> object = loadJobTarget(target);
  if (!object) return;
  planning_->setRunning(true);
  planning_->setResults({}, QString("searching %1 for %2…").arg(target, task));
  pendingPlanTarget_ = object;
  pendingPlanMap_ = nullptr;  // a search has no exemplar to show beside its grasps
  planJob_ = std::make_unique<WorkerJob<PlanReport>>(
      [object, hand = hand_, params = searchParams_, taskName = task.toStdString()](const Progress& progress) {
        return searchAndReport(hand, *object, taskName, params, progress);
      });
  jobPoll_->start();
}

void MainWindow::cancelPlanning() {
  if (planJob_) planJob_->cancel();
}

bool MainWindow::waitForPlanning(int timeoutMs) {
  return waitForJobs([this] { return planJob_ != nullptr; }, timeoutMs);
}

void MainWindow::finishPlanning() {
  std::unique_ptr<WorkerJob<PlanReport>> job = std::move(planJob_);
  planning_->setRunning(false);
  if (!job->result()) {
    lastError_ = QString::fromStdString(job->error());
    planning_->setResults({}, job->cancelled() ? QString("cancelled") : "planning failed: " + lastError_);
    return;
  }
  report_ = std::make_unique<PlanReport>(std::move(*job->result()));
  planTarget_ = std::move(pendingPlanTarget_);
  planMap_ = std::move(pendingPlanMap_);
  shownResult_ = -1;
  planTargetName_ = QString::fromStdString(planTarget_->info.name);
  const PlanResult& r = report_->result;
  std::vector<widgets::PlanRow> rows;
  for (size_t i = 0; i < r.grasps.size(); ++i) {
    widgets::PlanRow row;
    row.epsilon = r.grasps[i].outcome.quality.epsilon;
    row.volume = r.grasps[i].outcome.quality.volume;
    row.distance = r.grasps[i].distance;
    // The figure judged by the target's own parts where it has them, else the planner's.
    const double checked = i < report_->checkedRobustness.size() ? report_->checkedRobustness[i] : -1.0;
    row.robustness = checked >= 0.0 ? checked : r.grasps[i].robustness;
    row.constraintOk = report_->checks[i].ok;
    row.constraint = QString::fromStdString(report_->checks[i].detail);
    rows.push_back(row);
  }
  const bool search = report_->search;
  const QString summary =
      r.grasps.empty() ? QString::fromStdString(r.reason)
      : search ? QString("search: %1 pre-grasps closed, %2 stable, %3 fitting in %4 s; the best %5 shown")
                     .arg(report_->closed)
                     .arg(report_->stable)
                     .arg(report_->fitting)
                     .arg(r.seconds, 0, 'f', 1)
                     .arg(r.grasps.size())
                       : QString("%1 grasps in %2 s; heading %3° from one view; %4 samples and %5 annealing states, "
                                 "%6 closed, %7 stable, %8 predicted to fit by the source's parts")
                             .arg(r.grasps.size())
                             .arg(r.seconds, 0, 'f', 1)
                             .arg(r.headingDeg, 0, 'f', 0)
                             .arg(r.stats.samples)
                             .arg(r.stats.states)
                             .arg(r.stats.closed)
                             .arg(r.stats.stable)
                             .arg(r.stats.predictedFit);
  planning_->setResults(rows, summary);
  statusBar()->showMessage(summary);
  if (rows.empty()) updateCompare();
  else planning_->selectResult(0);  // the best one, on the target beside its exemplar
}

bool MainWindow::showResult(int rank) {
  if (!report_ || !planTarget_ || rank < 0 || rank >= static_cast<int>(report_->result.grasps.size())) return false;
  shownResult_ = rank;
  if (!session_->object() || session_->object()->info.name != planTarget_->info.name) {
    // The planned target itself, not reopened by name: a folder or a bare mesh has no name to find it by.
    adoptObject(*planTarget_);
  }
  const GraspOutcome& g = report_->result.grasps[static_cast<size_t>(rank)].outcome;
  session_->setPregrasp(g.grasp.state);
  updateCompare();
  statusBar()->showMessage(QString("result #%1 on %2: epsilon %3, task %4")
                               .arg(rank + 1)
                               .arg(QString::fromStdString(planTarget_->info.name))
                               .arg(g.quality.epsilon, 0, 'f', 4)
                               .arg(report_->checks[static_cast<size_t>(rank)].ok ? "holds" : "FAILS"));
  return true;
}

bool MainWindow::acceptResult(int rank) {
  if (!report_ || rank < 0 || rank >= static_cast<int>(report_->rows.size())) {
    lastError_ = "no planned grasp to accept";
    return false;
  }
  try {
    QDir().mkpath(QFileInfo(databasePath_).absolutePath());
    GraspDatabase db(databasePath_.toStdString());
    db.insertPlan({report_->rows[static_cast<size_t>(rank)]});
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    return false;
  }
  database_->reload();
  statusBar()->showMessage("accepted into " + databasePath_);
  return true;
}

bool MainWindow::previewGrasp(const DbGrasp& g) {
  try {
    const std::string context = "grasp " + std::to_string(g.id) + " in " + databasePath_.toStdString();
    const HandState s = recordState(readGraspRecord(g.grasp, context), *hand_, context);
    if (!session_->object() || session_->object()->info.name != g.object)
      if (!openObject(QString::fromStdString(g.object), true)) return false;
    session_->setPregrasp(s);
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());  // names the grasp and the database
    return false;
  }
  statusBar()->showMessage(QString("grasp %1: %2, %3").arg(g.id).arg(QString::fromStdString(g.object), QString::fromStdString(g.label)));
  return true;
}

}  // namespace semgrasp::app
