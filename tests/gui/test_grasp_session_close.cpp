// What GraspSession says of a close and of the grasp it shows, without a window: the window's
// status bar and its quiet wrist handles only draw these.
#include <QSignalSpy>
#include <gtest/gtest.h>

#include "app/session/grasp_session.h"
#include "core/contact/pregrasp_spec.h"
#include "core/contact/grasp_placement.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

// The bundled exemplar's pre-grasp on the source mug (as test_grasp_session.cpp), closed.
void closeSideWrap(app::GraspSession& s) {
  const ObjectModel& mug = *s.object();
  HandState h = PregraspSpec::onViewSphere(*s.hand(), {5, 270}, mug.mesh.bounds().center(), M_PI / 2, 0.25, Eigen::VectorXd::Zero(4)).moveIn(*s.world());
  s.setPregrasp(h);
  ASSERT_TRUE(s.close());
}

TEST(GraspSessionClose, WithoutAnObjectNothingClosesAndNothingIsSaid) {
  app::GraspSession s(test::barrett());
  QSignalSpy changed(&s, &app::GraspSession::changed);
  EXPECT_FALSE(s.close());
  EXPECT_FALSE(s.closed());
  EXPECT_EQ(changed.count(), 0);
  EXPECT_TRUE(s.closedSummary().isEmpty());
}

TEST(GraspSessionClose, TheSummarySaysTheContactsAndEpsilonOfTheClosedGrasp) {
  app::GraspSession s(test::barrett());
  s.setObject(loadObject("ycb_025_mug", test::modelsDir()));
  EXPECT_TRUE(s.closedSummary().isEmpty()) << "nothing closed yet";
  closeSideWrap(s);
  const GraspOutcome& o = s.outcome();
  ASSERT_GT(o.grasp.contacts.size(), 0u);
  EXPECT_EQ(s.closedSummary(), QString("closed: %1 contacts, epsilon %2").arg(o.grasp.contacts.size()).arg(o.quality.epsilon, 0, 'f', 4));
  s.setState(s.state());  // the same pose, now the person's: no longer the close
  EXPECT_TRUE(s.closedSummary().isEmpty());
}

// The wrist handles go quiet over a grasp to look at; a hand that touches the object while it is
// posed has contacts too, and is not one.
TEST(GraspSessionClose, AGraspIsShownWhenClosedOrPutBackNotWhenTheHandMerelyTouches) {
  app::GraspSession s(test::barrett());
  s.setObject(loadObject("ycb_025_mug", test::modelsDir()));
  EXPECT_FALSE(s.showsGrasp()) << "the start pose";
  closeSideWrap(s);
  EXPECT_TRUE(s.showsGrasp()) << "just closed";
  const HandState grasp = s.state();

  s.setState(grasp);  // as a slider or a wrist drag answers: the fingers still on the mug
  ASSERT_GT(s.outcome().grasp.contacts.size(), 0u) << "the hand touches the mug";
  EXPECT_FALSE(s.showsGrasp()) << "touching is not a grasp shown";

  // Put back as a plan result or a stored grasp is: shown already when changed() is emitted.
  bool shownWhenChanged = false;
  QObject::connect(&s, &app::GraspSession::changed, [&] { shownWhenChanged = s.showsGrasp(); });
  s.showGrasp(grasp);
  EXPECT_TRUE(shownWhenChanged);
  EXPECT_TRUE(s.showsGrasp());
  EXPECT_FALSE(s.closed()) << "shown, not closed here: it cannot be authored as a new close";
  EXPECT_TRUE(s.beforeClose().wrist.isApprox(grasp.wrist, 1e-12)) << "Open comes back to it, as after setPregrasp";

  HandState moved = grasp;
  moved.wrist.translation().z() += 0.0005;
  s.setState(moved);
  EXPECT_FALSE(s.showsGrasp()) << "moved: the person's hand now";
  s.showGrasp(grasp);
  s.open();
  EXPECT_FALSE(s.showsGrasp()) << "opened";
}

}  // namespace
}  // namespace semgrasp
