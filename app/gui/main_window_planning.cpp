// The main window's planning: the planner runs on a worker thread over a copy of the map (the
// person may keep editing); a timer shows its progress; Cancel stops it at its next progress
// report. Results are checked against the task from the target's part regions, as eval-plan does.
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QStatusBar>
#include <atomic>
#include <thread>

#include "app/cli/plan_io.h"
#include "app/gui/main_window.h"
#include "core/common/error.h"
#include "core/database/grasp_database.h"
#include "core/map/approach_methods.h"
#include "widgets/database_panel.h"
#include "widgets/planning_panel.h"
#include "widgets/scene_view.h"

namespace semgrasp::app {

struct MainWindow::PlanJob {
  std::thread thread;
  std::atomic<bool> cancel{false}, done{false};
  std::atomic<size_t> progressDone{0}, progressTotal{1};
  std::unique_ptr<cli::PlanReport> report;
  std::unique_ptr<ObjectModel> target;
  std::string error;
  QString task;
  ~PlanJob() {
    if (thread.joinable()) thread.join();
  }
};

bool MainWindow::planning() const { return job_ != nullptr; }

void MainWindow::startPlanning(const QString& target, const QString& task) {
  if (job_ || !map_) return;
  auto job = std::make_shared<PlanJob>();
  try {
    job->target = std::make_unique<ObjectModel>(loadObject(target.toStdString(), defaultModelsDir()));
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    planning_->setResults({}, lastError_);
    return;
  }
  job->task = task;
  job_ = job;
  planning_->setRunning(true);
  planning_->setResults({}, QString("planning %1 on %2…").arg(task, target));
  auto map = std::make_shared<const AffordanceMap>(*map_);
  const std::string mapPath = mapPath_.toStdString();
  PlannerParams p;
  p.estimator = approachMethod(cli::kDefaultPlanMethod, map->meta.sphere.stepDeg);
  job->thread = std::thread([job, map, mapPath, p, hand = hand_, taskName = task.toStdString()] {
    try {
      auto progress = [&job](size_t done, size_t total) {
        job->progressDone = done;
        job->progressTotal = std::max<size_t>(1, total);
        return !job->cancel.load();
      };
      job->report = std::make_unique<cli::PlanReport>(
          cli::planAndReport(*map, mapPath, hand, *job->target, taskName, 0.0, p, cli::kDefaultPlanMethod, progress));
    } catch (const Cancelled&) {
      job->error = "cancelled";
    } catch (const std::exception& e) {
      job->error = e.what();
    }
    job->done = true;
  });
  planPoll_->start();
}

void MainWindow::pollPlanning() {
  if (!job_) return;
  planning_->setProgress(static_cast<double>(job_->progressDone) / static_cast<double>(job_->progressTotal));
  if (job_->done) finishPlanning();
}

void MainWindow::cancelPlanning() {
  if (job_) job_->cancel = true;
}

bool MainWindow::waitForPlanning(int timeoutMs) {
  QElapsedTimer t;
  t.start();
  while (job_ && t.elapsed() < timeoutMs) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (job_ && job_->done) finishPlanning();
  }
  return job_ == nullptr;
}

void MainWindow::finishPlanning() {
  planPoll_->stop();
  std::shared_ptr<PlanJob> job = std::move(job_);
  job_.reset();
  job->thread.join();
  planning_->setRunning(false);
  if (!job->report) {
    lastError_ = QString::fromStdString(job->error);
    planning_->setResults({}, job->error == "cancelled" ? QString("cancelled") : "planning failed: " + lastError_);
    return;
  }
  report_ = std::move(job->report);
  planTarget_ = std::move(job->target);
  const PlanResult& r = report_->result;
  std::vector<widgets::PlanRow> rows;
  for (size_t i = 0; i < r.grasps.size(); ++i) {
    widgets::PlanRow row;
    row.epsilon = r.grasps[i].outcome.quality.epsilon;
    row.volume = r.grasps[i].outcome.quality.volume;
    row.distance = r.grasps[i].distance;
    row.constraintOk = report_->constraintOk[i];
    row.constraint = QString::fromStdString(report_->json.at("grasps")[i].at("constraint").get<std::string>());
    rows.push_back(row);
  }
  const QString summary =
      r.grasps.empty() ? QString::fromStdString(r.reason)
                       : QString("%1 grasps in %2 s; heading %3° from one view; %4 states, %5 closed, %6 stable")
                             .arg(r.grasps.size())
                             .arg(r.seconds, 0, 'f', 1)
                             .arg(r.headingDeg, 0, 'f', 0)
                             .arg(r.stats.states)
                             .arg(r.stats.closed)
                             .arg(r.stats.stable);
  planning_->setResults(rows, summary);
  statusBar()->showMessage(summary);
}

bool MainWindow::showResult(int rank) {
  if (!report_ || !planTarget_ || rank < 0 || rank >= static_cast<int>(report_->result.grasps.size())) return false;
  if (!object_ || object_->info.name != planTarget_->info.name) {
    if (!openObject(QString::fromStdString(planTarget_->info.name), true)) return false;
  }
  const GraspOutcome& g = report_->result.grasps[static_cast<size_t>(rank)].outcome;
  beforeClose_ = g.grasp.state;
  setHandState(g.grasp.state);
  statusBar()->showMessage(QString("result #%1 on %2: epsilon %3, task %4")
                               .arg(rank + 1)
                               .arg(QString::fromStdString(planTarget_->info.name))
                               .arg(g.quality.epsilon, 0, 'f', 4)
                               .arg(report_->constraintOk[static_cast<size_t>(rank)] ? "holds" : "FAILS"));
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

}  // namespace semgrasp::app
