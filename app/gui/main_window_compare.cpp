// The view beside the session's (the paper's Fig. 14): a planned grasp on the target next to the
// exemplar it came from on the source. It always shows the counterpart of the session object, so
// both pictures are there whichever one the person is working on; the source stays on the left.
#include <QComboBox>
#include <QLabel>
#include <QSplitter>
#include <optional>

#include "core/planning/plan_report.h"
#include "app/gui/main_window.h"
#include "core/semantic/semantic_grasp.h"
#include "widgets/planning_panel.h"
#include "widgets/scene_view.h"

namespace semgrasp::app {

bool MainWindow::setPlanTarget(const QString& name) {
  bool ok = true;
  if (!name.isEmpty() && (!compareTarget_ || compareTarget_->info.name != name.toStdString())) {
    try {
      compareTarget_ = std::make_shared<const ObjectModel>(loadAnyObject(name.toStdString()));
    } catch (const std::exception& e) {
      lastError_ = QString::fromStdString(e.what());
      ok = false;
    }
  }
  if (ok) {
    planTargetName_ = name;
    if (planning_->targetBox()->currentText() != name) planning_->targetBox()->setCurrentText(name);
  }
  updateCompare();
  return ok;
}

QString MainWindow::compareCaption() const {
  return compare_->parentWidget()->isHidden() ? QString() : compareLabel_->text();
}

namespace {

QString nameOf(const ObjectModel& o) { return QString::fromStdString(o.info.name); }

}  // namespace

void MainWindow::updateCompare() {
  QWidget* box = compare_->parentWidget();
  mainLabel_->setText(session_->object() ? QString("%1 %2").arg(source_ && session_->object()->info.name == source_->info.name ? "Source" : "Object",
                                                      nameOf(*session_->object()))
                              : QString());
  const bool haveResult = report_ && planTarget_ && shownResult_ >= 0 && shownResult_ < static_cast<int>(report_->result.grasps.size());
  const bool onSource = session_->object() && source_ && session_->object()->info.name == source_->info.name;
  const bool onResultTarget = session_->object() && haveResult && session_->object()->info.name == planTarget_->info.name;
  const ObjectModel* show = nullptr;
  std::optional<HandState> state;
  std::vector<Contact> contacts;
  QString caption;
  int index = 1;  // the compare view's place in the splitter: sources on the left
  try {
    if (compareEnabled_ && onResultTarget && source_ && sourceWorld_ && planMap_) {
      const PlannedGrasp& pg = report_->result.grasps[static_cast<size_t>(shownResult_)];
      const ExemplarUse& ex = report_->result.exemplars.at(pg.exemplar);
      const MapEntry& entry = planMap_->entries.at(ex.entry);
      const SemanticGrasp sg = fromRecord(entry.grasps.at(ex.index).record, "the planned map");
      state = hand_->stateFromJoints(sg.wrist, sg.joints);
      GraspEvalParams p = session_->params();
      p.quality.computeVolume = false;
      const GraspOutcome o = evaluateState(*sourceWorld_, *state, p);
      contacts = o.grasp.contacts;
      show = source_.get();
      index = 0;
      caption = QString("Exemplar on the source %1: %2 at lat %3°, lon %4°, ε %5")
                    .arg(nameOf(*source_), QString::fromStdString(sg.label))
                    .arg(entry.direction.latDeg)
                    .arg(entry.direction.lonDeg)
                    .arg(o.quality.epsilon, 0, 'f', 3);
      mainLabel_->setText(QString("Target %1: result #%2, ε %3, task %4")
                              .arg(nameOf(*planTarget_))
                              .arg(shownResult_ + 1)
                              .arg(pg.outcome.quality.epsilon, 0, 'f', 3)
                              .arg(report_->checks[static_cast<size_t>(shownResult_)].ok ? "holds" : "FAILS"));
    } else if (compareEnabled_ && onSource && !planTargetName_.isEmpty()) {
      if (haveResult && nameOf(*planTarget_) == planTargetName_) {
        const PlannedGrasp& pg = report_->result.grasps[static_cast<size_t>(shownResult_)];
        show = planTarget_.get();
        state = pg.outcome.grasp.state;
        contacts = pg.outcome.grasp.contacts;
        caption = QString("Target %1: result #%2, ε %3, task %4")
                      .arg(planTargetName_)
                      .arg(shownResult_ + 1)
                      .arg(pg.outcome.quality.epsilon, 0, 'f', 3)
                      .arg(report_->checks[static_cast<size_t>(shownResult_)].ok ? "holds" : "FAILS");
      } else if (compareTarget_) {
        show = compareTarget_.get();
        caption = QString("Target %1 (plan a task to see its grasps here)").arg(planTargetName_);
      }
    }
  } catch (const std::exception& e) {
    show = nullptr;
    lastError_ = QString::fromStdString(e.what());
  }
  if (!show) {
    box->hide();
    compareObject_.clear();
    return;
  }
  if (compareObject_ != show->info.name) {
    compare_->setObject(*show);
    compareObject_ = show->info.name;
  }
  compare_->setHandVisible(state.has_value());
  if (state) compare_->setHandState(*state);
  compare_->setContacts(contacts, session_->params().friction);
  compareLabel_->setText(caption);
  views_->insertWidget(index, box);
  box->show();
}

}  // namespace semgrasp::app
