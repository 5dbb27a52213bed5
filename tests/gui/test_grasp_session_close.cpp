// What GraspSession says of a close, without a window: the window's status bar only shows it.
#include <QSignalSpy>
#include <gtest/gtest.h>

#include "app/session/grasp_session.h"
#include "core/contact/grasp_placement.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

// The bundled exemplar's pre-grasp on the source mug (as test_grasp_session.cpp), closed.
void closeSideWrap(app::GraspSession& s) {
  const ObjectModel& mug = *s.object();
  HandState h = s.hand()->stateFromDofs(wristOnViewSphere(*s.hand(), mug.mesh.bounds().center(), {5, 270}, 0.25, M_PI / 2),
                                        Eigen::VectorXd::Zero(4));
  approachToContact(*s.world(), h, 0.3, 0.5e-3, nullptr);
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

}  // namespace
}  // namespace semgrasp
