// The planning panel's settings come back after a restart, as the docks' layout does: the yaw at
// once, the target and the task when the map that offers them is open, and a target opened from a
// folder offered again under its name. The settings are this test process's own (gui_main.cpp
// points XDG_CONFIG_HOME at a temporary folder), cleared first.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSettings>
#include <QTest>

#include "app/gui/main_window.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/planning_panel.h"

namespace semgrasp {
namespace {

using test::barrett;

// A person's choice in a combo box: picked from the list, as a click on the item does.
void choose(QComboBox* box, const QString& text) {
  const int index = box->findText(text);
  ASSERT_GE(index, 0) << text.toStdString();
  box->setCurrentIndex(index);
  emit box->activated(index);
}

TEST(PlanningSettingsGui, TheTargetYawAndTaskComeBackAfterARestart) {
  SEMGRASP_NEED_GL_PLATFORM();
  QSettings().clear();
  std::string map;
  {
    app::MainWindow w(barrett());
    w.show();
    map = test::mugMapWithExemplar(w, "planning-settings");
    // A second label, so the task remembered is not merely the only one offered.
    ASSERT_TRUE(w.authorCurrentGrasp("side-grip")) << w.lastError().toStdString();
    QString why;
    ASSERT_TRUE(w.document()->save(&why)) << why.toStdString();
    widgets::PlanningPanel* panel = w.planningPanel();
    ASSERT_EQ(panel->taskBox()->count(), 2);
    ASSERT_EQ(panel->taskBox()->itemText(0), "pour-water") << "the remembered task is the other one";
    choose(panel->targetBox(), "mug_wide");
    ASSERT_NE(panel->targetBox()->currentIndex(), 0) << "the remembered target is not the first offered";
    choose(panel->taskBox(), "side-grip");
    panel->yawBox()->setFocus();
    panel->yawBox()->selectAll();
    QTest::keyClicks(panel->yawBox(), "135.5");
    QTest::keyClick(panel->yawBox(), Qt::Key_Return);
    ASSERT_EQ(panel->yawDeg(), 135.5);
    ASSERT_TRUE(w.close());  // closing saves the settings
  }
  {
    app::MainWindow again(barrett());
    again.show();
    widgets::PlanningPanel* panel = again.planningPanel();
    EXPECT_EQ(panel->yawBox()->value(), 135.5) << "the yaw, before any map is open";
    EXPECT_EQ(again.planSession()->targetYawDeg(), 135.5) << "the next target is planned turned so";
    ASSERT_TRUE(again.openMap(QString::fromStdString(map), true)) << again.lastError().toStdString();
    EXPECT_EQ(panel->target(), "mug_wide");
    EXPECT_EQ(panel->task(), "side-grip");
    // A target from a folder, remembered by its path.
    ASSERT_TRUE(again.setPlanTarget(QString::fromStdString(test::folderMugTarget(test::tempDir("gui-planning-settings")))))
        << again.lastError().toStdString();
    EXPECT_EQ(panel->targetBox()->currentText(), "my_mug");
    ASSERT_TRUE(again.close());
  }
  app::MainWindow third(barrett());
  third.show();
  widgets::PlanningPanel* panel = third.planningPanel();
  EXPECT_EQ(panel->targetBox()->currentText(), "my_mug") << "offered again under its name";
  EXPECT_TRUE(panel->target().endsWith("my_mug")) << panel->target().toStdString();
  ASSERT_TRUE(third.openMap(QString::fromStdString(map), true));
  EXPECT_TRUE(panel->target().endsWith("my_mug")) << "the class's targets do not push it aside";
  EXPECT_EQ(panel->task(), "side-grip");
  // Planned on, it opens from its folder.
  ASSERT_TRUE(third.setPlanTarget(panel->target())) << third.lastError().toStdString();
  EXPECT_EQ(third.planSession()->target()->info.name, "my_mug");
  // A turned yaw left behind would turn the next window of a run of the whole binary.
  QSettings().clear();
}

}  // namespace
}  // namespace semgrasp
