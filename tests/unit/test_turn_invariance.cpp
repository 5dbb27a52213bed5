// Closing is the same whichever way the object faces: a grid of pre-grasps on the lever handle,
// closed on the table, and the same pre-grasps turned with the handle about +z, give the same
// contacts and epsilon. A frame-dependent term would make a plan's results depend on the yaw
// the target happens to stand at. The turned mesh's vertices round differently and a finger
// stops within 2e-5 m of its touch, so epsilon agrees to a few per cent, not to the last digit.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/object_model.h"
#include "core/planning/grasp_sweep.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

TriangleMesh turned(const TriangleMesh& m, const Eigen::Isometry3d& t) {
  TriangleMesh out = m;
  for (auto& v : out.vertices) v = t * v;
  return out;
}

}  // namespace

TEST(TurnInvariance, ClosingTheLeverOnTheTableDoesNotDependOnItsYaw) {
  const ObjectModel lever = loadObject("handle_lever", test::modelsDir());
  WorldOptions wo;
  wo.table = true;
  for (double yawDeg : {90.0, 180.0}) {
    const Eigen::Isometry3d turn(Eigen::AngleAxisd(yawDeg * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
    const GraspWorld a{test::barrett(), lever.mesh, wo}, b{test::barrett(), turned(lever.mesh, turn), wo};
    int compared = 0, differ = 0;
    for (double lat : {0.0, 30.0, 60.0})
      for (double lon = 0.0; lon < 360.0; lon += 45.0)
        for (double roll : {0.0, 90.0}) {
          SweepPose p{{lat, lon}, roll, 0.0, 0.3, Eigen::Vector3d(0.02, 0.0, 0.05)};
          SweepPose q = p;
          q.direction.lonDeg += yawDeg;
          q.aim = turn * p.aim;
          const GraspOutcome ga = closeSweepPose(a, p, {}), gb = closeSweepPose(b, q, {});
          ++compared;
          const bool same = ga.grasp.contacts.size() == gb.grasp.contacts.size() &&
                            std::abs(ga.quality.epsilon - gb.quality.epsilon) <= 1e-6 + 0.05 * ga.quality.epsilon;
          if (!same) {
            ++differ;
            ADD_FAILURE() << "yaw " << yawDeg << " lat " << lat << " lon " << lon << " roll " << roll << ": contacts "
                          << ga.grasp.contacts.size() << " vs " << gb.grasp.contacts.size() << ", epsilon "
                          << ga.quality.epsilon << " vs " << gb.quality.epsilon << ", table contacts "
                          << ga.grasp.tableContacts.size() << " vs " << gb.grasp.tableContacts.size();
          }
        }
    EXPECT_EQ(differ, 0) << "of " << compared;
  }
}

}  // namespace semgrasp
