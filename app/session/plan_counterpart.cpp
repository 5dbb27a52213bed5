#include "app/session/plan_counterpart.h"

#include "app/session/grasp_session.h"
#include "app/session/map_document.h"
#include "app/session/object_loading.h"
#include "app/session/plan_session.h"
#include "core/common/figures.h"
#include "core/grasp/grasp_record.h"

namespace semgrasp::app {
namespace {

QString nameOf(const ObjectModel& o) { return QString::fromStdString(o.info.name); }

QString resultCaption(const PlanSession& plans, const ObjectModel& target, int rank) {
  const PlannedGrasp& pg = plans.report()->result.grasps[static_cast<size_t>(rank)];
  return QString("Target %1%2: result #%3, ε %4, task %5")
      .arg(nameOf(target), turnedWords(plans.resultYawDeg()))
      .arg(rank + 1)
      .arg(QString::fromStdString(fixedFigure(pg.outcome.quality.epsilon, 3)))
      .arg(plans.report()->verdict(static_cast<size_t>(rank)));
}

}  // namespace

Counterpart counterpartOf(const GraspSession& session, const MapDocument& doc, const PlanSession& plans, bool enabled) {
  Counterpart c;
  const ObjectModel* object = session.object();
  const ObjectModel* source = doc.source().get();
  const bool onSource = source && sameObject(object, source);
  if (object) c.sessionCaption = QString("%1 %2").arg(onSource ? "Source" : "Object", nameOf(*object));
  if (!enabled) return c;
  const int shown = plans.shown();
  const ObjectModel* resultTarget = plans.resultPosedTarget().get();  // the grasps stand on it as planned
  const ObjectModel* target = plans.target().get();
  const bool onResultTarget = shown >= 0 && sameObject(object, resultTarget);
  try {
    const auto exemplar = shown >= 0 ? plans.exemplarOf(shown) : std::nullopt;
    if (onResultTarget && source && doc.sourceWorld() && exemplar) {
      c.hand = recordState(exemplar->grasp, *session.hand(), "the exemplar in the planned map");
      GraspEvalParams p = session.params();
      p.quality.computeVolume = false;  // the caption's epsilon, now
      const GraspOutcome o = evaluateState(*doc.sourceWorld(), *c.hand, p);
      c.contacts = o.grasp.contacts;
      c.object = source;
      c.onLeft = true;
      c.caption = QString("Exemplar on the source %1: %2 at lat %3°, lon %4°, ε %5")
                      .arg(nameOf(*source), QString::fromStdString(exemplar->grasp.label))
                      .arg(exemplar->direction.latDeg)
                      .arg(exemplar->direction.lonDeg)
                      .arg(QString::fromStdString(fixedFigure(o.quality.epsilon, 3)));
      c.sessionCaption = resultCaption(plans, *resultTarget, shown);
    } else if (onResultTarget && source) {
      c.object = source;  // a search's grasp has no exemplar, but the source stays in sight
      c.onLeft = true;
      c.caption = QString("Source %1 (a search's grasps have no exemplar)").arg(nameOf(*source));
    } else if (onSource && target) {
      c.object = plans.posedTarget().get();  // as the next plan will pose it
      if (shown >= 0 && sameObject(plans.resultTarget().get(), target)) {
        const PlannedGrasp& pg = plans.report()->result.grasps[static_cast<size_t>(shown)];
        c.object = resultTarget;
        c.hand = pg.outcome.grasp.state;
        c.contacts = pg.outcome.grasp.contacts;
        c.caption = resultCaption(plans, *target, shown);
      } else {
        c.caption = QString("Target %1%2 (plan a task to see its grasps here)").arg(nameOf(*target), turnedWords(plans.targetYawDeg()));
      }
    }
  } catch (const std::exception& e) {
    const QString sessionCaption = c.sessionCaption;
    c = Counterpart{.sessionCaption = sessionCaption, .error = QString::fromStdString(e.what())};
  }
  return c;
}

}  // namespace semgrasp::app
