#pragma once
// The semantic grasps of a map as a table (entry, direction, label, epsilon), with a label box
// (the class's tasks offered, any label allowed) and the actions a person takes on them. The
// panel only shows and asks; the owner changes the map (with undo) and calls setGrasps again.
#include <QStringList>
#include <QWidget>
#include <vector>

class QComboBox;
class QPushButton;
class QTableWidget;

namespace semgrasp::widgets {

struct GraspRow {
  long entry = 0;
  int index = 0;  // in the entry's bag
  double latDeg = 0.0, lonDeg = 0.0;
  QString label;
  double epsilon = 0.0;
};

class GraspListPanel : public QWidget {
  Q_OBJECT

 public:
  explicit GraspListPanel(QWidget* parent = nullptr);

  void setGrasps(const std::vector<GraspRow>& rows);  // keeps the selection on the same row if it exists
  void setTasks(const QStringList& tasks);            // label suggestions, the first one shown
  const std::vector<GraspRow>& grasps() const { return rows_; }
  int selectedRow() const;  // -1 when none
  void selectRow(int row);
  QString label() const;    // the label box's text, trimmed

  QTableWidget* table() const { return table_; }
  QComboBox* labelBox() const { return label_; }
  QPushButton* addButton() const { return add_; }
  QPushButton* renameButton() const { return rename_; }
  QPushButton* deleteButton() const { return delete_; }

 signals:
  void addRequested(const QString& label);
  void renameRequested(int row, const QString& label);
  void deleteRequested(int row);
  void rowSelected(int row);

 private:
  void updateButtons();

  std::vector<GraspRow> rows_;
  QTableWidget* table_ = nullptr;
  QComboBox* label_ = nullptr;
  QPushButton* add_ = nullptr;
  QPushButton* rename_ = nullptr;
  QPushButton* delete_ = nullptr;
};

}  // namespace semgrasp::widgets
