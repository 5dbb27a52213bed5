#include "widgets/database_panel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <set>

#include "core/common/atomic_file.h"
#include "widgets/row_table.h"

namespace semgrasp::widgets {

namespace {
const char* kAny = "(any)";
}

DatabasePanel::DatabasePanel(QWidget* parent) : QWidget(parent) {
  object_ = new QComboBox(this);
  object_->setObjectName("dbObject");
  label_ = new QComboBox(this);
  label_->setObjectName("dbLabel");
  table_ = makeRowTable(this, "dbGrasps", {"id", "object", "label", "rank", "ε", "eq. 1 distance", "robustness"});
  preview_ = new QPushButton("Preview", this);
  preview_->setObjectName("dbPreview");
  export_ = new QPushButton("Export JSON…", this);
  export_->setObjectName("dbExport");
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  auto* form = new QFormLayout;
  form->addRow("object", object_);
  form->addRow("label", label_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(preview_);
  buttons->addWidget(export_);
  buttons->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(table_, 1);
  layout->addLayout(buttons);
  layout->addWidget(status_);
  connect(object_, &QComboBox::currentTextChanged, this, [this] { filter(); });
  connect(label_, &QComboBox::currentTextChanged, this, [this] { filter(); });
  connect(preview_, &QPushButton::clicked, this, [this] {
    if (selectedRow() >= 0) emit previewRequested(shown_[static_cast<size_t>(selectedRow())]);
  });
  connect(export_, &QPushButton::clicked, this, [this] {
    if (selectedRow() < 0) return;
    const QString file = QFileDialog::getSaveFileName(this, "Export grasp", "grasp.json", "JSON (*.json)");
    if (!file.isEmpty() && !exportSelected(file)) status_->setText(error_);
  });
}

bool DatabasePanel::setDatabase(const QString& path) {
  path_ = path;
  return reload();
}

bool DatabasePanel::reload() {
  all_.clear();
  error_.clear();
  bool ok = true;
  if (!path_.isEmpty() && QFileInfo::exists(path_)) {
    try {
      const GraspDatabase db(path_.toStdString(), DbAccess::ReadOnly);
      all_ = db.all();
    } catch (const std::exception& e) {
      error_ = QString::fromStdString(e.what());
      ok = false;
    }
  }
  std::set<std::string> objects, labels;
  for (const DbGrasp& g : all_) {
    objects.insert(g.object);
    labels.insert(g.label);
  }
  for (auto [box, names] : {std::pair{object_, &objects}, std::pair{label_, &labels}}) {
    const QString keep = box->currentText();
    const QSignalBlocker block(box);
    box->clear();
    box->addItem(kAny);
    for (const auto& n : *names) box->addItem(QString::fromStdString(n));
    if (box->findText(keep) >= 0) box->setCurrentText(keep);
  }
  filter();
  status_->setText(ok ? QString("%1 grasps in %2").arg(all_.size()).arg(path_) : error_);
  return ok;
}

void DatabasePanel::filter() {
  shown_.clear();
  const QString o = object_->currentText(), l = label_->currentText();
  for (const DbGrasp& g : all_)
    if ((o == kAny || o.toStdString() == g.object) && (l == kAny || l.toStdString() == g.label)) shown_.push_back(g);
  // Best first within each (object, label): the order `db show` and a robot's query use.
  std::stable_sort(shown_.begin(), shown_.end(), [](const DbGrasp& a, const DbGrasp& b) {
    if (a.object != b.object) return a.object < b.object;
    if (a.label != b.label) return a.label < b.label;
    return a.epsilon > b.epsilon;
  });
  table_->setRowCount(static_cast<int>(shown_.size()));
  for (int r = 0; r < static_cast<int>(shown_.size()); ++r) {
    const DbGrasp& g = shown_[static_cast<size_t>(r)];
    table_->setItem(r, 0, new QTableWidgetItem(QString::number(g.id)));
    table_->setItem(r, 1, new QTableWidgetItem(QString::fromStdString(g.object)));
    table_->setItem(r, 2, new QTableWidgetItem(QString::fromStdString(g.label)));
    table_->setItem(r, 3, new QTableWidgetItem(QString::number(g.rank)));
    table_->setItem(r, 4, new QTableWidgetItem(figureText(g.epsilon, 4)));
    table_->setItem(r, 5, new QTableWidgetItem(QString::number(g.distance, 'f', 4)));
    table_->setItem(r, 6, new QTableWidgetItem(measuredText(g.robustness, 2)));
  }
}

int DatabasePanel::selectedRow() const {
  return selectedRowOf(table_);
}

void DatabasePanel::selectRow(int row) {
  if (row >= 0 && row < table_->rowCount()) table_->selectRow(row);
}

bool DatabasePanel::exportSelected(const QString& path) {
  if (selectedRow() < 0) {
    error_ = "select a grasp to export";
    return false;
  }
  try {
    writeFileAtomically(path.toStdString(), exportMoveItGrasp(shown_[static_cast<size_t>(selectedRow())]));
  } catch (const std::exception& e) {
    error_ = QString::fromStdString(e.what());
    return false;
  }
  status_->setText("exported to " + path);
  return true;
}

}  // namespace semgrasp::widgets
