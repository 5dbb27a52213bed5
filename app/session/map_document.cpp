#include "app/session/map_document.h"

#include <QFile>
#include <QFileInfo>
#include <QMetaObject>
#include <QTimer>
#include <QUndoStack>

#include "app/session/grasp_session.h"
#include "app/session/map_commands.h"
#include "app/session/object_loading.h"
#include "app/session/wait_for_signal.h"
#include "core/common/error.h"
#include "core/grasp/grasp_record.h"
#include "core/map/map_io.h"
#include "core/map/map_source.h"
#include "core/map/view_estimate.h"
#include "core/render/depth_renderer.h"
#include "core/semantic/grasp_authoring.h"

namespace semgrasp::app {

MapDocument::MapDocument(QObject* parent) : QObject(parent), undo_(new QUndoStack(this)), autosave_(new QTimer(this)) {
  connect(undo_, &QUndoStack::cleanChanged, this, &MapDocument::modifiedChanged);
  autosave_->setSingleShot(true);
  autosave_->setInterval(3000);  // a few seconds after the last edit
  connect(autosave_, &QTimer::timeout, this, [this] { writeAutosave(); });
  // Timed once the stack has moved: inside an edit's redo the stack is still clean, so the first
  // edit after an open or a save would otherwise never be autosaved.
  connect(undo_, &QUndoStack::indexChanged, this, [this] {
    if (modified()) autosave_->start();
    else autosave_->stop();
  });
}

MapDocument::~MapDocument() {
  buildJob_.reset();  // cancels and joins; its queued wake-ups die with this object
  // The undo stack (a child) dies after our members and signals cleanChanged as it goes.
  undo_->disconnect(this);
  autosave_->stop();
}

bool MapDocument::openFile(const QString& path, bool useAutosave, const std::shared_ptr<const HandModel>& hand, QString* error) {
  try {
    AffordanceMap map = loadMap((useAutosave ? autosavePath(path) : path).toStdString());
    auto object = std::make_shared<const ObjectModel>(loadAnyObject(map.meta.objectName));
    requireBuiltOn(map.meta, *object, path.toStdString());
    auto world = makeSessionWorld(hand, object->mesh);
    open(std::move(map), path, useAutosave, {std::move(object), std::move(world)});
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

bool MapDocument::modified() const { return map_ && (!undo_->isClean() || differsFromFile_); }

bool MapDocument::hasNewerAutosave(const QString& mapPath) {
  const QString autosave = autosavePath(mapPath);
  return QFileInfo::exists(autosave) && QFileInfo(autosave).lastModified() > QFileInfo(mapPath).lastModified();
}

void MapDocument::open(AffordanceMap map, const QString& path, bool recovered, MapSource source) {
  map_ = std::make_shared<AffordanceMap>(std::move(map));
  source_ = std::move(source);
  path_ = path;
  undo_->clear();
  differsFromFile_ = recovered;  // recovered changes are not in the file yet
  autosave_->stop();
  emit changed();
  emit modifiedChanged();
}

void MapDocument::adopt(AffordanceMap map, MapSource source) {
  map_ = std::make_shared<AffordanceMap>(std::move(map));
  source_ = std::move(source);
  path_.clear();
  undo_->clear();
  differsFromFile_ = true;  // nothing on disk yet
  emit changed();
  emit modifiedChanged();
}

void MapDocument::setSourceParts(const std::vector<PartRegion>& parts) {
  if (!source_.object) return;
  auto object = std::make_shared<ObjectModel>(*source_.object);
  object->info.parts = parts;
  source_.object = std::move(object);
}

bool MapDocument::save(QString* error) {
  if (!map_) {
    *error = "no map is open";
    return false;
  }
  if (path_.isEmpty()) {
    *error = "the map has no file yet: use Save map as";
    return false;
  }
  try {
    saveMap(*map_, path_.toStdString());
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  undo_->setClean();
  differsFromFile_ = false;
  QFile::remove(autosavePath(path_));
  autosave_->stop();
  emit modifiedChanged();
  return true;
}

bool MapDocument::saveAs(const QString& path, QString* error) {
  const QString before = path_;
  path_ = path;
  if (!save(error)) {
    path_ = before;
    return false;
  }
  if (!before.isEmpty() && before != path) QFile::remove(autosavePath(before));
  return true;
}

bool MapDocument::writeAutosave(QString* error) {
  if (!modified() || path_.isEmpty()) return true;
  try {
    saveMap(*map_, autosavePath(path_).toStdString());
  } catch (const std::exception& e) {
    const QString why = QString::fromStdString(e.what());
    if (error) *error = why;
    emit autosaveFailed(why);
    return false;
  }
  return true;
}

void MapDocument::addGrasp(size_t entry, GraspRecord grasp) {
  undo_->push(new AddGraspCommand(map_, entry, std::move(grasp), [this] { edited(); }));
}

void MapDocument::deleteGrasp(size_t entry, size_t index) {
  undo_->push(new DeleteGraspCommand(map_, entry, index, [this] { edited(); }));
}

void MapDocument::renameGrasp(size_t entry, size_t index, const std::string& label) {
  undo_->push(new RenameGraspCommand(map_, entry, index, label, [this] { edited(); }));
}

std::optional<size_t> MapDocument::authorClosedGrasp(const GraspSession& session, const std::string& label, QString* error) {
  if (!map_) {
    *error = "open a map first (File > Open map)";
    return std::nullopt;
  }
  if (!session.closed()) {
    *error = "close the hand first: only a closed grasp can be saved";
    return std::nullopt;
  }
  try {
    AffordanceMap trial = *map_;  // authorGrasp adds to a copy; the undo stack makes the real change
    const AuthoredGrasp a = authorGrasp(trial, *session.object(), *session.world(), session.outcome(), session.beforeClose(), label);
    if (!a.ok) {
      *error = QString::fromStdString("not saved: " + a.reason);
      return std::nullopt;
    }
    addGrasp(a.entry, trial.entries[a.entry].grasps[a.index]);
    return a.entry;
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return std::nullopt;
  }
}

HandState MapDocument::graspState(size_t entry, size_t index, const HandModel& hand) const {
  const std::string which = (path_.isEmpty() ? std::string("the map") : path_.toStdString()) + " (grasp " + std::to_string(index) +
                            " of entry " + std::to_string(entry) + ")";
  return recordState(map_->entries.at(entry).grasps.at(index), hand, which);
}

std::optional<DepthImage> MapDocument::entryView(const AffordanceMap& map, size_t entry) const {
  if (!source_.object || !builtOn(map.meta, *source_.object)) return std::nullopt;
  const auto renderer = makeEmbreeRenderer(source_.object->mesh);  // as buildMap renders
  return renderView(*renderer, source_.object->mesh, map.entries.at(entry).direction, map.meta.camera);
}

bool MapDocument::startBuild(std::shared_ptr<const ObjectModel> object, const MapBuildParams& params, QString* error) {
  if (buildJob_) {
    *error = "a map is being built";
    return false;
  }
  if (!object) {
    *error = "open an object first";
    return false;
  }
  built_.reset();
  buildError_.clear();
  // Wake-ups queued to this object's thread: progress and the result are taken there.
  buildJob_ = std::make_unique<WorkerJob<AffordanceMap>>(
      [object, params](const Progress& progress) { return buildMap(*object, params, progress); },
      [this] { QMetaObject::invokeMethod(this, [this] { buildFinished(); }, Qt::QueuedConnection); },
      [this] {
        QMetaObject::invokeMethod(this, [this] {
          if (buildJob_ && !buildJob_->finished()) emit buildProgressed(buildJob_->fraction());
        }, Qt::QueuedConnection);
      });
  return true;
}

void MapDocument::cancelBuild() {
  if (buildJob_) buildJob_->cancel();
}

bool MapDocument::waitForBuild(int timeoutMs) {
  if (!buildJob_) return true;
  waitForSignal(this, &MapDocument::buildEnded, timeoutMs);
  return buildJob_ == nullptr;
}

void MapDocument::buildFinished() {
  if (!buildJob_ || !buildJob_->finished()) return;  // a wake-up of a job already taken
  std::unique_ptr<WorkerJob<AffordanceMap>> job = std::move(buildJob_);
  if (job->result()) built_ = std::move(*job->result());
  else buildError_ = job->cancelled() ? QString("map building cancelled") : "map building failed: " + QString::fromStdString(job->error());
  emit buildEnded();
}

bool MapDocument::adoptBuilt(MapSource current, QString* error) {
  if (!built_) {
    *error = buildError_.isEmpty() ? QString("no map was built") : buildError_;
    return false;
  }
  // The person may have opened another object meanwhile: the map belongs to the one it was built on.
  if (!current.object || !builtOn(built_->meta, *current.object)) {
    *error = QString("the map of %1 was built, but the session moved to another object; it was not kept")
                 .arg(QString::fromStdString(built_->meta.objectName));
    built_.reset();
    return false;
  }
  AffordanceMap map = std::move(*built_);
  built_.reset();
  adopt(std::move(map), std::move(current));  // nothing on disk yet
  return true;
}

void MapDocument::edited() { emit changed(); }

}  // namespace semgrasp::app
