// The windowless session on its own: no window, no view, only Qt's event loop for the volume
// that arrives after a move (the main window is one viewer of it; these tests are another).
#include <QCoreApplication>
#include <QSignalSpy>
#include <gtest/gtest.h>

#include "app/session/grasp_session.h"
#include "core/contact/pregrasp_spec.h"
#include "core/contact/grasp_placement.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

// The bundled exemplar's pre-grasp on the source mug: a side wrap below the rim.
HandState sideWrap(const app::GraspSession& s) {
  const ObjectModel& mug = *s.object();
  HandState h = PregraspSpec::onViewSphere(*s.hand(), {5, 270}, mug.mesh.bounds().center(), M_PI / 2, 0.25, Eigen::VectorXd::Zero(4)).moveIn(*s.world());
  return h;
}

TEST(GraspSession, ClosesJudgesAndReopensWithoutAWindow) {
  app::GraspSession s(test::barrett());
  QSignalSpy changed(&s, &app::GraspSession::changed);
  EXPECT_EQ(s.object(), nullptr);
  s.setObject(loadObject("ycb_025_mug", test::modelsDir()));
  ASSERT_NE(s.world(), nullptr);
  EXPECT_GE(changed.count(), 1) << "placing the hand on a new object is a change";
  const HandState pre = sideWrap(s);
  s.setPregrasp(pre);
  EXPECT_FALSE(s.closed());
  s.close();
  EXPECT_TRUE(s.closed());
  EXPECT_FALSE(s.volumePending()) << "a close computes its volume itself";
  EXPECT_GT(s.outcome().quality.epsilon, 0.0);
  EXPECT_GT(s.outcome().quality.volume, 0.0);
  EXPECT_GT(s.state().joints.maxCoeff(), 0.3) << "the fingers closed";
  s.open();
  EXPECT_FALSE(s.closed());
  EXPECT_TRUE(s.state().wrist.isApprox(pre.wrist, 1e-12));
  EXPECT_LT((s.state().joints - pre.joints).norm(), 1e-12);
}

TEST(GraspSession, TheVolumeOfAMovedHandArrivesForItsNewestState) {
  app::GraspSession s(test::barrett());
  s.setObject(loadObject("ycb_025_mug", test::modelsDir()));
  s.setPregrasp(sideWrap(s));
  s.close();
  const HandState closed = s.state();
  QSignalSpy ready(&s, &app::GraspSession::volumeReady);
  // Three moves in a row, faster than qhull: only the last one's volume may be shown.
  for (const double dz : {0.0005, 0.001, 0.0}) {
    HandState m = closed;
    m.wrist.translation().z() += dz;
    s.setState(m);
  }
  ASSERT_GT(s.outcome().quality.epsilon, 0.0) << "the closed grasp again, judged as it stands";
  EXPECT_TRUE(s.volumePending());
  for (int i = 0; i < 200 && s.volumePending(); ++i) ready.wait(50);
  ASSERT_FALSE(s.volumePending());
  EXPECT_GE(ready.count(), 1);
  const GraspQuality direct = contactQuality(*s.world(), s.outcome().grasp.contacts, s.params());
  EXPECT_DOUBLE_EQ(s.outcome().quality.volume, direct.volume);
}

}  // namespace
}  // namespace semgrasp
