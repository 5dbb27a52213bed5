#include "widgets/grasp_list_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include "widgets/row_table.h"

namespace semgrasp::widgets {

GraspListPanel::GraspListPanel(QWidget* parent) : QWidget(parent) {
  table_ = makeRowTable(this, "graspTable", {"entry", "lat, lon (°)", "label", "ε"});
  label_ = new QComboBox(this);
  label_->setObjectName("labelBox");
  label_->setEditable(true);
  label_->setInsertPolicy(QComboBox::NoInsert);
  add_ = new QPushButton("Save grasp as", this);
  add_->setObjectName("addGrasp");
  add_->setToolTip("Store the closed grasp with this label in the map entry of its approach direction");
  rename_ = new QPushButton("Rename", this);
  rename_->setObjectName("renameGrasp");
  delete_ = new QPushButton("Delete", this);
  delete_->setObjectName("deleteGrasp");
  auto* row = new QHBoxLayout;
  row->addWidget(add_);
  row->addWidget(label_, 1);
  auto* edit = new QHBoxLayout;
  edit->addWidget(rename_);
  edit->addWidget(delete_);
  edit->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(table_, 1);
  layout->addLayout(edit);
  connect(add_, &QPushButton::clicked, this, [this] { emit addRequested(label()); });
  connect(rename_, &QPushButton::clicked, this, [this] {
    if (selectedRow() >= 0) emit renameRequested(selectedRow(), label());
  });
  connect(delete_, &QPushButton::clicked, this, [this] {
    if (selectedRow() >= 0) emit deleteRequested(selectedRow());
  });
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    updateButtons();
    emit rowSelected(selectedRow());
  });
  connect(label_, &QComboBox::editTextChanged, this, [this] { updateButtons(); });
  updateButtons();
}

void GraspListPanel::setGrasps(const std::vector<GraspRow>& rows) {
  const int keep = selectedRow();
  rows_ = rows;
  const QSignalBlocker block(table_);
  table_->setRowCount(static_cast<int>(rows_.size()));
  for (int r = 0; r < static_cast<int>(rows_.size()); ++r) {
    const GraspRow& g = rows_[static_cast<size_t>(r)];
    table_->setItem(r, 0, new QTableWidgetItem(QString::number(g.entry)));
    table_->setItem(r, 1, new QTableWidgetItem(QString("%1, %2").arg(g.latDeg, 0, 'g', 4).arg(g.lonDeg, 0, 'g', 4)));
    table_->setItem(r, 2, new QTableWidgetItem(g.label));
    table_->setItem(r, 3, new QTableWidgetItem(figureText(g.epsilon, 4)));
  }
  table_->clearSelection();
  if (keep >= 0 && keep < table_->rowCount()) table_->selectRow(keep);
  updateButtons();
}

void GraspListPanel::setTasks(const QStringList& tasks) {
  const QString current = label();
  label_->clear();
  label_->addItems(tasks);
  label_->setEditText(current.isEmpty() && !tasks.isEmpty() ? tasks.front() : current);
}

int GraspListPanel::selectedRow() const {
  return selectedRowOf(table_);
}

void GraspListPanel::selectRow(int row) {
  if (row < 0 || row >= table_->rowCount()) {
    table_->clearSelection();
  } else {
    table_->selectRow(row);
  }
}

QString GraspListPanel::label() const { return label_->currentText().trimmed(); }

void GraspListPanel::updateButtons() {
  add_->setEnabled(!label().isEmpty());
  rename_->setEnabled(selectedRow() >= 0 && !label().isEmpty());
  delete_->setEnabled(selectedRow() >= 0);
}

}  // namespace semgrasp::widgets
