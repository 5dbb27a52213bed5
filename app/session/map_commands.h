#pragma once
// Undoable edits of a map's semantic grasps (for the app's QUndoStack): add, rename, delete.
// Each command remembers exactly what it changed, so undo restores the bag as it was.
#include <QUndoCommand>
#include <functional>
#include <memory>

#include "core/map/affordance_map.h"

namespace semgrasp::app {

using MapChanged = std::function<void()>;  // called after every redo and undo

class AddGraspCommand : public QUndoCommand {
 public:
  AddGraspCommand(std::shared_ptr<AffordanceMap> map, size_t entry, GraspRecord grasp, MapChanged changed);
  void redo() override;
  void undo() override;

 private:
  std::shared_ptr<AffordanceMap> map_;
  size_t entry_;
  GraspRecord grasp_;
  MapChanged changed_;
};

class DeleteGraspCommand : public QUndoCommand {
 public:
  DeleteGraspCommand(std::shared_ptr<AffordanceMap> map, size_t entry, size_t index, MapChanged changed);
  void redo() override;
  void undo() override;

 private:
  std::shared_ptr<AffordanceMap> map_;
  size_t entry_, index_;
  GraspRecord removed_;
  MapChanged changed_;
};

class RenameGraspCommand : public QUndoCommand {
 public:
  RenameGraspCommand(std::shared_ptr<AffordanceMap> map, size_t entry, size_t index, std::string label, MapChanged changed);
  void redo() override;
  void undo() override;

 private:
  std::shared_ptr<AffordanceMap> map_;
  size_t entry_, index_;
  GraspRecord before_, after_;
  MapChanged changed_;
};

}  // namespace semgrasp::app
