// What a person uses, driven as a person would: the Edit menu's Undo and Redo, Ctrl+Z and Ctrl+S
// on the focused window, and closing the window with unsaved changes (Cancel keeps it open,
// Discard closes without writing, Save writes the map and closes).
#include <gtest/gtest.h>

#include <QApplication>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <filesystem>

#include "app/gui/main_window.h"
#include "core/common/atomic_file.h"
#include "core/map/map_io.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/grasp_list_panel.h"

namespace semgrasp {
namespace {

size_t graspsIn(const std::string& path) {
  size_t n = 0;
  for (const auto& e : loadMap(path).entries) n += e.grasps.size();
  return n;
}

QAction* menuAction(app::MainWindow& w, const QString& menu, const QString& text) {
  for (QAction* m : w.menuBar()->actions()) {
    if (m->text().remove('&') != menu || m->menu() == nullptr) continue;
    for (QAction* a : m->menu()->actions())
      if (a->text().remove('&').startsWith(text)) return a;
  }
  return nullptr;
}

// Answers the next modal question with the button of `role`, once it is shown.
void answerNextQuestion(QMessageBox::StandardButton button) {
  QTimer::singleShot(0, [button] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (box == nullptr) {
      answerNextQuestion(button);  // not shown yet: look again on the next turn
      return;
    }
    box->button(button)->click();
  });
}

// A window on a fresh copy of a map with one saved exemplar, then one more grasp authored
// through the grasp list's button: one unsaved change.
struct Edited {
  std::unique_ptr<app::MainWindow> w = std::make_unique<app::MainWindow>(test::barrett());
  std::string path;
  explicit Edited(const std::string& name) {
    w->show();
    path = test::mugMapWithExemplar(*w, name);
    QTest::mouseClick(w->graspList()->addButton(), Qt::LeftButton);  // the closed grasp, once more
  }
};

}  // namespace

TEST(KeysAndMenus, EditMenuUndoesAndRedoes) {
  SEMGRASP_NEED_GL_PLATFORM();
  Edited e("menu");
  ASSERT_EQ(e.w->graspList()->table()->rowCount(), 2);
  QAction* undo = menuAction(*e.w, "Edit", "Undo");
  QAction* redo = menuAction(*e.w, "Edit", "Redo");
  ASSERT_NE(undo, nullptr);
  ASSERT_NE(redo, nullptr);
  EXPECT_EQ(undo->shortcut(), QKeySequence(QKeySequence::Undo));
  undo->trigger();
  EXPECT_EQ(e.w->graspList()->table()->rowCount(), 1);
  redo->trigger();
  EXPECT_EQ(e.w->graspList()->table()->rowCount(), 2);
  QAction* save = menuAction(*e.w, "File", "Save map");
  ASSERT_NE(save, nullptr);
  EXPECT_EQ(save->shortcut(), QKeySequence(QKeySequence::Save));
  save->trigger();
  EXPECT_FALSE(e.w->document()->modified());
  EXPECT_EQ(graspsIn(e.path), 2u);
}

TEST(KeysAndMenus, CtrlZAndCtrlSOnTheWindow) {
  SEMGRASP_NEED_GL_PLATFORM();
  Edited e("keys");
  e.w->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(e.w.get())) << "the window must have the keyboard";
  QTest::keySequence(e.w.get(), QKeySequence::Undo);
  EXPECT_EQ(e.w->graspList()->table()->rowCount(), 1) << "Ctrl+Z undid the new grasp";
  QTest::keySequence(e.w.get(), QKeySequence::Redo);
  ASSERT_EQ(e.w->graspList()->table()->rowCount(), 2);
  EXPECT_EQ(graspsIn(e.path), 1u) << "nothing written yet";
  QTest::keySequence(e.w.get(), QKeySequence::Save);
  EXPECT_FALSE(e.w->document()->modified());
  EXPECT_EQ(graspsIn(e.path), 2u) << "Ctrl+S wrote the map";
}

TEST(KeysAndMenus, ClosingWithUnsavedChangesAsks) {
  SEMGRASP_NEED_GL_PLATFORM();
  {
    Edited e("close-cancel");
    answerNextQuestion(QMessageBox::Cancel);
    EXPECT_FALSE(e.w->close());
    EXPECT_TRUE(e.w->isVisible()) << "Cancel keeps the window";
    EXPECT_TRUE(e.w->document()->modified());
    answerNextQuestion(QMessageBox::Discard);
    EXPECT_TRUE(e.w->close());
    EXPECT_EQ(graspsIn(e.path), 1u) << "Discard writes nothing";
  }
  {
    Edited e("close-save");
    answerNextQuestion(QMessageBox::Save);
    EXPECT_TRUE(e.w->close());
    EXPECT_EQ(graspsIn(e.path), 2u) << "Save writes the map before closing";
    EXPECT_FALSE(std::filesystem::exists(app::MapDocument::autosavePath(QString::fromStdString(e.path)).toStdString()));
  }
}

}  // namespace semgrasp
