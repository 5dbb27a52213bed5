// The main window's view of a plan's step 2: each view the estimate took of the target (the hand's
// camera from the initial pose, then from each orbit motion) and its shape-context feature, beside
// the map entry that view was matched to and its stored feature, with the chi-square between the
// two, one view at a time in a window of its own at a readable size.
#include "app/gui/main_window.h"
#include "core/features/feature_chart.h"
#include "core/render/depth_image.h"
#include "widgets/feature_pages.h"
#include "widgets/planning_panel.h"

namespace semgrasp::app {
namespace {

// Two charts side by side in a 1600 px screen; 720 px still gives each alpha group 11 px, room
// for its one-digit label.
constexpr int kCompareChartPx = 720;

QString direction(const ViewDirection& d) { return QString("lat %1, lon %2").arg(d.latDeg, 0, 'g', 4).arg(d.lonDeg, 0, 'g', 4); }

QString motion(const PlanSession::EstimateView& v) {
  if (v.dLatSteps == 0 && v.dLonSteps == 0) return "the initial pose";
  return QString("the hand moved %1 lat, %2 lon steps").arg(v.dLatSteps).arg(v.dLonSteps);
}

}  // namespace

bool MainWindow::showApproach() {
  const std::optional<PlanSession::ApproachView>& a = plans_->approachView();
  const std::shared_ptr<const AffordanceMap>& map = plans_->resultMap();
  if (!a || a->views.empty() || !map || !plans_->resultTarget()) {
    lastError_ = "no step 2 to show: plan on a target first";
    return false;
  }
  const QString target = QString::fromStdString(plans_->resultTarget()->info.name);
  std::vector<widgets::FeaturePages::Page> pages;
  for (size_t i = 0; i < a->views.size(); ++i) {
    const PlanSession::EstimateView& v = a->views[i];
    const MapEntry& entry = map->entries.at(v.entry);
    const Feature stored(map->feature(v.entry), map->feature(v.entry) + map->featureSize());
    // The entry's own depth view, when the open map's source is the one the plan's map was built on.
    const std::optional<DepthImage> entryView = doc_->entryView(*map, v.entry);
    const QImage entryDepth = entryView ? widgets::toQImage(depthFalseColour(*entryView)) : QImage();
    const std::string entryName = "ENTRY " + std::to_string(v.entry);
    widgets::FeaturePages::Page page;
    page.name = QString("from %1 (%2)").arg(direction(v.from), motion(v));
    page.panels.push_back({.title = QString("%1, live: the hand's camera from %2").arg(target, direction(v.from)),
                           .depth = widgets::toQImage(depthFalseColour(v.live)),
                           .chart = featureChart(v.liveFeature, map->meta.feature,
                                                 {.title = "TARGET, LIVE", .marks = &stored, .marksName = entryName, .width = kCompareChartPx})});
    page.panels.push_back({.title = QString("map entry %1 (%2), %3").arg(v.entry).arg(direction(entry.direction))
                                        .arg(i == 0 ? "chosen by step 2" : "the chosen entry moved as the hand was"),
                           .depth = entryDepth,
                           .chart = featureChart(stored, map->meta.feature,
                                                 {.title = entryName + " OF THE MAP", .marks = &v.liveFeature, .marksName = "THE TARGET",
                                                  .width = kCompareChartPx})});
    page.caption = QString("χ² between the two features: %1   (½ Σ (a−b)²/(a+b), bins empty in both skipped)\n"
                           "Step 2 chose entry %2 by Algorithm 1 among the k nearest, scored over %3 view%4: "
                           "the %3 χ² summed, %5.")
                       .arg(v.chi2, 0, 'f', 4)
                       .arg(a->entry)
                       .arg(a->views.size())
                       .arg(a->views.size() == 1 ? "" : "s")
                       .arg(a->estimateDistance, 0, 'f', 4);
    pages.push_back(std::move(page));
  }
  if (!approach_) {
    approach_ = new widgets::FeaturePages(this);  // a child for its lifetime, a window of its own
    approach_->setObjectName("approachWindow");
    approach_->setWindowFlag(Qt::Window);
    approach_->setWindowTitle("Step 2: the target's feature beside the chosen entry's, view by view");
  }
  approach_->setPages(std::move(pages));
  approach_->resize(approach_->sizeHint());
  approach_->show();
  approach_->raise();
  return true;
}

}  // namespace semgrasp::app
