// The main window's map and its semantic grasps: opening a map (with autosave recovery and a
// check that it was built on this mesh), authoring the closed grasp into it through the undo
// stack, saving it atomically, the autosave, and the views that follow the map (grasp list, view
// sphere, entry detail, planning choices).
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>
#include <QUndoStack>

#include "app/gui/main_window.h"
#include "app/session/map_commands.h"
#include "core/common/error.h"
#include "core/map/map_io.h"
#include "core/semantic/grasp_authoring.h"
#include "core/semantic/semantic_grasp.h"
#include "widgets/grasp_list_panel.h"
#include "widgets/planning_panel.h"
#include "widgets/scene_view.h"
#include "widgets/view_detail.h"
#include "widgets/view_sphere_3d.h"
#include "widgets/view_sphere_browser.h"

namespace semgrasp::app {

bool MainWindow::openMap(const QString& path, bool quiet, bool recover) {
  if (mapModified() && !quiet) {
    if (QMessageBox::question(this, "Open map", "The current map has unsaved changes. Discard them?") != QMessageBox::Yes) return false;
  }
  try {
    QString source = path;
    if (MapDocument::hasNewerAutosave(path)) {
      const bool use = quiet ? recover
                             : QMessageBox::question(this, "Recover", QString("%1 has an autosave newer than the map. Recover the "
                                                                              "unsaved changes?").arg(path)) == QMessageBox::Yes;
      if (use) source = autosavePath(path);
    }
    AffordanceMap map = loadMap(source.toStdString());
    const ObjectModel object = loadAnyObject(map.meta.objectName);
    if (object.mesh.contentHash() != map.meta.objectHash)
      throw FileError(path.toStdString(), "was built on another mesh of " + map.meta.objectName + " (hash " + map.meta.objectHash +
                                              ", the bundled one is " + object.mesh.contentHash() + ")");
    if (!openObject(QString::fromStdString(map.meta.objectName), quiet)) return false;
    // The document owns the source as opened, and the session's world of it.
    doc_->open(std::move(map), path, source != path, {std::make_shared<const ObjectModel>(*session_->object()), session_->world()});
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
  QStringList tasks;
  if (doc_->map() && planTargetsClass_ != doc_->map()->meta.objectClass) {  // loading every object: once per class
    classTargets_.clear();
    planTargetsClass_ = doc_->map()->meta.objectClass;
    // Bundled targets of the class, then the person's own objects of the class (any role).
    for (const std::string& dir : {defaultModelsDir(), userModelsDir().toStdString()}) {
      for (const auto& name : listObjects(dir)) {
        try {
          const ObjectModel o = loadObject(name, dir);
          const bool mine = dir != defaultModelsDir();
          if ((mine || o.info.role == "target") && o.info.objectClass == doc_->map()->meta.objectClass && !classTargets_.contains(QString::fromStdString(name)))
            classTargets_ << QString::fromStdString(name);
        } catch (const Error&) {
          continue;  // a broken object is not a target
        }
      }
    }
  }
  if (doc_->map())
    for (const std::string& label : doc_->map()->labels())
      if (!tasks.contains(QString::fromStdString(label))) tasks << QString::fromStdString(label);
  planning_->setChoices(classTargets_, tasks);
}

void MainWindow::selectEntry(long entry) {
  sphere_->setSelected(entry);
  sphere3d_->setSelected(entry);  // the two pictures of the sphere say the same
  if (!detail_->showEntry(entry)) statusBar()->showMessage(detail_->errorText());
}

void MainWindow::snapHandToEntry(long entry) {
  if (!doc_->map() || !session_->world() || entry < 0 || entry >= static_cast<long>(doc_->map()->entries.size())) return;
  placeHandOn(doc_->map()->entries[static_cast<size_t>(entry)].direction);
}

bool MainWindow::mapModified() const { return doc_->modified(); }

bool MainWindow::saveMapFile() {
  if (!doc_->save(&lastError_)) return false;
  updateTitle();
  return true;
}

bool MainWindow::authorCurrentGrasp(const QString& label) {
  if (!doc_->map()) {
    lastError_ = "open a map first (File > Open map)";
    return false;
  }
  if (!session_->closed()) {
    lastError_ = "close the hand first: only a closed grasp can be saved";
    return false;
  }
  try {
    AffordanceMap trial = *doc_->map();  // authorGrasp adds to a copy; the undo stack makes the real change
    const AuthoredGrasp a = authorGrasp(trial, *session_->object(), *session_->world(), session_->outcome(), session_->beforeClose(), label.toStdString());
    if (!a.ok) {
      lastError_ = QString::fromStdString("not saved: " + a.reason);
      return false;
    }
    doc_->addGrasp(a.entry, trial.entries[a.entry].grasps[a.index]);
    selectEntry(static_cast<long>(a.entry));  // where it went: its depth view and feature
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    return false;
  }
  return true;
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
        try {
          r.epsilon = fromRecord(doc_->map()->entries[e].grasps[k].record, "map").epsilon;
        } catch (const Error&) {
          r.epsilon = 0.0;
        }
        rows.push_back(r);
      }
  grasps_->setGrasps(rows);
  refreshMapViews();
  updateTitle();
}

void MainWindow::writeAutosave() {
  QString why;
  if (!doc_->writeAutosave(&why)) statusBar()->showMessage("autosave failed: " + why);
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
    const SemanticGrasp g =
        fromRecord(doc_->map()->entries[static_cast<size_t>(r.entry)].grasps[static_cast<size_t>(r.index)].record, "map");
    if (!sameObject(session_->object(), doc_->source().get())) adoptObject(*doc_->source());  // the map's source itself
    const HandState s = hand_->stateFromJoints(g.wrist, g.joints);
    session_->setPregrasp(s);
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
