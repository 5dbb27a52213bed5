#include "app/session/map_document.h"

#include <QFile>
#include <QFileInfo>
#include <QTimer>
#include <QUndoStack>

#include "app/session/map_commands.h"
#include "core/map/map_io.h"

namespace semgrasp::app {

MapDocument::MapDocument(QObject* parent) : QObject(parent), undo_(new QUndoStack(this)), autosave_(new QTimer(this)) {
  connect(undo_, &QUndoStack::cleanChanged, this, &MapDocument::modifiedChanged);
  autosave_->setSingleShot(true);
  autosave_->setInterval(3000);  // a few seconds after the last edit
  connect(autosave_, &QTimer::timeout, this, [this] {
    QString why;
    if (!writeAutosave(&why)) emit autosaveFailed(why);
  });
}

MapDocument::~MapDocument() {
  // The undo stack (a child) dies after our members and signals cleanChanged as it goes.
  undo_->disconnect(this);
  autosave_->stop();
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
    *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

void MapDocument::addGrasp(size_t entry, StoredGrasp grasp) {
  undo_->push(new AddGraspCommand(map_, entry, std::move(grasp), [this] { edited(); }));
}

void MapDocument::deleteGrasp(size_t entry, size_t index) {
  undo_->push(new DeleteGraspCommand(map_, entry, index, [this] { edited(); }));
}

void MapDocument::renameGrasp(size_t entry, size_t index, const std::string& label) {
  undo_->push(new RenameGraspCommand(map_, entry, index, label, [this] { edited(); }));
}

void MapDocument::edited() {
  emit changed();
  if (modified()) autosave_->start();
}

}  // namespace semgrasp::app
