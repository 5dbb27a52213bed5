#pragma once
// An open affordance map as a document, without a window: the map, its source object and that
// object's collision world (exemplars are shown and judged on it), its file, the undo stack of
// its grasp edits, whether it differs from the file, the autosave beside the file a few seconds
// after each edit, and a new map being built in the background. The main window shows it; tests
// drive it alone.
#include <QObject>
#include <QString>
#include <memory>
#include <optional>

#include "app/session/worker_job.h"
#include "core/contact/grasp_world.h"
#include "core/hand/hand_model.h"
#include "core/map/affordance_map.h"
#include "core/map/map_builder.h"
#include "core/mesh/object_model.h"
#include "core/render/depth_image.h"

class QTimer;
class QUndoStack;

namespace semgrasp::app {

class GraspSession;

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

  // The map file at `path` (its autosave instead when `useAutosave`) and its source, found by the
  // map's object name among the bundled and saved objects and refused unless it is the mesh the
  // map was built on; the source's world is built for `hand`. False with `error` set, and the
  // document as it was, when any of it fails.
  bool openFile(const QString& path, bool useAutosave, const std::shared_ptr<const HandModel>& hand, QString* error);
  // `map` as read from `path` (or from its autosave when `recovered`: then it differs from the file).
  void open(AffordanceMap map, const QString& path, bool recovered, MapSource source = {});
  void adopt(AffordanceMap map, MapSource source = {});  // a new map with no file yet
  // The same source with new part regions (its mesh, hash and world stay: the map stays valid).
  void setSourceParts(const std::vector<PartRegion>& parts);
  // Atomically over path() (saveAs: under `path`, which the document then keeps); the modified
  // state and the autosave go. False with `error` set when it cannot be written.
  bool save(QString* error);
  bool saveAs(const QString& path, QString* error);
  // The autosave now (it is also written a few seconds after each edit), atomically as save() is;
  // a new map has no file to sit beside, so none. A failure is said by autosaveFailed too, however
  // it was asked for, so a window shows every one the same way.
  bool writeAutosave(QString* error = nullptr);

  // Undoable edits of the grasps (each emits changed()).
  void addGrasp(size_t entry, GraspRecord grasp);
  void deleteGrasp(size_t entry, size_t index);
  void renameGrasp(size_t entry, size_t index, const std::string& label);
  // `session`'s closed grasp authored under `label` (an undoable addGrasp): the entry it went to,
  // or none with `error` saying why (no map, the hand not closed, the grasp failing its checks).
  std::optional<size_t> authorClosedGrasp(const GraspSession& session, const std::string& label, QString* error);
  // Its joints taken by name; throws FileError naming the map and a joint `hand` has but the grasp lacks.
  HandState graspState(size_t entry, size_t index, const HandModel& hand) const;
  // Entry `entry` of `map` (this document's or a copy, as a plan keeps) as the map's camera saw
  // the source when the map was built; none when `map` is not of this document's source mesh.
  std::optional<DepthImage> entryView(const AffordanceMap& map, size_t entry) const;

  // A new map of `object` built on a worker thread, one at a time (the document is untouched
  // meanwhile): buildProgressed while it runs, buildEnded once it has ended, however it ended.
  bool startBuild(std::shared_ptr<const ObjectModel> object, const MapBuildParams& params, QString* error);
  void cancelBuild();  // the worker stops at its next view
  bool building() const { return buildJob_ != nullptr; }
  bool waitForBuild(int timeoutMs);  // runs the event loop until the build has ended; false on timeout
  // After buildEnded: the built map becomes the document (new, no file yet) with `current` as its
  // source, if `current` is the mesh it was built on. False, with `error` saying why not
  // (cancelled, failed, another object open now, or nothing built); the document is then as it was.
  bool adoptBuilt(MapSource current, QString* error);

 signals:
  void changed();               // another map, or its grasps changed (an edit, undo or redo)
  void modifiedChanged();       // modified() may have changed
  void autosaveFailed(const QString& why);
  void buildProgressed(double fraction);
  void buildEnded();

 private:
  void edited();
  void buildFinished();

  std::shared_ptr<AffordanceMap> map_;
  MapSource source_;
  QString path_;
  QUndoStack* undo_ = nullptr;
  QTimer* autosave_ = nullptr;
  bool differsFromFile_ = false;
  std::unique_ptr<WorkerJob<AffordanceMap>> buildJob_;  // reports through queued wake-ups, never polled
  std::optional<AffordanceMap> built_;                  // the last build's map until adopted
  QString buildError_;                                  // why the last build left none
};

}  // namespace semgrasp::app
