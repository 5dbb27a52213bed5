#pragma once
// Planning on a target: pick the target (one of the class's, or "Open target…": a mesh, an
// object.json or an object folder), how far it is turned about +z (the yaw, as plan --yaw) and
// the task, run (Plan) or sweep the ceiling (Search), watch
// the progress, cancel. The ranked results (rank, epsilon, robustness when measured, volume,
// eq. 1 distance, whether the task constraint holds) appear in a table whose columns sort; a plan
// that found nothing offers Search; a plan's step 2 (the target's live feature beside the chosen
// map entry's) opens from "Step 2…"; "Estimate from a depth image…" takes step 2 from a sensor's
// frame instead. The panel only shows and asks; its owner runs the planner
// off the GUI thread.
#include <QStringList>
#include <QWidget>
#include <utility>
#include <vector>

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QToolButton;

namespace semgrasp::widgets {

struct PlanRow {
  double epsilon = 0.0, volume = 0.0, distance = 0.0;
  bool hasDistance = true;   // false for a search's grasp: it has no exemplar ("—")
  double robustness = -1.0;  // -1: not measured
  // The planner's own figure, by the parts it placed, which the rank followed; -1 when the
  // robustness above is already it (no target parts to judge by).
  double plannedRobustness = -1.0;
  bool constraintOk = false;
  bool checkable = true;     // false on a target without the task's parts: neither holds nor fails
  QString constraint;
};

class PlanningPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlanningPanel(QWidget* parent = nullptr);

  // The class's targets by name; targets opened by path (addTarget) stay offered after them.
  void setChoices(const QStringList& targets, const QStringList& tasks);
  // Offers `display` for `key` (the name or path its owner opens it by) and selects it.
  void addTarget(const QString& display, const QString& key);
  // What an earlier session had chosen (a target's key, a task): setChoices selects each when it
  // offers it and nothing is chosen yet.
  void preferChoices(const QString& targetKey, const QString& task);
  QString target() const;  // the selected target's key
  QString task() const;
  double yawDeg() const;  // the target's turn about +z, degrees (0 by default)
  void setYawDeg(double yawDeg);
  void setRunning(bool running);  // Plan disabled and Cancel enabled while running; the bar empties either way
  bool running() const { return running_; }
  void setProgress(double fraction);  // 0..1
  // Rows in rank order (row i is rank i + 1); the table keeps the person's sort column. The
  // robustness column shows only when some row has it. Hides the offer of Search.
  void setResults(const std::vector<PlanRow>& rows, const QString& summary);
  void offerSearch(bool offer);  // "Search instead", after a plan that found nothing
  void setApproachAvailable(bool available);  // "Step 2…": the last plan has an estimate to show
  int selectedResult() const;  // the selected row's rank - 1, whatever the sort; -1 when none
  void selectResult(int rank);

  QComboBox* targetBox() const { return target_; }
  QComboBox* taskBox() const { return task_; }
  QDoubleSpinBox* yawBox() const { return yaw_; }
  QPushButton* planButton() const { return plan_; }
  QPushButton* searchButton() const { return search_; }
  QPushButton* cancelButton() const { return cancel_; }
  QPushButton* acceptButton() const { return accept_; }
  QToolButton* openTargetButton() const { return open_; }  // a click opens a file; its menu has a folder too
  QAction* openTargetFolderAction() const { return openFolder_; }
  QPushButton* searchInsteadButton() const { return searchInstead_; }
  QPushButton* approachButton() const { return approach_; }
  QPushButton* frameButton() const { return frame_; }  // "Estimate from a depth image…"
  QProgressBar* progressBar() const { return progress_; }
  QTableWidget* results() const { return table_; }
  QLabel* summary() const { return summary_; }

 signals:
  void planRequested(const QString& target, const QString& task);
  void searchRequested(const QString& target, const QString& task);
  void cancelRequested();
  void resultSelected(int row);
  void acceptRequested(int row);
  void openTargetRequested(bool folder);
  void yawChanged(double yawDeg);
  void approachRequested();
  void frameRequested();  // "Estimate from a depth image…"

 private:
  void updateButtons();

  bool running_ = false;
  bool approachAvailable_ = false;
  QString preferredTarget_, preferredTask_;  // an earlier session's, until the first choices are offered
  std::vector<std::pair<QString, QString>> opened_;  // targets opened by path: display, key
  QComboBox* target_ = nullptr;
  QComboBox* task_ = nullptr;
  QDoubleSpinBox* yaw_ = nullptr;
  QPushButton* plan_ = nullptr;
  QPushButton* search_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* accept_ = nullptr;
  QPushButton* searchInstead_ = nullptr;
  QPushButton* approach_ = nullptr;
  QPushButton* frame_ = nullptr;
  QToolButton* open_ = nullptr;
  QAction* openFolder_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* summary_ = nullptr;
};

}  // namespace semgrasp::widgets
