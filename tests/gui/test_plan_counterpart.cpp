// What the view beside the session's shows, decided without a window (counterpartOf): before a
// plan, on the source, the target alone; after a plan, on the target, the exemplar on the source
// (on the left, with its grasp judged there); on the source, the target with the result shown;
// nothing when the person turned it off, the session's own caption either way.
#include <gtest/gtest.h>

#include "app/session/grasp_session.h"
#include "app/session/map_document.h"
#include "app/session/plan_counterpart.h"
#include "app/session/plan_session.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

TEST(PlanCounterpart, ExemplarBesideTheResultAndTheResultBesideTheSource) {
  app::GraspSession session(test::barrett());
  app::MapDocument doc;
  app::PlanSession plans(test::barrett());
  plans.setPlannerParams(test::quickPlan());
  auto source = std::make_shared<const ObjectModel>(loadObject("ycb_025_mug", test::modelsDir()));
  auto world = app::makeSessionWorld(test::barrett(), source->mesh);
  doc.adopt(test::coarseMugMapWithExemplar(), {source, world});
  session.setObject(source, world);
  EXPECT_EQ(app::counterpartOf(session, doc, plans, true).object, nullptr) << "no target yet";
  EXPECT_EQ(app::counterpartOf(session, doc, plans, true).sessionCaption, "Source ycb_025_mug");

  QString error;
  ASSERT_TRUE(plans.openTarget(QString::fromStdString(test::folderMugTarget(test::tempDir("counterpart"))), doc.map().get(), &error));
  app::Counterpart c = app::counterpartOf(session, doc, plans, true);
  ASSERT_EQ(c.object, plans.target().get()) << "the target alone before a plan";
  EXPECT_FALSE(c.hand.has_value());
  EXPECT_FALSE(c.onLeft);
  EXPECT_TRUE(c.caption.startsWith("Target my_mug (plan a task")) << c.caption.toStdString();

  ASSERT_TRUE(plans.startPlan(std::make_shared<const AffordanceMap>(*doc.map()), "", "pour-water", &error)) << error.toStdString();
  ASSERT_TRUE(plans.waitForJob(300000));
  ASSERT_GE(plans.resultCount(), 1) << plans.status().toStdString();
  ASSERT_TRUE(plans.show(0));
  // On the source: the target with result #1 and its contacts.
  c = app::counterpartOf(session, doc, plans, true);
  ASSERT_EQ(c.object, plans.resultTarget().get());
  ASSERT_TRUE(c.hand.has_value());
  const PlannedGrasp& best = plans.report()->result.grasps[0];
  EXPECT_TRUE(c.hand->wrist.isApprox(best.outcome.grasp.state.wrist));
  EXPECT_EQ(c.contacts.size(), best.outcome.grasp.contacts.size());
  EXPECT_TRUE(c.caption.startsWith("Target my_mug: result #1")) << c.caption.toStdString();
  // On the target: the exemplar it came from, on the source, on the left, in contact there.
  session.setObject(plans.resultTarget());
  c = app::counterpartOf(session, doc, plans, true);
  ASSERT_EQ(c.object, source.get());
  EXPECT_TRUE(c.onLeft);
  ASSERT_TRUE(c.hand.has_value());
  const auto exemplar = plans.exemplarOf(0);
  ASSERT_TRUE(exemplar.has_value());
  EXPECT_TRUE(c.hand->wrist.isApprox(exemplar->grasp.wrist.isometry()));
  EXPECT_GE(c.contacts.size(), 2u) << "the exemplar holds the source: it has contacts there";
  EXPECT_TRUE(c.caption.startsWith("Exemplar on the source ycb_025_mug: pour-water")) << c.caption.toStdString();
  EXPECT_TRUE(c.sessionCaption.startsWith("Target my_mug: result #1")) << c.sessionCaption.toStdString();
  // Turned off: nothing beside, the session's caption still says what it shows.
  c = app::counterpartOf(session, doc, plans, false);
  EXPECT_EQ(c.object, nullptr);
  EXPECT_EQ(c.sessionCaption, "Object my_mug");
}

}  // namespace
}  // namespace semgrasp
