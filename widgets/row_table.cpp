#include "widgets/row_table.h"

#include <QHeaderView>
#include <QTableWidget>

#include "core/common/figures.h"

namespace semgrasp::widgets {

QTableWidget* makeRowTable(QWidget* parent, const QString& objectName, const QStringList& headers) {
  auto* table = new QTableWidget(0, static_cast<int>(headers.size()), parent);
  table->setObjectName(objectName);
  table->setHorizontalHeaderLabels(headers);
  // Columns as wide as their contents, so a narrow dock shows every column before it scrolls.
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table->horizontalHeader()->setStretchLastSection(true);
  table->verticalHeader()->setVisible(false);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  table->setSelectionMode(QAbstractItemView::SingleSelection);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  return table;
}

namespace {

class SortableItem : public QTableWidgetItem {
 public:
  SortableItem(const QString& text, double key) : QTableWidgetItem(text) { setData(Qt::UserRole, key); }
  bool operator<(const QTableWidgetItem& other) const override {
    return data(Qt::UserRole).toDouble() < other.data(Qt::UserRole).toDouble();
  }
};

}  // namespace

QTableWidgetItem* sortableItem(const QString& text, double key) { return new SortableItem(text, key); }

int selectedRowOf(const QTableWidget* table) {
  const auto rows = table->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.front().row();
}

QString figureText(double value, int decimals) { return QString::fromStdString(fixedFigure(value, decimals)); }

QString measuredText(double value, int decimals) { return QString::fromStdString(measuredFigure(value, decimals, "–")); }

}  // namespace semgrasp::widgets
