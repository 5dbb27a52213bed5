// The main window's planning, a view over the PlanSession: the panel asks, the session plans on a
// worker thread over a copy of the map (the person may keep editing) and wakes the window when
// there is progress or a result; Cancel stops it at its next progress report. Results are checked
// against the task from the target's part regions, as eval-plan does.
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QStatusBar>

#include "app/gui/main_window.h"
#include "app/session/object_loading.h"
#include "core/common/figures.h"
#include "core/grasp/grasp_record.h"
#include "core/planning/plan_report.h"
#include "widgets/database_panel.h"
#include "widgets/feature_pages.h"
#include "widgets/planning_panel.h"
#include "widgets/scene_view.h"

namespace semgrasp::app {

namespace {

std::vector<widgets::PlanRow> rowsOf(const PlanReport& report) {
  const PlanResult& r = report.result;
  std::vector<widgets::PlanRow> rows;
  for (size_t i = 0; i < r.grasps.size(); ++i) {
    widgets::PlanRow row;
    row.epsilon = r.grasps[i].outcome.quality.epsilon;
    row.volume = r.grasps[i].outcome.quality.volume;
    row.distance = r.grasps[i].distance;
    row.hasDistance = !report.search;  // a sweep's grasp has no exemplar to be far from
    // The figure judged by the target's own parts where it has them, else the planner's.
    const double checked = i < report.checkedRobustness.size() ? report.checkedRobustness[i] : -1.0;
    row.robustness = checked >= 0.0 ? checked : r.grasps[i].robustness;
    if (checked >= 0.0) row.plannedRobustness = r.grasps[i].robustness;
    row.constraintOk = report.checks[i].ok;
    row.checkable = report.checkable;
    row.constraint = QString::fromStdString(report.checks[i].detail);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

bool MainWindow::setPlanTarget(const QString& nameOrPath) {
  if (nameOrPath.isEmpty()) return false;
  QString error;
  const ObjectModel* before = plans_->target().get();
  if (!plans_->openTarget(nameOrPath, doc_->map().get(), &error)) {
    lastError_ = error;
    updateCompare();
    return false;
  }
  // Offered under its object's name; the panel hands back the key it was opened by.
  planning_->addTarget(QString::fromStdString(plans_->target()->info.name), nameOrPath);
  updateCompare();
  if (plans_->target().get() != before && !plans_->targetNote().isEmpty()) statusBar()->showMessage(plans_->targetNote() + ". Check it in the target view.");
  return true;
}

void MainWindow::chooseTarget(bool folder) {
  const QString path = folder ? QFileDialog::getExistingDirectory(this, "Open a target: an object folder (holding object.json)", dialogDir())
                              : QFileDialog::getOpenFileName(this, "Open a target: a mesh or an object.json", dialogDir(),
                                                             "Meshes and objects (*.obj *.stl *.ply *.dae *.gltf *.glb *.off *.json);;All files (*)");
  if (path.isEmpty()) return;
  noteDialogFile(folder ? path + "/" : path);
  if (!setPlanTarget(path)) {
    planning_->setResults({}, lastError_);
    statusBar()->showMessage(lastError_);
  }
}

void MainWindow::startPlanning(const QString& target, const QString& task, const std::optional<FrameStep>& frame) {
  if (plans_->running()) return;
  if (!setPlanTarget(target)) {
    planning_->setResults({}, lastError_);
    return;
  }
  // A copy: the person may keep editing the map, and the results refer to this one's exemplars.
  auto map = doc_->map() ? std::make_shared<const AffordanceMap>(*doc_->map()) : nullptr;
  if (!plans_->startPlan(map, doc_->path(), task, &lastError_, frame)) {
    planning_->setResults({}, lastError_);
    return;
  }
  planning_->setRunning(true);
  showFramePlanEnabled();
  planning_->setResults({}, QString("planning %1 on %2%3%4…")
                                .arg(task, QString::fromStdString(plans_->target()->info.name), turnedWords(plans_->targetYawDeg()),
                                     frame ? " from the frame " + frame->frameName : QString()));
  findChild<QDockWidget*>("planning")->raise();  // its tab in front (--plan starts there), so the results are in sight
}

void MainWindow::startSearch(const QString& target, const QString& task) {
  if (plans_->running()) return;
  if (!setPlanTarget(target) || !plans_->startSearch(task, &lastError_)) {
    planning_->setResults({}, lastError_);
    return;
  }
  planning_->setRunning(true);
  showFramePlanEnabled();
  planning_->setResults({}, QString("searching %1%2 for %3…")
                                .arg(QString::fromStdString(plans_->target()->info.name), turnedWords(plans_->targetYawDeg()), task));
  findChild<QDockWidget*>("planning")->raise();
}

void MainWindow::planFinished() {
  planning_->setRunning(false);  // the bar empties: the work has ended, however it ended
  showFramePlanEnabled();
  planning_->setApproachAvailable(plans_->approachView().has_value());
  if (approach_ && approach_->isVisible()) {
    if (plans_->approachView()) showApproach();  // an open step-2 window follows the new plan
    else approach_->hide();
  }
  const PlanReport* report = plans_->report();
  if (!report) {
    lastError_ = plans_->status();
    planning_->setResults({}, plans_->status());
    updateCompare();
    return;
  }
  const std::vector<widgets::PlanRow> rows = rowsOf(*report);
  planning_->setResults(rows, plans_->status());
  // A plan that found nothing offers the ceiling on the same target as the next step.
  planning_->offerSearch(rows.empty() && !report->search);
  statusBar()->showMessage(plans_->status());
  if (rows.empty()) updateCompare();
  else planning_->selectResult(0);  // the best one, on the target beside its exemplar
}

bool MainWindow::showResult(int rank) {
  if (!plans_->show(rank)) return false;
  const ObjectModel& target = *plans_->resultPosedTarget();
  // The planned target itself, turned as it was planned, not reopened by name: a folder or a bare
  // mesh has no name to find it by.
  if (!sameObject(session_->object(), &target)) session_->setObject(plans_->resultPosedTarget());
  const GraspOutcome& g = plans_->report()->result.grasps[static_cast<size_t>(rank)].outcome;  // on the posed target
  session_->showGrasp(g.grasp.state);
  updateCompare();
  scene_->fitView();
  statusBar()->showMessage(QString("result #%1 on %2%3: epsilon %4, task %5")
                               .arg(rank + 1)
                               .arg(QString::fromStdString(target.info.name), turnedWords(plans_->resultYawDeg()))
                               .arg(QString::fromStdString(fixedFigure(g.quality.epsilon, 4)))
                               .arg(plans_->report()->verdict(static_cast<size_t>(rank))));
  return true;
}

bool MainWindow::acceptResult(int rank) {
  if (!plans_->accept(rank, &lastError_)) return false;
  database_->reload();
  statusBar()->showMessage("accepted into " + plans_->databasePath());
  return true;
}

bool MainWindow::previewGrasp(const DbGrasp& g) {
  try {
    const std::string context = "grasp " + std::to_string(g.id) + " in " + plans_->databasePath().toStdString();
    const HandState s = recordState(readGraspRecord(g.grasp, context), *hand_, context);
    // By content too: the session may show the object turned as it was planned, and the database
    // holds its grasps unturned.
    const bool otherContent = !g.objectHash.empty() && session_->object() && session_->object()->contentHash() != g.objectHash;
    if (!session_->object() || session_->object()->info.name != g.object || otherContent) {
      // A target opened from a folder or a bare mesh is not found by name: the planning session holds it.
      if (std::shared_ptr<const ObjectModel> held = plans_->heldObject(g.object, g.objectHash)) session_->setObject(std::move(held));
      else if (!openObject(QString::fromStdString(g.object), true)) return false;
    }
    session_->showGrasp(s);
    scene_->fitView();
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());  // names the grasp and the database
    return false;
  }
  statusBar()->showMessage(QString("grasp %1: %2, %3").arg(g.id).arg(QString::fromStdString(g.object), QString::fromStdString(g.label)));
  return true;
}

}  // namespace semgrasp::app
