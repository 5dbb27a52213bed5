#pragma once
// The read-only, one-row-at-a-time tables of the panels (grasps, plan results, database rows).
#include <QStringList>

class QTableWidget;
class QWidget;

namespace semgrasp::widgets {

QTableWidget* makeRowTable(QWidget* parent, const QString& objectName, const QStringList& headers);

// The selected row, or -1.
int selectedRowOf(const QTableWidget* table);

}  // namespace semgrasp::widgets
