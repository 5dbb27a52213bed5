// The planning panel alone (no 3-D view): the bar after the work, what a search's row says of
// eq. 1, sorting by a column header as a person clicks it, the robustness column, the offer of
// Search after an empty plan, and targets opened by path.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QHeaderView>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

#include "widgets/planning_panel.h"

namespace semgrasp {
namespace {

using widgets::PlanRow;

PlanRow row(double epsilon, double distance, double robustness = -1.0) {
  PlanRow r;
  r.epsilon = epsilon;
  r.distance = distance;
  r.robustness = robustness;
  r.constraintOk = true;
  return r;
}

enum { kRank, kEpsilon, kRobustness, kPlanned, kVolume, kDistance };

void clickHeader(QTableWidget* table, int column) {
  QHeaderView* header = table->horizontalHeader();
  const QPoint at(header->sectionViewportPosition(column) + header->sectionSize(column) / 2, header->height() / 2);
  QTest::mouseClick(header->viewport(), Qt::LeftButton, {}, at);
}

TEST(PlanningPanel, TheBarEmptiesWhenTheWorkEnds) {
  widgets::PlanningPanel panel;
  panel.setChoices({"mug_wide"}, {"pour-water"});
  panel.setRunning(true);
  panel.setProgress(0.7);
  EXPECT_EQ(panel.progressBar()->value(), 700);
  panel.setProgress(1.0);
  panel.setRunning(false);
  EXPECT_EQ(panel.progressBar()->value(), 0) << "a finished, cancelled or empty run leaves no full bar";
  panel.setProgress(0.5);
  EXPECT_EQ(panel.progressBar()->value(), 0) << "a late report after the end moves nothing";
}

TEST(PlanningPanel, ASearchRowHasNoEqOneDistanceAndRobustnessShowsOnlyWhenMeasured) {
  widgets::PlanningPanel panel;
  panel.setChoices({"mug_wide"}, {"pour-water"});
  panel.setResults({row(0.02, 0.1), row(0.01, 0.2)}, "planned");
  EXPECT_TRUE(panel.results()->isColumnHidden(kRobustness)) << "no row measured it";
  EXPECT_EQ(panel.results()->item(0, kDistance)->text(), "0.1000");
  PlanRow swept = row(0.03, 0.0, 0.75);
  swept.hasDistance = false;
  panel.setResults({swept}, "search");
  EXPECT_EQ(panel.results()->item(0, kDistance)->text(), "—") << "a search's grasp has no exemplar";
  EXPECT_FALSE(panel.results()->isColumnHidden(kRobustness));
  EXPECT_EQ(panel.results()->item(0, kRobustness)->text(), "0.75");
}

TEST(PlanningPanel, ThePlannersOwnRobustnessShowsBesideTheCheckedOne) {
  widgets::PlanningPanel panel;
  panel.setChoices({"mujoco_mug"}, {"pour-water"});
  panel.setResults({row(0.02, 0.1, 0.81), row(0.01, 0.2, 0.94)}, "planned on a bare mesh");
  EXPECT_TRUE(panel.results()->isColumnHidden(kPlanned)) << "no target parts: the one figure is the planner's";
  // Ranked on the planner's 0.62 and 0.69 (with margin), the checked 0.44 then 0.81 would read
  // out of order without the figure the rank followed.
  PlanRow a = row(0.011, 0.26, 0.44), b = row(0.009, 0.23, 0.81);
  a.plannedRobustness = 0.62;
  b.plannedRobustness = 0.69;
  panel.setResults({a, b}, "planned on a labelled folder");
  ASSERT_FALSE(panel.results()->isColumnHidden(kPlanned));
  EXPECT_EQ(panel.results()->horizontalHeaderItem(kPlanned)->text(), "planned");
  EXPECT_EQ(panel.results()->item(0, kRobustness)->text(), "0.44");
  EXPECT_EQ(panel.results()->item(0, kPlanned)->text(), "0.62");
  EXPECT_EQ(panel.results()->item(1, kPlanned)->text(), "0.69");
  EXPECT_EQ(panel.results()->item(0, kVolume)->column(), kVolume);
}

TEST(PlanningPanel, ColumnsSortByValueAndTheSelectionKeepsItsRank) {
  widgets::PlanningPanel panel;
  panel.resize(700, 400);
  panel.show();
  panel.setChoices({"mug_wide"}, {"pour-water"});
  // Ranked by the planner: #1 has the middle epsilon, #3 the highest; 0.0100 < 0.0050 as text.
  panel.setResults({row(0.02, 0.1), row(0.005, 0.2), row(0.1, 0.3)}, "planned");
  QTableWidget* t = panel.results();
  clickHeader(t, kEpsilon);
  const QString first = t->item(0, kEpsilon)->text(), last = t->item(2, kEpsilon)->text();
  const bool ascending = t->horizontalHeader()->sortIndicatorOrder() == Qt::AscendingOrder;
  EXPECT_EQ(ascending ? first : last, "0.0050");
  EXPECT_EQ(ascending ? last : first, "0.1000");
  clickHeader(t, kEpsilon);  // and the other way
  EXPECT_EQ(t->item(0, kEpsilon)->text(), ascending ? "0.1000" : "0.0050");
  // Selecting a row reports its rank, not where the sort put it; selectResult finds a rank's row.
  QSignalSpy selected(&panel, &widgets::PlanningPanel::resultSelected);
  panel.selectResult(2);
  EXPECT_EQ(panel.selectedResult(), 2);
  EXPECT_EQ(t->item(t->currentRow(), kRank)->text(), "3");
  ASSERT_GE(selected.count(), 1);
  EXPECT_EQ(selected.last().at(0).toInt(), 2);
  // New results keep the person's sort column.
  panel.setResults({row(0.02, 0.1), row(0.005, 0.2)}, "again");
  EXPECT_EQ(t->horizontalHeader()->sortIndicatorSection(), kEpsilon);
}

TEST(PlanningPanel, AnEmptyPlanOffersSearchOnTheSameTarget) {
  widgets::PlanningPanel panel;
  panel.setChoices({"mug_wide"}, {"pour-water"});
  panel.setResults({}, "no stable grasp found");
  panel.offerSearch(true);
  EXPECT_FALSE(panel.searchInsteadButton()->isHidden());
  QSignalSpy search(&panel, &widgets::PlanningPanel::searchRequested);
  QTest::mouseClick(panel.searchInsteadButton(), Qt::LeftButton);
  ASSERT_EQ(search.count(), 1);
  EXPECT_EQ(search.first().at(0).toString(), "mug_wide");
  EXPECT_EQ(search.first().at(1).toString(), "pour-water");
  panel.setRunning(true);
  EXPECT_TRUE(panel.searchInsteadButton()->isHidden()) << "gone once the search runs";
}

TEST(PlanningPanel, ATargetOpenedByPathIsOfferedByNameAndHandedBackByPath) {
  widgets::PlanningPanel panel;
  panel.setChoices({"mug_wide", "mujoco_mug"}, {"pour-water"});
  panel.addTarget("my_mug", "/somewhere/my_mug");
  EXPECT_EQ(panel.targetBox()->currentText(), "my_mug");
  EXPECT_EQ(panel.target(), "/somewhere/my_mug");
  panel.addTarget("mujoco_mug", "mujoco_mug");  // a class target by name: selected, not added twice
  EXPECT_EQ(panel.targetBox()->count(), 3);
  EXPECT_EQ(panel.target(), "mujoco_mug");
  panel.targetBox()->setCurrentIndex(2);
  panel.setChoices({"mug_wide", "mujoco_mug"}, {"pour-water"});  // a map refresh
  EXPECT_EQ(panel.target(), "/somewhere/my_mug") << "an opened target and the choice survive a refresh";
}

}  // namespace
}  // namespace semgrasp
