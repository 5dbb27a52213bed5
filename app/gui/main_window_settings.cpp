// What the main window remembers between sessions (QSettings: ~/.config/SemGrasp/SemGrasp.conf):
// its geometry and dock layout (panels collapsed or not), the recent files (File > Open recent), the grasp database, the
// folder file dialogs start in, the View menu's toggles, and the planning panel's target, yaw and
// task (a target opened by path comes back while its file does).
#include <QAction>
#include <QComboBox>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>
#include <QSignalBlocker>

#include "app/gui/main_window.h"
#include "widgets/planning_panel.h"

namespace semgrasp::app {

namespace {
constexpr int kMaxRecent = 8;
}

QStringList MainWindow::recentFiles() const { return QSettings().value("recent").toStringList(); }

void MainWindow::noteRecent(const QString& nameOrPath) {
  // Files by absolute path, so a recent entry opens from any working directory; bundled names as they are.
  const QString key = QFileInfo::exists(nameOrPath) ? QFileInfo(nameOrPath).absoluteFilePath() : nameOrPath;
  QStringList recent = recentFiles();
  recent.removeAll(key);
  recent.prepend(key);
  while (recent.size() > kMaxRecent) recent.removeLast();
  QSettings().setValue("recent", recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = recentFiles();
  for (int i = 0; i < recent.size(); ++i) {
    const QString f = recent[i];
    QAction* a = recentMenu_->addAction(QString("&%1 %2").arg(i + 1).arg(QFileInfo(f).fileName()));
    a->setToolTip(f);
    a->setData(f);
    connect(a, &QAction::triggered, this, [this, f] { openRecent(f); });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
  if (!recent.isEmpty()) {
    recentMenu_->addSeparator();
    recentMenu_->addAction("Clear the list", this, [this] {
      QSettings().remove("recent");
      rebuildRecentMenu();
    });
  }
}

bool MainWindow::openRecent(const QString& nameOrPath) {
  const bool ok = nameOrPath.endsWith(".sgmap") ? openMap(nameOrPath) : openObject(nameOrPath);
  if (ok) noteRecent(nameOrPath);
  return ok;
}

QString MainWindow::dialogDir() const { return QSettings().value("dialogs/dir").toString(); }

void MainWindow::noteDialogFile(const QString& file) { QSettings().setValue("dialogs/dir", QFileInfo(file).absolutePath()); }

void MainWindow::restoreSettings() {
  QSettings s;
  if (s.contains("window/geometry")) restoreGeometry(s.value("window/geometry").toByteArray());
  if (s.contains("window/state")) restoreState(s.value("window/state").toByteArray());
  hiddenPanels_ = s.value("view/hiddenPanels").toStringList();  // collapsed when the person quit: they come back on Panels
  {
    const QSignalBlocker keep(panelsAction_);  // the docks are as restoreState left them
    panelsAction_->setChecked(hiddenPanels_.isEmpty());
  }
  partsAction_->setChecked(s.value("view/parts", true).toBool());
  compareAction_->setChecked(s.value("view/compare", true).toBool());
  wristAction_->setChecked(s.value("view/wristHandles", true).toBool());
  const QString db = s.value("database/path").toString();
  if (!db.isEmpty()) setDatabasePath(db);
  restorePlanningSettings(s);
  rebuildRecentMenu();
}

void MainWindow::saveSettings() const {
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  s.setValue("view/hiddenPanels", hiddenPanels_);
  s.setValue("view/parts", partsAction_->isChecked());
  s.setValue("view/compare", compareAction_->isChecked());
  s.setValue("view/wristHandles", wristAction_->isChecked());
  s.setValue("database/path", plans_->databasePath());
  // A session that never offered a target or a task keeps the ones remembered before it.
  if (!planning_->target().isEmpty()) {
    s.setValue("planning/target", planning_->target());
    s.setValue("planning/targetName", planning_->targetBox()->currentText());
  }
  if (!planning_->task().isEmpty()) s.setValue("planning/task", planning_->task());
  s.setValue("planning/yaw", planning_->yawDeg());
}

void MainWindow::restorePlanningSettings(const QSettings& s) {
  // The yaw at once: the next target is shown and planned turned so, as the person left it.
  planning_->setYawDeg(s.value("planning/yaw", 0.0).toDouble());
  const QString target = s.value("planning/target").toString();
  planning_->preferChoices(target, s.value("planning/task").toString());
  // A target opened by path is offered again under its name, and opened when it is planned on;
  // one of the class's waits for the map that offers it.
  if (!target.isEmpty() && QFileInfo::exists(target)) planning_->addTarget(s.value("planning/targetName", target).toString(), target);
}

}  // namespace semgrasp::app
