#include "app/session/map_commands.h"

namespace semgrasp::app {

AddGraspCommand::AddGraspCommand(std::shared_ptr<AffordanceMap> map, size_t entry, GraspRecord grasp, MapChanged changed)
    : map_(std::move(map)), entry_(entry), grasp_(std::move(grasp)), changed_(std::move(changed)) {
  setText(QString("add grasp '%1' at entry %2").arg(QString::fromStdString(grasp_.label)).arg(entry_));
}

void AddGraspCommand::redo() {
  map_->entries[entry_].grasps.push_back(grasp_);
  changed_();
}

void AddGraspCommand::undo() {
  map_->entries[entry_].grasps.pop_back();
  changed_();
}

DeleteGraspCommand::DeleteGraspCommand(std::shared_ptr<AffordanceMap> map, size_t entry, size_t index, MapChanged changed)
    : map_(std::move(map)), entry_(entry), index_(index), changed_(std::move(changed)) {
  removed_ = map_->entries[entry_].grasps[index_];
  setText(QString("delete grasp '%1' at entry %2").arg(QString::fromStdString(removed_.label)).arg(entry_));
}

void DeleteGraspCommand::redo() {
  removeGrasp(*map_, static_cast<long>(entry_), static_cast<long>(index_));
  changed_();
}

void DeleteGraspCommand::undo() {
  auto& bag = map_->entries[entry_].grasps;
  bag.insert(bag.begin() + static_cast<std::ptrdiff_t>(index_), removed_);
  changed_();
}

RenameGraspCommand::RenameGraspCommand(std::shared_ptr<AffordanceMap> map, size_t entry, size_t index, std::string label,
                                       MapChanged changed)
    : map_(std::move(map)), entry_(entry), index_(index), changed_(std::move(changed)) {
  before_ = map_->entries[entry_].grasps[index_];
  after_ = before_;
  after_.label = label;
  setText(QString("rename grasp '%1' to '%2'").arg(QString::fromStdString(before_.label), QString::fromStdString(label)));
}

void RenameGraspCommand::redo() {
  map_->entries[entry_].grasps[index_] = after_;
  changed_();
}

void RenameGraspCommand::undo() {
  map_->entries[entry_].grasps[index_] = before_;
  changed_();
}

}  // namespace semgrasp::app
