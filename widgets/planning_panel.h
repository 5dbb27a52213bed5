#pragma once
// Planning on a target: pick the target and the task, run (Plan) or sweep the ceiling (Search),
// watch the progress, cancel; the ranked
// results (rank, epsilon, robustness, volume, eq. 1 distance, whether the task constraint holds)
// appear in a table.
// The panel only shows and asks; its owner runs the planner off the GUI thread.
#include <QStringList>
#include <QWidget>
#include <vector>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace semgrasp::widgets {

struct PlanRow {
  double epsilon = 0.0, volume = 0.0, distance = 0.0;
  double robustness = -1.0;  // -1: not measured
  bool constraintOk = false;
  QString constraint;
};

class PlanningPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlanningPanel(QWidget* parent = nullptr);

  void setChoices(const QStringList& targets, const QStringList& tasks);
  QString target() const;
  QString task() const;
  void setRunning(bool running);  // Plan disabled and Cancel enabled while running
  bool running() const { return running_; }
  void setProgress(double fraction);  // 0..1
  void setResults(const std::vector<PlanRow>& rows, const QString& summary);
  int selectedResult() const;  // -1 when none
  void selectResult(int row);

  QComboBox* targetBox() const { return target_; }
  QComboBox* taskBox() const { return task_; }
  QPushButton* planButton() const { return plan_; }
  QPushButton* searchButton() const { return search_; }
  QPushButton* cancelButton() const { return cancel_; }
  QPushButton* acceptButton() const { return accept_; }
  QProgressBar* progressBar() const { return progress_; }
  QTableWidget* results() const { return table_; }
  QLabel* summary() const { return summary_; }

 signals:
  void planRequested(const QString& target, const QString& task);
  void searchRequested(const QString& target, const QString& task);
  void cancelRequested();
  void resultSelected(int row);
  void acceptRequested(int row);

 private:
  void updateButtons();

  bool running_ = false;
  QComboBox* target_ = nullptr;
  QComboBox* task_ = nullptr;
  QPushButton* plan_ = nullptr;
  QPushButton* search_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* accept_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* summary_ = nullptr;
};

}  // namespace semgrasp::widgets
