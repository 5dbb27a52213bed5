#pragma once
// The semantic grasp database: browse stored grasps by object and label (best first, the
// execution-time query of the paper), preview one, export it for MoveIt. The panel reads the
// database file itself; a file that is not a SemGrasp database shows its error and nothing else.
#include <QWidget>
#include <vector>

#include "core/database/grasp_database.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace semgrasp::widgets {

class DatabasePanel : public QWidget {
  Q_OBJECT

 public:
  explicit DatabasePanel(QWidget* parent = nullptr);

  // Re-reads the file (it may not exist yet: then the panel is empty). False on a bad file.
  bool setDatabase(const QString& path);
  bool reload();
  QString errorText() const { return error_; }
  const std::vector<DbGrasp>& shown() const { return shown_; }  // the rows of the table, in order
  int selectedRow() const;
  void selectRow(int row);
  // Writes the selected grasp as moveit_msgs/Grasp-shaped JSON, atomically. False on failure.
  bool exportSelected(const QString& path);

  QComboBox* objectBox() const { return object_; }
  QComboBox* labelBox() const { return label_; }
  QTableWidget* table() const { return table_; }
  QPushButton* previewButton() const { return preview_; }
  QPushButton* exportButton() const { return export_; }

 signals:
  void previewRequested(const DbGrasp& grasp);

 private:
  void filter();  // the table from all_ and the two boxes

  QString path_, error_;
  std::vector<DbGrasp> all_, shown_;
  QComboBox* object_ = nullptr;
  QComboBox* label_ = nullptr;
  QTableWidget* table_ = nullptr;
  QPushButton* preview_ = nullptr;
  QPushButton* export_ = nullptr;
  QLabel* status_ = nullptr;
};

}  // namespace semgrasp::widgets
