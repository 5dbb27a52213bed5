// The main window's map and its semantic grasps, a view over the MapDocument: opening a map (the
// person asked about an autosave; the document checks it was built on this mesh and owns its
// source), authoring the closed grasp into it through the undo stack, saving, the autosave, and
// the views that follow the map (grasp list, view sphere, entry detail, planning choices).
#include <QFileDialog>
#include <QMessageBox>
#include <QStatusBar>

#include "app/gui/main_window.h"
#include "app/session/object_loading.h"
#include "core/common/error.h"
#include "widgets/grasp_list_panel.h"
#include "widgets/planning_panel.h"
#include "widgets/scene_view.h"
#include "widgets/view_detail.h"
#include "widgets/view_sphere_3d.h"
#include "widgets/view_sphere_browser.h"

namespace semgrasp::app {

bool MainWindow::openMap(const QString& path, bool quiet, bool recover) {
  if (doc_->modified() && !quiet) {
    if (QMessageBox::question(this, "Open map", "The current map has unsaved changes. Discard them?") != QMessageBox::Yes) return false;
  }
  bool useAutosave = false;
  if (MapDocument::hasNewerAutosave(path))
    useAutosave = quiet ? recover
                        : QMessageBox::question(this, "Recover", QString("%1 has an autosave newer than the map. Recover the "
                                                                         "unsaved changes?").arg(path)) == QMessageBox::Yes;
  if (!doc_->openFile(path, useAutosave, hand_, &lastError_)) {
    if (!quiet) QMessageBox::warning(this, "Cannot open the map", lastError_);
    return false;
  }
  try {
    session_->setObject(doc_->source(), doc_->sourceWorld());  // the document's source itself, and its world
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    if (!quiet) QMessageBox::warning(this, "Cannot open the map", lastError_);
    return false;
  }
  detail_->setSource(doc_->map(), doc_->source());
  updateCompare();  // the session object is now the source
  if (!grasps_->grasps().empty()) showAuthoredGrasp(0);  // the first grasp, on the hand and the view sphere
  return true;
}

void MainWindow::refreshMapViews() {
  sphere_->setMap(doc_->map());
  if (sphere3d_->selected() != sphere_->selected() || !doc_->map()) sphere3d_->setSelected(sphere_->selected());
  sphere3d_->setMap(doc_->map(), doc_->source());
  QStringList targets, tasks;
  if (doc_->map()) {
    targets = plans_->targetsOfClass(doc_->map()->meta.objectClass);
    for (const std::string& label : doc_->map()->labels())
      if (!tasks.contains(QString::fromStdString(label))) tasks << QString::fromStdString(label);
  }
  planning_->setChoices(targets, tasks);
}

void MainWindow::selectEntry(long entry) {
  sphere_->setSelected(entry);
  sphere3d_->setSelected(entry);  // the two pictures of the sphere say the same
  if (!detail_->showEntry(entry)) statusBar()->showMessage(detail_->errorText());
}

void MainWindow::snapHandToEntry(long entry) {
  if (!doc_->map() || !session_->world() || entry < 0 || entry >= static_cast<long>(doc_->map()->entries.size())) return;
  session_->placeOn(doc_->map()->entries[static_cast<size_t>(entry)].direction);
}

bool MainWindow::authorCurrentGrasp(const QString& label) {
  const std::optional<size_t> entry = doc_->authorClosedGrasp(*session_, label.toStdString(), &lastError_);
  if (entry) selectEntry(static_cast<long>(*entry));  // where it went: its depth view and feature
  return entry.has_value();
}

void MainWindow::mapChanged() {
  std::vector<widgets::GraspRow> rows;
  if (doc_->map())
    for (size_t e = 0; e < doc_->map()->entries.size(); ++e)
      for (size_t k = 0; k < doc_->map()->entries[e].grasps.size(); ++k) {
        widgets::GraspRow r;
        r.entry = static_cast<long>(e);
        r.index = static_cast<int>(k);
        r.latDeg = doc_->map()->entries[e].direction.latDeg;
        r.lonDeg = doc_->map()->entries[e].direction.lonDeg;
        r.label = QString::fromStdString(doc_->map()->entries[e].grasps[k].label);
        r.epsilon = doc_->map()->entries[e].grasps[k].epsilon;
        rows.push_back(r);
      }
  grasps_->setGrasps(rows);
  refreshMapViews();
  updateTitle();
}

void MainWindow::chooseMap() {
  const QString file = QFileDialog::getOpenFileName(this, "Open a map", dialogDir(), "SemGrasp maps (*.sgmap);;All files (*)");
  if (file.isEmpty()) return;
  noteDialogFile(file);
  if (openMap(file)) noteRecent(file);
}

bool MainWindow::showAuthoredGrasp(int row) {
  const auto& rows = grasps_->grasps();
  if (!doc_->map() || !doc_->source() || row < 0 || row >= static_cast<int>(rows.size())) return false;
  const auto& r = rows[static_cast<size_t>(row)];
  try {
    const HandState s = doc_->graspState(static_cast<size_t>(r.entry), static_cast<size_t>(r.index), *hand_);
    if (!sameObject(session_->object(), doc_->source().get())) session_->setObject(doc_->source(), doc_->sourceWorld());
    session_->showGrasp(s);
    scene_->fitView();
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    statusBar()->showMessage(lastError_);
    return false;
  }
  selectEntry(r.entry);
  statusBar()->showMessage(QString("%1 at lat %2°, lon %3°").arg(r.label).arg(r.latDeg).arg(r.lonDeg));
  return true;
}

}  // namespace semgrasp::app
