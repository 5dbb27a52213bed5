// How planning ends in the real window: the progress bar after a cancelled, an empty and a
// finished run; an empty plan offering Search, which a person clicks; a search's rows with no
// eq. 1 distance, and the source still in sight beside a search's grasp.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>

#include "app/gui/main_window.h"
#include "core/planning/plan_report.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/planning_panel.h"

namespace semgrasp {
namespace {

TEST(PlanningEndsGui, TheBarEmptiesAndAnEmptyPlanOffersSearch) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(test::barrett());
  w.show();
  test::mugMapWithExemplar(w, "ends");
  widgets::PlanningPanel* panel = w.planningPanel();
  panel->targetBox()->setCurrentText("mug_wide");
  // Cancelled.
  QTest::mouseClick(panel->planButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->running());
  QTest::mouseClick(panel->cancelButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->waitForJob(120000));
  EXPECT_EQ(panel->summary()->text(), "cancelled");
  EXPECT_EQ(panel->progressBar()->value(), 0);
  EXPECT_TRUE(panel->searchInsteadButton()->isHidden()) << "a cancel is not an empty result";
  // Empty: one annealing step and no samples close no hand.
  w.planSession()->setPlannerParams(test::withoutStepThree());
  QTest::mouseClick(panel->planButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->waitForJob(120000));
  ASSERT_NE(w.planSession()->report(), nullptr) << panel->summary()->text().toStdString();
  EXPECT_EQ(panel->results()->rowCount(), 0);
  EXPECT_EQ(panel->progressBar()->value(), 0);
  EXPECT_FALSE(panel->summary()->text().isEmpty());
  ASSERT_FALSE(panel->searchInsteadButton()->isHidden()) << "the next step is offered";
  // The offer taken: the ceiling on the same target; its rows have no eq. 1 distance.
  w.planSession()->setSearchParams(test::sideSearch());
  QTest::mouseClick(panel->searchInsteadButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->running());
  ASSERT_TRUE(w.planSession()->waitForJob(120000));
  ASSERT_NE(w.planSession()->report(), nullptr);
  EXPECT_TRUE(w.planSession()->report()->search);
  ASSERT_GE(panel->results()->rowCount(), 1) << panel->summary()->text().toStdString();
  EXPECT_EQ(panel->progressBar()->value(), 0);
  const int distance = 5;  // rank, ε, robustness, planned, volume, eq. 1 (distance)
  EXPECT_EQ(panel->results()->horizontalHeaderItem(distance)->text(), "eq. 1");
  for (int r = 0; r < panel->results()->rowCount(); ++r) EXPECT_EQ(panel->results()->item(r, distance)->text(), "—") << r;
  EXPECT_EQ(w.session()->object()->info.name, "mug_wide");
  EXPECT_TRUE(w.compareCaption().startsWith("Source ycb_025_mug")) << "the source stays beside a search's grasp: "
                                                                   << w.compareCaption().toStdString();
}

}  // namespace
}  // namespace semgrasp
