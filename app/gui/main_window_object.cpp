// The main window's object: opening one (bundled, the person's own, or a bare mesh), setting a
// bare mesh's class, scale and upright rotation with the object panel, and saving it as an object
// so that it can be reopened by name, planned on as a target, and found again by its maps. What
// is loaded and kept is decided in app/session (object_loading.h); here it is asked for and shown.
#include <QDir>
#include <QFileDialog>
#include <QMessageBox>
#include <QStatusBar>

#include "app/gui/main_window.h"
#include "app/session/object_loading.h"
#include "core/grasp/task_constraints.h"
#include "widgets/grasp_list_panel.h"
#include "widgets/object_panel.h"
#include "widgets/parts_editor.h"
#include "widgets/scene_view.h"

namespace semgrasp::app {

bool MainWindow::openObject(const QString& nameOrPath, bool quiet) {
  try {
    session_->setObject(loadAnyObject(nameOrPath.toStdString()));
    return true;
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());  // what is wrong with it, if no other unit fits either
  }
  try {
    if (std::optional<ScaledMesh> scaled = loadInOtherUnits(nameOrPath)) {
      const QString note = QString("%1 is too large to be in metres: opened as %2 (scale %3). Check it in the Object panel.")
                               .arg(nameOrPath, scaled->unit)
                               .arg(scaled->scale);
      session_->setObject(std::move(scaled->object));
      statusBar()->showMessage(note);
      return true;
    }
  } catch (const std::exception&) {
    // the first error stands
  }
  if (!quiet) QMessageBox::warning(this, "Cannot open the object", lastError_);
  return false;
}

void MainWindow::showObject() {
  const ObjectModel& o = *session_->object();
  scene_->setObject(o);
  // Bundled objects are as their object.json says; the person's own may be set up again, but not
  // as a plan's target shown turned.
  const bool editable = !isBundled(o) && !plans_->isTurnedResult(&o);
  objectPanel_->setObject(o, editable);
  partsEditor_->setParts(o.info.parts, editable);
  partsEditor_->setNewPartBox(o.mesh.bounds());
  QStringList tasks;
  for (const auto& t : tasksOfClass(o.info.objectClass)) tasks << QString::fromStdString(t);
  grasps_->setTasks(tasks);
  updateTitle();
  showOutcome();  // the hand as placed, on the new object
  updateCompare();
  statusBar()->showMessage(QString("%1: %2 triangles, class %3")
                               .arg(QString::fromStdString(o.info.name))
                               .arg(o.mesh.triangles.size())
                               .arg(QString::fromStdString(o.info.objectClass.empty() ? "none" : o.info.objectClass)));
}

bool MainWindow::setObjectParts(const std::vector<PartRegion>& parts) {
  if (!session_->object() || isBundled(*session_->object())) {
    lastError_ = "the parts of a bundled object are as its object.json says";
    return false;
  }
  if (!notTurnedResult()) return false;
  const bool isSource = sameObject(doc_->source().get(), session_->object());
  session_->setParts(parts);  // not the mesh: the content hash, the world and the maps stay valid
  if (isSource) doc_->setSourceParts(parts);
  scene_->setParts(parts);
  statusBar()->showMessage(QString("%1 parts on %2: Save (Object panel) keeps them")
                               .arg(parts.size())
                               .arg(QString::fromStdString(session_->object()->info.name)));
  return true;
}

bool MainWindow::haveObject() {
  if (!session_->object()) lastError_ = "open an object first";
  return session_->object() != nullptr;
}

bool MainWindow::notTurnedResult() {
  if (!plans_->isTurnedResult(session_->object())) return true;
  lastError_ = QString("%1 is shown turned%2 as it was planned: open it on its own to set it up, change its parts or save it")
                   .arg(QString::fromStdString(session_->object()->info.name), turnedWords(plans_->resultYawDeg()));
  return false;
}

bool MainWindow::applyObjectSetup(const ObjectSetup& setup) {
  if (!haveObject() || !notTurnedResult()) return false;
  const ObjectModel& o = *session_->object();
  if (doc_->source() && doc_->map() && o.info.name == doc_->source()->info.name) {
    lastError_ = QString("%1 is the source of the open map: changing its geometry would leave the map behind; "
                         "open the mesh on its own to set it up")
                     .arg(QString::fromStdString(o.info.name));
    return false;
  }
  try {
    session_->setObject(setUpAgain(o, setup));
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

bool MainWindow::saveObjectTo(const QString& modelsDir) {
  if (!haveObject() || !notTurnedResult()) return false;
  try {
    // The panel may hold edits not applied yet: what is saved is what the person sees set up.
    if (objectPanel_->editable()) {
      const ObjectSetup s = objectPanel_->setup();
      const ObjectInfo& info = session_->object()->info;
      if (s.name != info.name || s.objectClass != info.objectClass || s.scale != info.scale ||
          !rotationFromRpyDeg(s.rpyDeg).isApprox(info.rotation, 1e-12))
        if (!applyObjectSetup(s)) return false;
    }
    session_->setObject(saveAndReload(*session_->object(), modelsDir));  // from now on, the saved copy
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    return false;
  }
  plans_->forgetTargets();  // a new object of the map's class is a new planning target
  if (doc_->map()) refreshMapViews();
  statusBar()->showMessage(QString("saved %1 in %2/objects").arg(QString::fromStdString(session_->object()->info.name), modelsDir));
  return true;
}

void MainWindow::chooseSaveObject() {
  // The person's objects folder is where the app looks for objects by name; elsewhere is allowed.
  const QString mine = QString::fromStdString(userModelsDir());
  QDir().mkpath(mine);
  const QString dir = QFileDialog::getExistingDirectory(this, "Save the object in (a models folder: it goes into objects/NAME)", mine);
  if (dir.isEmpty()) return;
  if (!saveObjectTo(dir)) QMessageBox::warning(this, "Save the object", lastError_);
}

}  // namespace semgrasp::app
