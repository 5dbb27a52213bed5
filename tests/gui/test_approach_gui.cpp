// Step 2 in the real window: after a plan, "Step 2…" opens the target's live feature beside the
// chosen map entry's, side by side at a readable size, with the chi-square the core computes
// between them, and pages through every view the estimate took; a search has no step 2 to offer.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QPushButton>
#include <QTest>

#include "app/gui/main_window.h"
#include "core/features/shape_context.h"
#include "core/planning/plan_report.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/feature_charts.h"
#include "widgets/feature_pages.h"
#include "widgets/planning_panel.h"

namespace semgrasp {
namespace {

TEST(ApproachGui, StepTwoShowsTheLiveFeatureBesideTheChosenEntrysWithTheirChiSquare) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(test::barrett());
  ASSERT_NO_FATAL_FAILURE(test::showAtDefaultSize(w));
  test::mugMapWithExemplar(w, "approach");
  widgets::PlanningPanel* panel = w.planningPanel();
  EXPECT_FALSE(panel->approachButton()->isEnabled()) << "no plan yet";
  // Step 3 kept to nothing: this is about step 2, which runs whatever step 3 finds.
  w.planSession()->setPlannerParams(test::withoutStepThree());
  panel->targetBox()->setCurrentText("mujoco_mug");
  QTest::mouseClick(panel->planButton(), Qt::LeftButton);
  EXPECT_FALSE(panel->approachButton()->isEnabled()) << "not while planning";
  ASSERT_TRUE(w.planSession()->waitForJob(120000));
  const PlanReport* report = w.planSession()->report();
  ASSERT_NE(report, nullptr) << w.lastError().toStdString();
  ASSERT_TRUE(panel->approachButton()->isEnabled());
  QTest::mouseClick(panel->approachButton(), Qt::LeftButton);
  widgets::FeaturePages* pages = w.approachWindow();
  ASSERT_NE(pages, nullptr);
  ASSERT_TRUE(pages->isVisible());
  EXPECT_TRUE(pages->isWindow());
  EXPECT_EQ(pages->page(), 0) << "the initial pose's view first";
  widgets::FeatureCharts* step2 = pages->charts();
  ASSERT_EQ(step2->panelCount(), 2);
  // Side by side, each readable, the whole window on a 1600 px screen.
  for (int i = 0; i < 2; ++i) {
    EXPECT_GE(step2->chartImage(i).width(), 600) << i;
    EXPECT_EQ(step2->groupLabels(i).size(), 2) << i;
    EXPECT_TRUE(step2->groupLabels(i).last().startsWith("D: 0 1 2")) << step2->groupLabels(i).last().toStdString();
  }
  EXPECT_GE(step2->chartRect(1).left(), step2->chartRect(0).right());
  EXPECT_EQ(step2->chartRect(1).top(), step2->chartRect(0).top());
  EXPECT_LE(pages->width(), 1600);
  // The features are the target's live one and the entry's stored one, each the other's ticks.
  const size_t entry = report->result.estimate.entry;
  const AffordanceMap& map = *w.planSession()->resultMap();
  const Feature& live = w.planSession()->approachView()->views.at(0).liveFeature;
  const BarChart& left = step2->panel(0).chart;
  const BarChart& right = step2->panel(1).chart;
  ASSERT_EQ(left.values.size(), 360u);
  ASSERT_EQ(right.values.size(), 360u);
  for (size_t i = 0; i < 360; ++i) {
    ASSERT_EQ(left.values[i], static_cast<double>(live[i])) << i;
    ASSERT_EQ(right.values[i], static_cast<double>(map.feature(entry)[i])) << i;
    ASSERT_EQ(left.marks[i], right.values[i]) << i;
    ASSERT_EQ(right.marks[i], left.values[i]) << i;
  }
  EXPECT_FALSE(step2->panel(0).depth.isNull()) << "the target as the camera saw it";
  EXPECT_FALSE(step2->panel(1).depth.isNull()) << "the entry's view of the open source";
  EXPECT_TRUE(step2->panel(1).title.startsWith(QString("map entry %1 ").arg(entry))) << step2->panel(1).title.toStdString();
  // The chi-square shown is the core's, between exactly those two features.
  const double chi2 = chi2Distance(live.data(), map.feature(entry), map.featureSize());
  EXPECT_GT(chi2, 0.0);
  EXPECT_TRUE(step2->caption().contains(QString("χ² between the two features: %1").arg(chi2, 0, 'f', 4)))
      << step2->caption().toStdString();
  // What a person sees: both charts' bars drawn in the window.
  const QImage shot = step2->grab().toImage();
  for (int i = 0; i < 2; ++i)
    EXPECT_LT(test::changedFraction(shot.copy(step2->chartRect(i)), step2->chartImage(i), 8), 0.001) << i;

  // A search has no step 2: the offer goes and the open window with it.
  SweepParams small;
  small.grid.latDeg = {15.0};
  small.grid.lonStepDeg = 180.0;
  small.grid.rollDeg = {90.0};
  small.grid.spreadRad = {0.0};
  small.grid.flexRad = {0.0};
  w.planSession()->setSearchParams(small);
  QTest::mouseClick(panel->searchButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->waitForJob(120000));
  EXPECT_FALSE(panel->approachButton()->isEnabled());
  EXPECT_FALSE(pages->isVisible());
  EXPECT_FALSE(w.showApproach());
}

// Every view of the estimate, one page each, driven with the pager's buttons: each page shows that
// view's live feature beside the entry it was matched to, with their chi-square, and the last
// page's caption still gives the sum the estimator ranked by.
TEST(ApproachGui, StepTwoPagesThroughEveryViewOfTheEstimate) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(test::barrett());
  ASSERT_NO_FATAL_FAILURE(test::showAtDefaultSize(w));
  test::mugMapWithExemplar(w, "approach-pages");
  w.planSession()->setPlannerParams(test::withoutStepThree());  // as above
  widgets::PlanningPanel* panel = w.planningPanel();
  panel->targetBox()->setCurrentText("mujoco_mug");
  QTest::mouseClick(panel->planButton(), Qt::LeftButton);
  ASSERT_TRUE(w.planSession()->waitForJob(120000));
  ASSERT_TRUE(panel->approachButton()->isEnabled()) << w.lastError().toStdString();
  QTest::mouseClick(panel->approachButton(), Qt::LeftButton);
  widgets::FeaturePages* pages = w.approachWindow();
  ASSERT_NE(pages, nullptr);
  const app::PlanSession::ApproachView& a = *w.planSession()->approachView();
  const AffordanceMap& map = *w.planSession()->resultMap();
  ASSERT_GT(a.views.size(), 1u) << "the default estimator orbits";
  ASSERT_EQ(pages->pageCount(), static_cast<int>(a.views.size()));
  EXPECT_FALSE(pages->previousButton()->isEnabled()) << "on the first view";
  QImage firstLive;
  for (int v = 0; v < pages->pageCount(); ++v) {
    if (v > 0) {
      ASSERT_TRUE(pages->nextButton()->isEnabled()) << v;
      QTest::mouseClick(pages->nextButton(), Qt::LeftButton);
    }
    ASSERT_EQ(pages->page(), v);
    const app::PlanSession::EstimateView& view = a.views[static_cast<size_t>(v)];
    EXPECT_TRUE(pages->pagerText().startsWith(QString("View %1 of %2: from lat ").arg(v + 1).arg(a.views.size())))
        << pages->pagerText().toStdString();
    widgets::FeatureCharts* charts = pages->charts();
    ASSERT_EQ(charts->panelCount(), 2);
    EXPECT_TRUE(charts->panel(1).title.startsWith(QString("map entry %1 ").arg(view.entry))) << charts->panel(1).title.toStdString();
    for (size_t i = 0; i < 360; ++i) {
      ASSERT_EQ(charts->panel(0).chart.values[i], static_cast<double>(view.liveFeature[i])) << "view " << v << " bin " << i;
      ASSERT_EQ(charts->panel(1).chart.values[i], static_cast<double>(map.feature(view.entry)[i])) << "view " << v << " bin " << i;
    }
    const double chi2 = chi2Distance(view.liveFeature.data(), map.feature(view.entry), map.featureSize());
    EXPECT_TRUE(charts->caption().contains(QString("χ² between the two features: %1").arg(chi2, 0, 'f', 4))) << charts->caption().toStdString();
    EXPECT_TRUE(charts->caption().contains(QString("the %1 χ² summed, %2").arg(a.views.size()).arg(a.estimateDistance, 0, 'f', 4)))
        << charts->caption().toStdString();
    // What a person sees changes with the page: another view of the target, drawn.
    const QImage live = charts->panel(0).depth;
    if (v == 0) firstLive = live;
    else EXPECT_GT(test::changedFraction(live, firstLive), 0.01) << "view " << v << " is another view of the target";
  }
  EXPECT_FALSE(pages->nextButton()->isEnabled()) << "on the last view";
  QTest::mouseClick(pages->previousButton(), Qt::LeftButton);
  EXPECT_EQ(pages->page(), pages->pageCount() - 2);
}

}  // namespace
}  // namespace semgrasp
