#pragma once
// An open affordance map as a document, without a window: the map, its source object and that
// object's collision world (exemplars are shown and judged on it), its file, the undo stack of
// its grasp edits, whether it differs from the file, and the autosave beside the file a few
// seconds after each edit. The main window shows it; tests drive it alone.
#include <QObject>
#include <QString>
#include <memory>

#include "core/contact/grasp_world.h"
#include "core/map/affordance_map.h"
#include "core/mesh/object_model.h"

class QTimer;
class QUndoStack;

namespace semgrasp::app {

struct MapSource {
  std::shared_ptr<const ObjectModel> object;  // the object the map was built on
  std::shared_ptr<const GraspWorld> world;    // its collision world, shared with whoever judges grasps on it
};

class MapDocument : public QObject {
  Q_OBJECT

 public:
  explicit MapDocument(QObject* parent = nullptr);
  ~MapDocument() override;

  const std::shared_ptr<AffordanceMap>& map() const { return map_; }  // null when none is open
  const QString& path() const { return path_; }                       // empty for a new map
  const std::shared_ptr<const ObjectModel>& source() const { return source_.object; }  // null without one
  const std::shared_ptr<const GraspWorld>& sourceWorld() const { return source_.world; }
  QUndoStack* undoStack() const { return undo_; }
  bool modified() const;  // edited since the file was written, recovered from an autosave, or new

  static QString autosavePath(const QString& mapPath) { return mapPath + ".autosave"; }
  static bool hasNewerAutosave(const QString& mapPath);

  // `map` as read from `path` (or from its autosave when `recovered`: then it differs from the file).
  void open(AffordanceMap map, const QString& path, bool recovered, MapSource source = {});
  void adopt(AffordanceMap map, MapSource source = {});  // a new map with no file yet
  // The same source with new part regions (its mesh, hash and world stay: the map stays valid).
  void setSourceParts(const std::vector<PartRegion>& parts);
  // Atomically over path() (saveAs: under `path`, which the document then keeps); the modified
  // state and the autosave go. False with `error` set when it cannot be written.
  bool save(QString* error);
  bool saveAs(const QString& path, QString* error);
  bool writeAutosave(QString* error);  // now; a new map has no file to sit beside, so none

  // Undoable edits of the grasps (each emits changed()).
  void addGrasp(size_t entry, StoredGrasp grasp);
  void deleteGrasp(size_t entry, size_t index);
  void renameGrasp(size_t entry, size_t index, const std::string& label);

 signals:
  void changed();               // another map, or its grasps changed (an edit, undo or redo)
  void modifiedChanged();       // modified() may have changed
  void autosaveFailed(const QString& why);

 private:
  void edited();
  std::shared_ptr<AffordanceMap> map_;
  MapSource source_;
  QString path_;
  QUndoStack* undo_ = nullptr;
  QTimer* autosave_ = nullptr;
  bool differsFromFile_ = false;
};

}  // namespace semgrasp::app
