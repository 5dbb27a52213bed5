#include "widgets/planning_panel.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "widgets/row_table.h"
#include "widgets/yaw_box.h"

namespace semgrasp::widgets {

namespace {

enum Column { kRank, kEpsilon, kRobustness, kPlanned, kVolume, kDistance, kTask };
constexpr int kRankRole = Qt::UserRole + 1;  // on the rank cell: the row's rank - 1, whatever the sort
const char* const kRobustnessTip = "re-executions with the wrist moved by a seeded pose error that stayed stable and fitting";
const char* const kPlannedTip = "the planner's own robustness, judged by the parts it placed on the target: the figure it ranked on";

}  // namespace

PlanningPanel::PlanningPanel(QWidget* parent) : QWidget(parent) {
  target_ = new QComboBox(this);
  target_->setObjectName("planTarget");
  target_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);  // a long path must not widen the dock
  target_->setMinimumContentsLength(12);
  open_ = new QToolButton(this);
  open_->setObjectName("openTarget");
  open_->setText("Open target…");
  open_->setToolTip("Plan on your own object: a mesh file, an object.json, or (from the menu) an object folder");
  open_->setPopupMode(QToolButton::MenuButtonPopup);
  auto* menu = new QMenu(open_);
  QAction* openFile = menu->addAction("A mesh or object.json…");
  openFolder_ = menu->addAction("An object folder…");
  openFolder_->setObjectName("openTargetFolder");
  open_->setMenu(menu);
  yaw_ = makeYawBox(this, "planYaw", "How far the target stands turned about +z (its table turns with it), as plan --yaw: "
                                      "the grasps are planned and shown on it turned, and stored on it unturned");
  task_ = new QComboBox(this);
  task_->setObjectName("planTask");
  plan_ = new QPushButton("Plan", this);
  plan_->setObjectName("plan");
  search_ = new QPushButton("Search", this);
  search_->setObjectName("search");
  search_->setToolTip("The ceiling: sweep a grid of pre-grasps over the target and keep the stable ones that fit the task");
  cancel_ = new QPushButton("Cancel", this);
  cancel_->setObjectName("cancelPlan");
  accept_ = new QPushButton("Accept into database", this);
  accept_->setObjectName("acceptPlan");
  searchInstead_ = new QPushButton("No grasp: search the target instead", this);
  searchInstead_->setObjectName("searchInstead");
  searchInstead_->setToolTip(search_->toolTip());
  searchInstead_->hide();
  approach_ = new QPushButton("Step 2…", this);
  approach_->setObjectName("showApproach");
  approach_->setToolTip("The target as the hand's camera saw it and its feature, beside the map entry step 2 chose, with their χ²");
  frame_ = new QPushButton("Estimate from a depth image…", this);
  frame_->setObjectName("estimateFromFrame");
  frame_->setToolTip("Step 2 from a sensor's depth frame: the object cut out of it, its approach direction and heading, then a plan from it");
  progress_ = new QProgressBar(this);
  progress_->setObjectName("planProgress");
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  table_ = makeRowTable(this, "planResults", {"rank", "ε", "robustness", "planned", "volume", "eq. 1", "task"});
  // Short headers, so every column fits the dock's default width; the tooltips say them in full.
  table_->horizontalHeaderItem(kPlanned)->setToolTip(kPlannedTip);
  table_->horizontalHeaderItem(kDistance)->setToolTip("eq. 1 distance to the exemplar (tactile contacts and joints)");
  table_->horizontalHeader()->setSortIndicator(kRank, Qt::AscendingOrder);
  table_->setSortingEnabled(true);
  table_->setColumnHidden(kRobustness, true);  // until a result has it
  table_->setColumnHidden(kPlanned, true);     // until a result has both figures
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  auto* targetRow = new QHBoxLayout;
  targetRow->addWidget(target_, 1);
  targetRow->addWidget(open_);
  auto* form = new QFormLayout;
  form->addRow("target", targetRow);
  form->addRow("yaw", yaw_);
  form->addRow("task", task_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(plan_);
  buttons->addWidget(search_);
  buttons->addWidget(cancel_);
  buttons->addWidget(progress_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(frame_);
  layout->addWidget(table_, 1);
  layout->addWidget(summary_);
  layout->addWidget(searchInstead_);
  auto* resultButtons = new QHBoxLayout;
  resultButtons->addWidget(accept_, 1);
  resultButtons->addWidget(approach_);
  layout->addLayout(resultButtons);
  connect(open_, &QToolButton::clicked, this, [this] { emit openTargetRequested(false); });
  connect(openFile, &QAction::triggered, this, [this] { emit openTargetRequested(false); });
  connect(openFolder_, &QAction::triggered, this, [this] { emit openTargetRequested(true); });
  connect(yaw_, &QDoubleSpinBox::valueChanged, this, &PlanningPanel::yawChanged);
  connect(plan_, &QPushButton::clicked, this, [this] { emit planRequested(target(), task()); });
  connect(search_, &QPushButton::clicked, this, [this] { emit searchRequested(target(), task()); });
  connect(searchInstead_, &QPushButton::clicked, this, [this] { emit searchRequested(target(), task()); });
  connect(cancel_, &QPushButton::clicked, this, [this] { emit cancelRequested(); });
  connect(approach_, &QPushButton::clicked, this, [this] { emit approachRequested(); });
  connect(frame_, &QPushButton::clicked, this, [this] { emit frameRequested(); });
  connect(accept_, &QPushButton::clicked, this, [this] {
    if (selectedResult() >= 0) emit acceptRequested(selectedResult());
  });
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    updateButtons();
    if (selectedResult() >= 0) emit resultSelected(selectedResult());
  });
  updateButtons();
}

void PlanningPanel::setChoices(const QStringList& targets, const QStringList& tasks) {
  // A person's choice survives a refresh; before there is one, an earlier session's is taken.
  const QString keepTarget = target_->count() > 0 ? target() : preferredTarget_;
  const QString keepTask = task_->count() > 0 ? task() : preferredTask_;
  target_->clear();
  target_->addItems(targets);
  for (const auto& [display, key] : opened_) target_->addItem(display, key);
  const int keep = target_->findData(keepTarget) >= 0 ? target_->findData(keepTarget) : target_->findText(keepTarget);
  if (keep >= 0) target_->setCurrentIndex(keep);
  task_->clear();
  task_->addItems(tasks);
  if (tasks.contains(keepTask)) task_->setCurrentText(keepTask);
  updateButtons();
}

void PlanningPanel::addTarget(const QString& display, const QString& key) {
  int index = target_->findData(key);
  if (index < 0 && key == display) index = target_->findText(key);  // one of the class's, by name
  if (index < 0) {
    opened_.emplace_back(display, key);
    target_->addItem(display, key);
    target_->setItemData(target_->count() - 1, key, Qt::ToolTipRole);
    index = target_->count() - 1;
  }
  target_->setCurrentIndex(index);
  updateButtons();
}

void PlanningPanel::preferChoices(const QString& targetKey, const QString& task) {
  preferredTarget_ = targetKey;
  preferredTask_ = task;
}

QString PlanningPanel::target() const {
  const QString key = target_->currentData().toString();
  return key.isEmpty() ? target_->currentText() : key;
}

QString PlanningPanel::task() const { return task_->currentText(); }

double PlanningPanel::yawDeg() const { return yaw_->value(); }

void PlanningPanel::setYawDeg(double yawDeg) { yaw_->setValue(yawDeg); }

void PlanningPanel::setRunning(bool running) {
  running_ = running;
  progress_->setValue(0);  // a new run starts empty; an ended one (finished, cancelled, failed) leaves no full bar
  if (running) searchInstead_->hide();
  updateButtons();
}

void PlanningPanel::setProgress(double fraction) {
  if (running_) progress_->setValue(static_cast<int>(1000.0 * std::clamp(fraction, 0.0, 1.0)));
}

void PlanningPanel::setResults(const std::vector<PlanRow>& rows, const QString& summary) {
  const QSignalBlocker block(table_);
  table_->setSortingEnabled(false);  // filled in rank order, then sorted as the person chose
  table_->setRowCount(static_cast<int>(rows.size()));
  const double none = std::numeric_limits<double>::infinity();  // marks sort after every figure
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const PlanRow& p = rows[static_cast<size_t>(r)];
    QTableWidgetItem* rank = sortableItem(QString::number(r + 1), r);
    rank->setData(kRankRole, r);
    table_->setItem(r, kRank, rank);
    table_->setItem(r, kEpsilon, sortableItem(figureText(p.epsilon, 4), p.epsilon));
    // Robustness: the share of re-executions under pose error that held and fit.
    QTableWidgetItem* robust = sortableItem(measuredText(p.robustness, 2), p.robustness);
    robust->setToolTip(QString(kRobustnessTip) + (p.plannedRobustness >= 0.0 ? ", judged by the target's own parts" : ""));
    table_->setItem(r, kRobustness, robust);
    // The planner ranked on its own figure (the parts it placed): without it a rank could look
    // out of order beside the robustness judged by the target's parts.
    QTableWidgetItem* planned = sortableItem(measuredText(p.plannedRobustness, 2), p.plannedRobustness);
    planned->setToolTip(kPlannedTip);
    table_->setItem(r, kPlanned, planned);
    table_->setItem(r, kVolume, sortableItem(QString::number(p.volume, 'g', 4), p.volume));
    const bool finite = p.hasDistance && std::isfinite(p.distance);
    QTableWidgetItem* distance = sortableItem(!p.hasDistance ? QString("—") : finite ? QString::number(p.distance, 'f', 4) : QString("∞"),
                                              finite ? p.distance : none);
    if (!p.hasDistance) distance->setToolTip("a search's grasp has no exemplar to be compared with");
    table_->setItem(r, kDistance, distance);
    QTableWidgetItem* task = !p.checkable ? sortableItem("not checkable", 0.5)
                                          : sortableItem(p.constraintOk ? "holds" : "FAILS", p.constraintOk ? 1.0 : 0.0);
    task->setToolTip(p.constraint);
    table_->setItem(r, kTask, task);
  }
  table_->setSortingEnabled(true);
  table_->setColumnHidden(kRobustness, std::none_of(rows.begin(), rows.end(), [](const PlanRow& p) { return p.robustness >= 0.0; }));
  table_->setColumnHidden(kPlanned, std::none_of(rows.begin(), rows.end(), [](const PlanRow& p) { return p.plannedRobustness >= 0.0; }));
  table_->clearSelection();
  summary_->setText(summary);
  searchInstead_->hide();
  updateButtons();
}

void PlanningPanel::offerSearch(bool offer) {
  searchInstead_->setVisible(offer);
  searchInstead_->setEnabled(offer && search_->isEnabled());
}

void PlanningPanel::setApproachAvailable(bool available) {
  approachAvailable_ = available;
  updateButtons();
}

int PlanningPanel::selectedResult() const {
  const int row = selectedRowOf(table_);
  return row < 0 || !table_->item(row, kRank) ? -1 : table_->item(row, kRank)->data(kRankRole).toInt();
}

void PlanningPanel::selectResult(int rank) {
  for (int row = 0; row < table_->rowCount(); ++row)
    if (table_->item(row, kRank) && table_->item(row, kRank)->data(kRankRole).toInt() == rank) table_->selectRow(row);
}

void PlanningPanel::updateButtons() {
  plan_->setEnabled(!running_ && target_->count() > 0 && task_->count() > 0);
  search_->setEnabled(plan_->isEnabled());
  cancel_->setEnabled(running_);
  accept_->setEnabled(!running_ && selectedResult() >= 0);
  open_->setEnabled(!running_);
  yaw_->setEnabled(!running_);  // the running job's target stays as it was turned
  approach_->setEnabled(!running_ && approachAvailable_);
}

}  // namespace semgrasp::widgets
