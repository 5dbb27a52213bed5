#include "widgets/planning_panel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include "widgets/row_table.h"

namespace semgrasp::widgets {

PlanningPanel::PlanningPanel(QWidget* parent) : QWidget(parent) {
  target_ = new QComboBox(this);
  target_->setObjectName("planTarget");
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
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setTextVisible(false);
  table_ = makeRowTable(this, "planResults", {"rank", "ε", "robustness", "volume", "eq. 1 distance", "task"});
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  auto* form = new QFormLayout;
  form->addRow("target", target_);
  form->addRow("task", task_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(plan_);
  buttons->addWidget(search_);
  buttons->addWidget(cancel_);
  buttons->addWidget(progress_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(table_, 1);
  layout->addWidget(summary_);
  layout->addWidget(accept_);
  connect(plan_, &QPushButton::clicked, this, [this] { emit planRequested(target(), task()); });
  connect(search_, &QPushButton::clicked, this, [this] { emit searchRequested(target(), task()); });
  connect(cancel_, &QPushButton::clicked, this, [this] { emit cancelRequested(); });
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
  const QString keepTarget = target(), keepTask = task();  // a person's choice survives a refresh
  target_->clear();
  target_->addItems(targets);
  if (targets.contains(keepTarget)) target_->setCurrentText(keepTarget);
  task_->clear();
  task_->addItems(tasks);
  if (tasks.contains(keepTask)) task_->setCurrentText(keepTask);
  updateButtons();
}

QString PlanningPanel::target() const { return target_->currentText(); }
QString PlanningPanel::task() const { return task_->currentText(); }

void PlanningPanel::setRunning(bool running) {
  running_ = running;
  if (running) progress_->setValue(0);
  updateButtons();
}

void PlanningPanel::setProgress(double fraction) { progress_->setValue(static_cast<int>(1000.0 * std::clamp(fraction, 0.0, 1.0))); }

void PlanningPanel::setResults(const std::vector<PlanRow>& rows, const QString& summary) {
  const QSignalBlocker block(table_);
  table_->setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const PlanRow& p = rows[static_cast<size_t>(r)];
    table_->setItem(r, 0, new QTableWidgetItem(QString::number(r + 1)));
    table_->setItem(r, 1, new QTableWidgetItem(QString::number(p.epsilon, 'f', 4)));
    // Robustness: the share of re-executions under pose error that held and fit ("–": not measured).
    auto* robust = new QTableWidgetItem(p.robustness >= 0.0 ? QString::number(p.robustness, 'f', 2) : QString("–"));
    robust->setToolTip("re-executions with the wrist moved by a seeded pose error that stayed stable and fitting");
    table_->setItem(r, 2, robust);
    table_->setItem(r, 3, new QTableWidgetItem(QString::number(p.volume, 'g', 4)));
    table_->setItem(r, 4, new QTableWidgetItem(std::isfinite(p.distance) ? QString::number(p.distance, 'f', 4) : QString("∞")));
    auto* task = new QTableWidgetItem(p.constraintOk ? "holds" : "FAILS");
    task->setToolTip(p.constraint);
    table_->setItem(r, 5, task);
  }
  table_->clearSelection();
  summary_->setText(summary);
  updateButtons();
}

int PlanningPanel::selectedResult() const {
  return selectedRowOf(table_);
}

void PlanningPanel::selectResult(int row) {
  if (row >= 0 && row < table_->rowCount()) table_->selectRow(row);
}

void PlanningPanel::updateButtons() {
  plan_->setEnabled(!running_ && target_->count() > 0 && task_->count() > 0);
  search_->setEnabled(plan_->isEnabled());
  cancel_->setEnabled(running_);
  accept_->setEnabled(!running_ && selectedResult() >= 0);
}

}  // namespace semgrasp::widgets
