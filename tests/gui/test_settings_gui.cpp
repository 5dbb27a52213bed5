// What the main window remembers: recent files (File > Open recent, newest first, no repeats, at
// most eight), and its size, View toggles and grasp database from one session to the next.
#include <gtest/gtest.h>

#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QTest>

#include "app/gui/main_window.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

using test::barrett;

QAction* findAction(QWidget& w, const QString& text) {
  for (QAction* a : w.findChildren<QAction*>())
    if (a->text() == text) return a;
  return nullptr;
}

QMenu* recentMenu(QWidget& w) {
  for (QMenu* m : w.findChildren<QMenu*>())
    if (m->title() == "Open &recent") return m;
  return nullptr;
}

TEST(SettingsGui, RecentFilesNewestFirstAndOpenable) {
  SEMGRASP_NEED_GL_PLATFORM();
  QSettings().clear();  // this process's own settings (gui_main.cpp), maybe used by an earlier test
  app::MainWindow w(barrett());
  w.show();
  EXPECT_TRUE(w.recentFiles().isEmpty());
  ASSERT_NE(recentMenu(w), nullptr);
  EXPECT_FALSE(recentMenu(w)->isEnabled());
  w.noteRecent("mujoco_mug");
  w.noteRecent("ycb_025_mug");
  w.noteRecent("mujoco_mug");  // again: moves to the front, not listed twice
  EXPECT_EQ(w.recentFiles(), (QStringList{"mujoco_mug", "ycb_025_mug"}));
  for (int i = 0; i < 10; ++i) w.noteRecent(QString("object_%1").arg(i));
  EXPECT_EQ(w.recentFiles().size(), 8);
  EXPECT_EQ(w.recentFiles().front(), "object_9");
  w.noteRecent("ycb_025_mug");
  // The menu lists them; choosing one opens it.
  QMenu* menu = recentMenu(w);
  ASSERT_TRUE(menu->isEnabled());
  QAction* first = menu->actions().front();
  EXPECT_EQ(first->data().toString(), "ycb_025_mug");
  first->trigger();
  ASSERT_NE(w.session()->object(), nullptr);
  EXPECT_EQ(w.session()->object()->info.name, "ycb_025_mug");
  // A recent file that has gone says so and leaves the session as it was.
  EXPECT_FALSE(w.openMap("/nonexistent/gone.sgmap", true));
  EXPECT_TRUE(w.lastError().contains("gone.sgmap")) << w.lastError().toStdString();
  EXPECT_EQ(w.session()->object()->info.name, "ycb_025_mug");
}

TEST(SettingsGui, LayoutTogglesAndDatabaseComeBack) {
  SEMGRASP_NEED_GL_PLATFORM();
  QSettings().clear();
  const QString db = QString::fromStdString(test::tempDir("gui-settings") + "/mine.db");
  {
    app::MainWindow w(barrett());
    w.show();
    w.resize(1240, 900);  // above the window's minimum, within a 1280 x 1024 screen
    QTest::qWait(50);
    QAction* parts = findAction(w, "Part regions");
    ASSERT_NE(parts, nullptr);
    parts->setChecked(false);
    w.setDatabasePath(db);
    ASSERT_TRUE(w.close());  // closing saves the settings
  }
  app::MainWindow again(barrett());
  again.show();
  QTest::qWait(50);
  EXPECT_EQ(again.size(), QSize(1240, 900));
  ASSERT_NE(findAction(again, "Part regions"), nullptr);
  EXPECT_FALSE(findAction(again, "Part regions")->isChecked());
  EXPECT_EQ(again.planSession()->databasePath(), db);
}

}  // namespace
}  // namespace semgrasp
