#include "widgets/parts_editor.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "widgets/row_table.h"

namespace semgrasp::widgets {

namespace {
constexpr double kMm = 1000.0;  // the table shows millimetres; parts are metres
}

PartsEditor::PartsEditor(QWidget* parent) : QWidget(parent) {
  table_ = makeRowTable(this, "partsTable", {"part", "min x", "min y", "min z", "max x", "max y", "max z"});
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed | QAbstractItemView::AnyKeyPressed);
  table_->setToolTip("Boxes in the object's canonical frame, mm. The task constraints use \"opening\" (mug pour-water) and "
                     "\"grip\" (phone, drill and handle tasks).");
  add_ = new QPushButton("Add part", this);
  add_->setObjectName("addPart");
  remove_ = new QPushButton("Remove", this);
  remove_->setObjectName("removePart");
  message_ = new QLabel(this);
  message_->setObjectName("partsMessage");
  message_->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(add_);
  buttons->addWidget(remove_);
  buttons->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(new QLabel("Part regions", this));
  layout->addWidget(table_, 1);
  layout->addLayout(buttons);
  layout->addWidget(message_);
  connect(table_, &QTableWidget::cellChanged, this, &PartsEditor::cellEdited);
  connect(table_, &QTableWidget::itemSelectionChanged, this, &PartsEditor::updateButtons);
  connect(add_, &QPushButton::clicked, this, [this] { addPart("part" + std::to_string(parts_.size() + 1), lastBounds_); });
  connect(remove_, &QPushButton::clicked, this, [this] { removePart(selectedRowOf(table_)); });
  updateButtons();
}

void PartsEditor::setParts(const std::vector<PartRegion>& parts, bool editable) {
  parts_ = parts;
  editable_ = editable;
  message_->clear();
  showParts();
}

QString PartsEditor::message() const { return message_->text(); }

void PartsEditor::addPart(const std::string& name, const Eigen::AlignedBox3d& box) {
  if (!editable_) return;
  parts_.push_back({name, box});
  showParts();
  emit partsChanged(parts_);
}

void PartsEditor::removePart(int row) {
  if (!editable_ || row < 0 || row >= static_cast<int>(parts_.size())) return;
  parts_.erase(parts_.begin() + row);
  showParts();
  emit partsChanged(parts_);
}

void PartsEditor::showParts() {
  filling_ = true;
  table_->setRowCount(static_cast<int>(parts_.size()));
  for (int r = 0; r < static_cast<int>(parts_.size()); ++r) {
    const PartRegion& p = parts_[static_cast<size_t>(r)];
    const double values[6] = {p.box.min().x(), p.box.min().y(), p.box.min().z(), p.box.max().x(), p.box.max().y(), p.box.max().z()};
    auto* name = new QTableWidgetItem(QString::fromStdString(p.name));
    table_->setItem(r, 0, name);
    for (int c = 0; c < 6; ++c) table_->setItem(r, c + 1, new QTableWidgetItem(QString::number(values[c] * kMm, 'f', 1)));
    for (int c = 0; c < 7; ++c) {
      QTableWidgetItem* item = table_->item(r, c);
      item->setFlags(editable_ ? item->flags() | Qt::ItemIsEditable : item->flags() & ~Qt::ItemIsEditable);
    }
  }
  filling_ = false;
  updateButtons();
}

void PartsEditor::cellEdited(int row, int column) {
  if (filling_ || row < 0 || row >= static_cast<int>(parts_.size())) return;
  PartRegion edited = parts_[static_cast<size_t>(row)];
  const QString text = table_->item(row, column)->text().trimmed();
  QString problem;
  if (column == 0) {
    edited.name = text.toStdString();
    if (edited.name.empty()) problem = "a part needs a name";
    for (size_t k = 0; k < parts_.size(); ++k)
      if (static_cast<int>(k) != row && parts_[k].name == edited.name) problem = "there is already a part named " + text;
  } else {
    bool ok = false;
    const double mm = text.toDouble(&ok);
    if (!ok || !std::isfinite(mm)) problem = "\"" + text + "\" is not a number of millimetres";
    else (column <= 3 ? edited.box.min() : edited.box.max())[(column - 1) % 3] = mm / kMm;
    if (problem.isEmpty() && !(edited.box.min().array() < edited.box.max().array()).all())
      problem = "each min must be below its max";
  }
  if (!problem.isEmpty()) {
    message_->setText(QString("%1: %2; not changed").arg(QString::fromStdString(parts_[static_cast<size_t>(row)].name), problem));
    showParts();  // back to what it was
    return;
  }
  message_->clear();
  parts_[static_cast<size_t>(row)] = edited;
  showParts();
  emit partsChanged(parts_);
}

void PartsEditor::updateButtons() {
  add_->setEnabled(editable_);
  remove_->setEnabled(editable_ && selectedRowOf(table_) >= 0);
}

}  // namespace semgrasp::widgets
