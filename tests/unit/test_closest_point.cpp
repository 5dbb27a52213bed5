// The closest point on a mesh: known answers on a box, and the same answer as trying every
// triangle (the box test that skips triangles must never change it), on a real mesh.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/geometry/closest_point.h"
#include "core/mesh/object_model.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

TEST(ClosestPoint, KnownAnswersOnABox) {
  const TriangleMesh box = test::boxMesh({-0.05, -0.05, 0.0}, {0.05, 0.05, 0.1});
  const MeshPoint top = closestPointOnMesh(box, {0.01, -0.02, 0.13});
  EXPECT_NEAR(top.distance, 0.03, 1e-12);
  EXPECT_TRUE(top.point.isApprox(Eigen::Vector3d(0.01, -0.02, 0.1), 1e-12));
  EXPECT_NEAR(top.faceNormal.z(), 1.0, 1e-12);
  const MeshPoint corner = closestPointOnMesh(box, {0.08, 0.09, -0.04});
  EXPECT_NEAR(corner.distance, std::sqrt(0.03 * 0.03 + 0.04 * 0.04 + 0.04 * 0.04), 1e-12);
  EXPECT_TRUE(corner.point.isApprox(Eigen::Vector3d(0.05, 0.05, 0.0), 1e-12));
}

TEST(ClosestPoint, SameAsEveryTriangleOnARealMesh) {
  const TriangleMesh mug = loadObject("mujoco_mug", test::modelsDir()).mesh;
  ASSERT_GT(mug.triangles.size(), 500u);
  const Eigen::AlignedBox3d box = mug.bounds();
  const Eigen::Vector3d lo = box.min(), hi = box.max();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 1.3);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    double bestSq = std::numeric_limits<double>::infinity();
    int bestTri = -1;
    for (size_t t = 0; t < mug.triangles.size(); ++t) {
      const Eigen::Vector3i& tri = mug.triangles[t];
      const Eigen::Vector3d q = closestPointOnTriangle(p, mug.vertices[static_cast<size_t>(tri[0])],
                                                       mug.vertices[static_cast<size_t>(tri[1])],
                                                       mug.vertices[static_cast<size_t>(tri[2])]);
      if ((q - p).squaredNorm() < bestSq) {
        bestSq = (q - p).squaredNorm();
        bestTri = static_cast<int>(t);
      }
    }
    const MeshPoint got = closestPointOnMesh(mug, p);
    EXPECT_EQ(got.triangle, bestTri) << "point " << i;
    EXPECT_EQ(got.distance, std::sqrt(bestSq)) << "point " << i;
  }
}

}  // namespace
}  // namespace semgrasp
