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
#include "app/gui/map_commands.h"
#include "core/common/error.h"
#include "core/map/map_io.h"
#include "core/semantic/grasp_authoring.h"
#include "core/semantic/semantic_grasp.h"
#include "widgets/grasp_list_panel.h"
#include "widgets/planning_panel.h"
#include "widgets/view_detail.h"
#include "widgets/view_sphere_browser.h"

namespace semgrasp::app {

bool MainWindow::openMap(const QString& path, bool quiet, bool recover) {
  if (mapModified() && !quiet) {
    if (QMessageBox::question(this, "Open map", "The current map has unsaved changes. Discard them?") != QMessageBox::Yes) return false;
  }
  try {
    QString source = path;
    const QString autosave = autosavePath(path);
    if (QFileInfo::exists(autosave) && QFileInfo(autosave).lastModified() > QFileInfo(path).lastModified()) {
      const bool use = quiet ? recover
                             : QMessageBox::question(this, "Recover", QString("%1 has an autosave newer than the map. Recover the "
                                                                              "unsaved changes?").arg(path)) == QMessageBox::Yes;
      if (use) source = autosave;
    }
    auto map = std::make_shared<AffordanceMap>(loadMap(source.toStdString()));
    const ObjectModel object = loadAnyObject(map->meta.objectName);
    if (object.mesh.contentHash() != map->meta.objectHash)
      throw FileError(path.toStdString(), "was built on another mesh of " + map->meta.objectName + " (hash " + map->meta.objectHash +
                                              ", the bundled one is " + object.mesh.contentHash() + ")");
    if (!openObject(QString::fromStdString(map->meta.objectName), quiet)) return false;
    map_ = std::move(map);
    source_ = std::make_shared<const ObjectModel>(*object_);
    sourceWorld_ = world_;
    mapPath_ = path;
    undo_->clear();
    mapDiffersFromFile_ = source != path;  // recovered changes are not in the file yet
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    if (!quiet) QMessageBox::warning(this, "Cannot open the map", lastError_);
    return false;
  }
  mapChanged();
  autosave_->stop();
  detail_->setSource(map_, source_);
  updateCompare();  // the session object is now the source
  if (!grasps_->grasps().empty()) showAuthoredGrasp(0);  // the first grasp, on the hand and the view sphere
  return true;
}

void MainWindow::refreshMapViews() {
  sphere_->setMap(map_);
  QStringList tasks;
  if (map_ && planTargetsClass_ != map_->meta.objectClass) {  // loading every object: once per class
    planTargets_.clear();
    planTargetsClass_ = map_->meta.objectClass;
    // Bundled targets of the class, then the person's own objects of the class (any role).
    for (const std::string& dir : {defaultModelsDir(), userModelsDir().toStdString()}) {
      for (const auto& name : listObjects(dir)) {
        try {
          const ObjectModel o = loadObject(name, dir);
          const bool mine = dir != defaultModelsDir();
          if ((mine || o.info.role == "target") && o.info.objectClass == map_->meta.objectClass && !planTargets_.contains(QString::fromStdString(name)))
            planTargets_ << QString::fromStdString(name);
        } catch (const Error&) {
          continue;  // a broken object is not a target
        }
      }
    }
  }
  if (map_) {
    for (const auto& e : map_->entries)
      for (const auto& g : e.grasps)
        if (!tasks.contains(QString::fromStdString(g.label))) tasks << QString::fromStdString(g.label);
  }
  planning_->setChoices(planTargets_, tasks);
}

void MainWindow::selectEntry(long entry) {
  sphere_->setSelected(entry);
  if (!detail_->showEntry(entry)) statusBar()->showMessage(detail_->errorText());
}

void MainWindow::snapHandToEntry(long entry) {
  if (!map_ || !world_ || entry < 0 || entry >= static_cast<long>(map_->entries.size())) return;
  placeHandOn(map_->entries[static_cast<size_t>(entry)].direction);
}

bool MainWindow::mapModified() const { return map_ && (!undo_->isClean() || mapDiffersFromFile_); }

bool MainWindow::saveMapFile() {
  if (!map_) {
    lastError_ = "no map is open";
    return false;
  }
  if (mapPath_.isEmpty()) {
    lastError_ = "the map has no file yet: use Save map as";
    return false;
  }
  try {
    saveMap(*map_, mapPath_.toStdString());
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    return false;
  }
  undo_->setClean();
  mapDiffersFromFile_ = false;
  QFile::remove(autosavePath(mapPath_));
  autosave_->stop();
  updateTitle();
  return true;
}

bool MainWindow::authorCurrentGrasp(const QString& label) {
  if (!map_) {
    lastError_ = "open a map first (File > Open map)";
    return false;
  }
  if (!closed_) {
    lastError_ = "close the hand first: only a closed grasp can be saved";
    return false;
  }
  try {
    AffordanceMap trial = *map_;  // authorGrasp adds to a copy; the undo stack makes the real change
    const AuthoredGrasp a = authorGrasp(trial, *object_, *world_, outcome_, beforeClose_, label.toStdString());
    if (!a.ok) {
      lastError_ = QString::fromStdString("not saved: " + a.reason);
      return false;
    }
    undo_->push(new AddGraspCommand(map_, a.entry, trial.entries[a.entry].grasps[a.index], [this] { mapChanged(); }));
    selectEntry(static_cast<long>(a.entry));  // where it went: its depth view and feature
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

void MainWindow::mapChanged() {
  std::vector<widgets::GraspRow> rows;
  if (map_)
    for (size_t e = 0; e < map_->entries.size(); ++e)
      for (size_t k = 0; k < map_->entries[e].grasps.size(); ++k) {
        widgets::GraspRow r;
        r.entry = static_cast<long>(e);
        r.index = static_cast<int>(k);
        r.latDeg = map_->entries[e].direction.latDeg;
        r.lonDeg = map_->entries[e].direction.lonDeg;
        r.label = QString::fromStdString(map_->entries[e].grasps[k].label);
        try {
          r.epsilon = fromRecord(map_->entries[e].grasps[k].record, "map").epsilon;
        } catch (const Error&) {
          r.epsilon = 0.0;
        }
        rows.push_back(r);
      }
  grasps_->setGrasps(rows);
  refreshMapViews();
  updateTitle();
  if (mapModified()) autosave_->start();
}

void MainWindow::writeAutosave() {
  if (!mapModified() || mapPath_.isEmpty()) return;  // a new map has no file to sit beside yet
  try {
    saveMap(*map_, autosavePath(mapPath_).toStdString());
  } catch (const std::exception& e) {
    statusBar()->showMessage("autosave failed: " + QString::fromStdString(e.what()));
  }
}

void MainWindow::chooseMap() {
  const QString file = QFileDialog::getOpenFileName(this, "Open a map", dialogDir(), "SemGrasp maps (*.sgmap);;All files (*)");
  if (file.isEmpty()) return;
  noteDialogFile(file);
  if (openMap(file)) noteRecent(file);
}

bool MainWindow::showAuthoredGrasp(int row) {
  const auto& rows = grasps_->grasps();
  if (!map_ || !source_ || row < 0 || row >= static_cast<int>(rows.size())) return false;
  const auto& r = rows[static_cast<size_t>(row)];
  try {
    const SemanticGrasp g =
        fromRecord(map_->entries[static_cast<size_t>(r.entry)].grasps[static_cast<size_t>(r.index)].record, "map");
    if (!object_ || object_->info.name != source_->info.name)
      if (!openObject(QString::fromStdString(source_->info.name), true)) return false;
    const HandState s = hand_->stateFromJoints(g.wrist, g.joints);
    beforeClose_ = s;
    setHandState(s);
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
