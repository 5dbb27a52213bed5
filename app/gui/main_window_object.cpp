// The main window's object: opening one (bundled, the person's own, or a bare mesh), setting a
// bare mesh's class, scale and upright rotation with the object panel, and saving it as an object
// so that it can be reopened by name, planned on as a target, and found again by its maps.
#include <QDir>
#include <QFileDialog>
#include <QMessageBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <filesystem>

#include "app/gui/main_window.h"
#include "core/common/error.h"
#include "core/grasp/task_constraints.h"
#include "widgets/grasp_list_panel.h"
#include "widgets/object_panel.h"
#include "widgets/parts_editor.h"
#include "widgets/scene_view.h"

namespace semgrasp::app {

// Qt's AppDataLocation is where core looks for a person's objects too, so the CLI finds them by name.
QString MainWindow::userModelsDir() { return QString::fromStdString(semgrasp::userModelsDir()); }

ObjectModel MainWindow::loadAnyObject(const std::string& nameOrPath) { return loadObject(nameOrPath, defaultModelsDir()); }

void MainWindow::adoptObject(ObjectModel o) {
  session_->setObject(std::move(o));  // the hand placed at its start
  scene_->setObject(*session_->object());
  // Bundled objects are as their object.json says; the person's own may be set up again.
  objectPanel_->setObject(*session_->object(), !objectBundled());
  partsEditor_->setParts(session_->object()->info.parts, !objectBundled());
  partsEditor_->setNewPartBox(session_->object()->mesh.bounds());
  QStringList tasks;
  for (const auto& t : tasksOfClass(session_->object()->info.objectClass)) tasks << QString::fromStdString(t);
  grasps_->setTasks(tasks);
  updateTitle();
  showOutcome();  // the hand as placed, on the new object
  updateCompare();
  statusBar()->showMessage(QString("%1: %2 triangles, class %3")
                               .arg(QString::fromStdString(session_->object()->info.name))
                               .arg(session_->object()->mesh.triangles.size())
                               .arg(QString::fromStdString(session_->object()->info.objectClass.empty() ? "none" : session_->object()->info.objectClass)));
}

bool MainWindow::objectBundled() const { return session_->object() && session_->object()->info.meshPath.rfind(defaultModelsDir(), 0) == 0; }

bool MainWindow::setObjectParts(const std::vector<PartRegion>& parts) {
  if (!session_->object() || objectBundled()) {
    lastError_ = "the parts of a bundled object are as its object.json says";
    return false;
  }
  session_->setParts(parts);  // not the mesh: the content hash, the world and the maps stay valid
  if (sameObject(doc_->source().get(), session_->object())) doc_->setSourceParts(parts);
  scene_->setParts(parts);
  statusBar()->showMessage(QString("%1 parts on %2: Save (Object panel) keeps them")
                               .arg(parts.size())
                               .arg(QString::fromStdString(session_->object()->info.name)));
  return true;
}

bool MainWindow::openMeshInOtherUnits(const QString& path) {
  const std::filesystem::path file = path.toStdString();
  if (!std::filesystem::is_regular_file(file) || file.extension() == ".json") return false;
  std::string name = file.stem().string();
  for (char& c : name)
    if (!isSafeObjectName(std::string(1, c))) c = '_';
  for (const auto& [scale, unit] : {std::pair{0.001, "millimetres"}, {0.01, "centimetres"}, {0.0254, "inches"}}) {
    try {
      adoptObject(setUpObject(file.string(), ObjectSetup{name, "", scale, Eigen::Vector3d::Zero()}));
    } catch (const Error&) {
      continue;
    }
    statusBar()->showMessage(QString("%1 is too large to be in metres: opened as %2 (scale %3). Check it in the Object panel.")
                                 .arg(path, unit)
                                 .arg(scale));
    return true;
  }
  return false;
}

bool MainWindow::haveObject() {
  if (!session_->object()) lastError_ = "open an object first";
  return session_->object() != nullptr;
}

bool MainWindow::applyObjectSetup(const ObjectSetup& setup) {
  if (!haveObject()) return false;
  if (doc_->source() && doc_->map() && session_->object()->info.name == doc_->source()->info.name) {
    lastError_ = QString("%1 is the source of the open map: changing its geometry would leave the map behind; "
                         "open the mesh on its own to set it up")
                     .arg(QString::fromStdString(session_->object()->info.name));
    return false;
  }
  try {
    ObjectModel o = setUpObject(session_->object()->info.meshPath, setup);
    o.info.parts = session_->object()->info.parts;  // kept in the canonical frame they were drawn in
    o.info.attribution = session_->object()->info.attribution;
    adoptObject(std::move(o));
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

bool MainWindow::saveObjectTo(const QString& modelsDir) {
  if (!haveObject()) return false;
  try {
    // The panel may hold edits not applied yet: what is saved is what the person sees set up.
    if (objectPanel_->editable()) {
      const ObjectSetup s = objectPanel_->setup();
      if (s.name != session_->object()->info.name || s.objectClass != session_->object()->info.objectClass || s.scale != session_->object()->info.scale ||
          !rotationFromRpyDeg(s.rpyDeg).isApprox(session_->object()->info.rotation, 1e-12))
        if (!applyObjectSetup(s)) return false;
    }
    const QString dir = modelsDir + "/objects";
    QDir().mkpath(dir);
    saveObject(*session_->object(), dir.toStdString());
    adoptObject(loadObject(session_->object()->info.name, modelsDir.toStdString()));  // from now on, the saved copy
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    return false;
  }
  planTargetsClass_.clear();  // a new object of the map's class is a new planning target
  if (doc_->map()) refreshMapViews();
  statusBar()->showMessage(QString("saved %1 in %2/objects").arg(QString::fromStdString(session_->object()->info.name), modelsDir));
  return true;
}

void MainWindow::chooseSaveObject() {
  // The person's objects folder is where the app looks for objects by name; elsewhere is allowed.
  QDir().mkpath(userModelsDir());
  const QString dir = QFileDialog::getExistingDirectory(this, "Save the object in (a models folder: it goes into objects/NAME)", userModelsDir());
  if (dir.isEmpty()) return;
  if (!saveObjectTo(dir)) QMessageBox::warning(this, "Save the object", lastError_);
}

}  // namespace semgrasp::app
