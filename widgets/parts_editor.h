#pragma once
// The part regions of a person's own object, edited as a table: a name and an axis-aligned box
// (min and max corners in the canonical frame, shown in millimetres). The task constraints look
// parts up by name: "opening" for pour-water, "grip" for the phone, drill and handle tasks.
// Every accepted edit emits the whole list; a row that is not a box (min not below max, a
// repeated or empty name) is refused with a message and the list stays as it was.
#include <QWidget>
#include <vector>

#include "core/mesh/object_model.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace semgrasp::widgets {

class PartsEditor : public QWidget {
  Q_OBJECT

 public:
  explicit PartsEditor(QWidget* parent = nullptr);

  // Shows `parts`; read-only (bundled objects) disables editing. Never emits.
  void setParts(const std::vector<PartRegion>& parts, bool editable);
  const std::vector<PartRegion>& parts() const { return parts_; }
  QTableWidget* table() const { return table_; }
  QPushButton* addButton() const { return add_; }
  QPushButton* removeButton() const { return remove_; }
  QString message() const;
  void setNewPartBox(const Eigen::AlignedBox3d& box) { lastBounds_ = box; }  // where Add part puts one
  // A new part around `box` (e.g. the object's bounds), named `name`; emits.
  void addPart(const std::string& name, const Eigen::AlignedBox3d& box);
  void removePart(int row);  // emits

 signals:
  void partsChanged(const std::vector<semgrasp::PartRegion>& parts);

 private:
  void showParts();    // table from parts_, without signals
  void cellEdited(int row, int column);
  void updateButtons();

  std::vector<PartRegion> parts_;
  Eigen::AlignedBox3d lastBounds_{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.05, 0.05, 0.05)};
  bool editable_ = false;
  bool filling_ = false;
  QTableWidget* table_ = nullptr;
  QPushButton* add_ = nullptr;
  QPushButton* remove_ = nullptr;
  QLabel* message_ = nullptr;
};

}  // namespace semgrasp::widgets
