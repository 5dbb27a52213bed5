#pragma once
// The read-only, one-row-at-a-time tables of the panels (grasps, plan results, database rows).
#include <QStringList>

class QTableWidget;
class QTableWidgetItem;
class QWidget;

namespace semgrasp::widgets {

QTableWidget* makeRowTable(QWidget* parent, const QString& objectName, const QStringList& headers);

// A cell that sorts by `key`, not by its text (numbers, and marks such as "—" placed by their key).
QTableWidgetItem* sortableItem(const QString& text, double key);

// A figure as the CLI prints it (core/common/figures.h); measuredText gives "–" when it was not
// measured (negative).
QString figureText(double value, int decimals);
QString measuredText(double value, int decimals);

// The selected row, or -1.
int selectedRowOf(const QTableWidget* table);

}  // namespace semgrasp::widgets
