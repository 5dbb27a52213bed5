// The view beside the session's (the paper's Fig. 14): a planned grasp on the target next to the
// exemplar it came from on the source. It always shows the counterpart of the session object, so
// both pictures are there whichever one the person is working on; the source stays on the left.
#include <QLabel>
#include <QSplitter>
#include <optional>

#include "core/planning/plan_report.h"
#include "app/gui/main_window.h"
#include "core/semantic/semantic_grasp.h"
#include "widgets/scene_view.h"

namespace semgrasp::app {

QString MainWindow::compareCaption() const {
  return compare_->parentWidget()->isHidden() ? QString() : compareLabel_->text();
}

namespace {

QString nameOf(const ObjectModel& o) { return QString::fromStdString(o.info.name); }

}  // namespace

void MainWindow::updateCompare() {
  QWidget* box = compare_->parentWidget();
  const ObjectModel* object = session_->object();
  const bool onSource = doc_->source() && sameObject(object, doc_->source().get());
  mainLabel_->setText(object ? QString("%1 %2").arg(onSource ? "Source" : "Object", nameOf(*object)) : QString());
  const int shown = plans_->shown();
  const bool haveResult = shown >= 0;
  const ObjectModel* resultTarget = plans_->resultTarget().get();
  const ObjectModel* target = plans_->target().get();
  const ObjectModel* show = nullptr;
  std::optional<HandState> state;
  std::vector<Contact> contacts;
  QString caption;
  int index = 1;  // the compare view's place in the splitter: sources on the left
  try {
    const auto exemplar = haveResult ? plans_->exemplarOf(shown) : std::nullopt;
    if (compareEnabled_ && haveResult && sameObject(object, resultTarget) && doc_->source() && doc_->sourceWorld() && exemplar) {
      const PlannedGrasp& pg = plans_->report()->result.grasps[static_cast<size_t>(shown)];
      state = hand_->stateFromJoints(exemplar->grasp.wrist, exemplar->grasp.joints);
      GraspEvalParams p = session_->params();
      p.quality.computeVolume = false;
      const GraspOutcome o = evaluateState(*doc_->sourceWorld(), *state, p);
      contacts = o.grasp.contacts;
      show = doc_->source().get();
      index = 0;
      caption = QString("Exemplar on the source %1: %2 at lat %3°, lon %4°, ε %5")
                    .arg(nameOf(*doc_->source()), QString::fromStdString(exemplar->grasp.label))
                    .arg(exemplar->direction.latDeg)
                    .arg(exemplar->direction.lonDeg)
                    .arg(o.quality.epsilon, 0, 'f', 3);
      mainLabel_->setText(QString("Target %1: result #%2, ε %3, task %4")
                              .arg(nameOf(*resultTarget))
                              .arg(shown + 1)
                              .arg(pg.outcome.quality.epsilon, 0, 'f', 3)
                              .arg(plans_->report()->verdict(static_cast<size_t>(shown))));
    } else if (compareEnabled_ && haveResult && sameObject(object, resultTarget) && doc_->source()) {
      show = doc_->source().get();  // a search's grasp has no exemplar, but the source stays in sight
      index = 0;
      caption = QString("Source %1 (a search's grasps have no exemplar)").arg(nameOf(*doc_->source()));
    } else if (compareEnabled_ && onSource && target) {
      if (haveResult && sameObject(resultTarget, target)) {
        const PlannedGrasp& pg = plans_->report()->result.grasps[static_cast<size_t>(shown)];
        show = resultTarget;
        state = pg.outcome.grasp.state;
        contacts = pg.outcome.grasp.contacts;
        caption = QString("Target %1: result #%2, ε %3, task %4")
                      .arg(nameOf(*target))
                      .arg(shown + 1)
                      .arg(pg.outcome.quality.epsilon, 0, 'f', 3)
                      .arg(plans_->report()->verdict(static_cast<size_t>(shown)));
      } else {
        show = target;
        caption = QString("Target %1 (plan a task to see its grasps here)").arg(nameOf(*target));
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
  const std::string key = show->info.name + "@" + show->contentHash;
  if (compareObject_ != key) {
    compare_->setObject(*show);
    compareObject_ = key;
  }
  compare_->setHandVisible(state.has_value());
  if (state) compare_->setHandState(*state);
  compare_->setContacts(contacts, session_->params().friction);
  compareLabel_->setText(caption);
  views_->insertWidget(index, box);
  if (box->isHidden()) {
    box->show();
    // Side by side, each half of the 3-D area: neither picture is a sliver.
    const int half = views_->width() / 2;
    views_->setSizes({half, half});
  }
  if (state) compare_->fitView();
}

}  // namespace semgrasp::app
