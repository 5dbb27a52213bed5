// Authoring in the main window: open a map with its source object, close the hand, save the grasp
// under a label, undo and redo, rename and delete, save the map atomically and reload it, and
// recover unsaved edits from the autosave.
#include <gtest/gtest.h>

#include <QAction>
#include <QComboBox>
#include <QPushButton>
#include <QStatusBar>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <filesystem>

#include "app/gui/main_window.h"
#include "core/contact/pregrasp_spec.h"
#include "core/contact/grasp_placement.h"
#include "core/map/map_builder.h"
#include "core/map/map_io.h"
#include "core/common/atomic_file.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/grasp_list_panel.h"

namespace semgrasp {
namespace {

using test::barrett;

// A coarse map of the source mug, written fresh for each test.
std::string freshMap(const std::string& name) {
  static const AffordanceMap map = [] {
    MapBuildParams p;
    p.sphere.stepDeg = 10.0;
    p.camera.width = p.camera.height = 64;
    return buildMap(loadObject("ycb_025_mug", test::modelsDir()), p);
  }();
  const std::string path = test::tempDir("gui-author-" + name) + "/mug.sgmap";
  saveMap(map, path);
  return path;
}

// The bundled pour-water exemplar's pre-grasp: a side wrap below the rim.
HandState sideWrap(const ObjectModel& mug) {
  const GraspWorld world(barrett(), mug.mesh, {true, 0.0});
  HandState s = PregraspSpec::onViewSphere(*barrett(), {5, 270}, mug.mesh.bounds().center(), M_PI / 2, 0.25, Eigen::VectorXd::Zero(4)).moveIn(world);
  return s;
}

TEST(Authoring, SaveUndoRenameDeleteAndReload) {
  SEMGRASP_NEED_GL_PLATFORM();
  const std::string path = freshMap("edit");
  const auto before = std::filesystem::last_write_time(path);
  {
    app::MainWindow w(barrett());
    w.show();
    ASSERT_TRUE(w.openMap(QString::fromStdString(path), true)) << w.lastError().toStdString();
    ASSERT_NE(w.session()->object(), nullptr);
    EXPECT_EQ(w.session()->object()->info.name, "ycb_025_mug");
    widgets::GraspListPanel* list = w.graspList();
    EXPECT_EQ(list->table()->rowCount(), 0);
    EXPECT_EQ(list->labelBox()->currentText(), "pour-water") << "the class's task is offered";
    EXPECT_FALSE(w.authorCurrentGrasp("pour-water")) << "nothing is closed yet";
    EXPECT_TRUE(w.lastError().contains("close the hand")) << w.lastError().toStdString();
    w.session()->setState(sideWrap(*w.session()->object()));
    w.session()->close();
    ASSERT_GT(w.session()->outcome().quality.epsilon, 0.0);
    EXPECT_EQ(w.statusBar()->currentMessage(), w.session()->closedSummary()) << "the window says what closed";
    QTest::mouseClick(list->addButton(), Qt::LeftButton);  // "Save grasp as" pour-water
    ASSERT_EQ(list->table()->rowCount(), 1);
    EXPECT_EQ(list->table()->item(0, 2)->text(), "pour-water");
    EXPECT_TRUE(w.document()->modified());
    EXPECT_TRUE(w.windowTitle().endsWith("*")) << w.windowTitle().toStdString();
    EXPECT_EQ(std::filesystem::last_write_time(path), before) << "nothing is written until the map is saved";
    // Labels other than the class's tasks are free, but only of [a-z0-9_-].
    EXPECT_FALSE(w.authorCurrentGrasp("Bad Label"));
    w.document()->undoStack()->undo();
    EXPECT_EQ(list->table()->rowCount(), 0);
    w.document()->undoStack()->redo();
    ASSERT_EQ(list->table()->rowCount(), 1);
    list->selectRow(0);
    list->labelBox()->setEditText("rim-wrap");
    QTest::mouseClick(list->renameButton(), Qt::LeftButton);
    EXPECT_EQ(list->table()->item(0, 2)->text(), "rim-wrap");
    list->selectRow(0);
    QTest::mouseClick(list->deleteButton(), Qt::LeftButton);
    EXPECT_EQ(list->table()->rowCount(), 0);
    w.document()->undoStack()->undo();  // the delete
    ASSERT_EQ(list->table()->rowCount(), 1);
    w.findChild<QAction*>("saveMap")->trigger();  // File > Save map
    EXPECT_FALSE(w.document()->modified()) << w.lastError().toStdString();
    EXPECT_FALSE(w.windowTitle().endsWith("*"));
  }
  // The saved file holds the renamed grasp.
  const AffordanceMap saved = loadMap(path);
  size_t n = 0;
  for (const auto& e : saved.entries)
    for (const auto& g : e.grasps) {
      ++n;
      EXPECT_EQ(g.label, "rim-wrap");
    }
  EXPECT_EQ(n, 1u);
  app::MainWindow again(barrett());
  again.show();
  ASSERT_TRUE(again.openMap(QString::fromStdString(path), true));
  EXPECT_EQ(again.graspList()->table()->rowCount(), 1);
}

TEST(Authoring, UnsavedEditsAreRecoveredFromTheAutosave) {
  SEMGRASP_NEED_GL_PLATFORM();
  const std::string path = freshMap("recover");
  {
    app::MainWindow w(barrett());
    w.show();
    ASSERT_TRUE(w.openMap(QString::fromStdString(path), true));
    w.session()->setState(sideWrap(*w.session()->object()));
    w.session()->close();
    ASSERT_TRUE(w.authorCurrentGrasp("pour-water")) << w.lastError().toStdString();
    ASSERT_TRUE(w.document()->writeAutosave());
    // The window goes away without saving, as in a crash.
  }
  ASSERT_TRUE(std::filesystem::exists(app::MapDocument::autosavePath(QString::fromStdString(path)).toStdString()));
  {
    app::MainWindow w(barrett());
    w.show();
    ASSERT_TRUE(w.openMap(QString::fromStdString(path), true, /*recover=*/false));
    EXPECT_EQ(w.graspList()->table()->rowCount(), 0) << "declined: the file as it is";
  }
  app::MainWindow w(barrett());
  w.show();
  ASSERT_TRUE(w.openMap(QString::fromStdString(path), true, /*recover=*/true));
  EXPECT_EQ(w.graspList()->table()->rowCount(), 1) << "the unsaved grasp is back";
  EXPECT_TRUE(w.document()->modified()) << "and still to be saved";
  QString why;
  ASSERT_TRUE(w.document()->save(&why)) << why.toStdString();
  EXPECT_FALSE(std::filesystem::exists(app::MapDocument::autosavePath(QString::fromStdString(path)).toStdString()));
}

TEST(Authoring, AMapOfAnotherMeshIsRefused) {
  SEMGRASP_NEED_GL_PLATFORM();
  const std::string path = freshMap("foreign");
  AffordanceMap m = loadMap(path);
  m.meta.objectHash = "0000000000000000";
  saveMap(m, path);
  app::MainWindow w(barrett());
  w.show();
  EXPECT_FALSE(w.openMap(QString::fromStdString(path), true));
  EXPECT_TRUE(w.lastError().contains("another mesh")) << w.lastError().toStdString();
  EXPECT_EQ(w.document()->map(), nullptr);
  const std::string truncated = test::tempDir("gui-author-trunc") + "/cut.sgmap";
  const std::string bytes = readFileBytes(freshMap("trunc-src"));
  writeFileAtomically(truncated, bytes.substr(0, bytes.size() / 2));
  EXPECT_FALSE(w.openMap(QString::fromStdString(truncated), true));
  EXPECT_TRUE(w.lastError().contains("cut.sgmap")) << w.lastError().toStdString();
}

}  // namespace
}  // namespace semgrasp
