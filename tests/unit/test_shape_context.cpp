#include <gtest/gtest.h>

#include <numeric>

#include "core/features/shape_context.h"
#include "core/render/depth_renderer.h"
#include "core/geometry/view_sphere.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

// A 4 x 4 image with a 90 x 90 deg field of view: fx = fy = 2, cx = cy = 2, so the pixel rays
// of columns/rows 0..3 have x/z (y/z) = -0.75, -0.25, 0.25, 0.75.
DepthImage tinyImage() {
  DepthImage img;
  img.camera.width = img.camera.height = 4;
  img.camera.fovXRad = img.camera.fovYRad = M_PI / 2;
  img.depth.assign(16, 0.0f);
  auto set = [&](int u, int v, float z) { img.depth[static_cast<size_t>(v * 4 + u)] = z; };
  set(0, 0, 1.0f);
  set(3, 0, 2.0f);
  set(0, 3, 1.0f);
  set(1, 2, 1.5f);
  return img;
}

TEST(ShapeContext, HandComputedHistogramOfATinyImage) {
  // By hand, per point (u, v, z): d = z sqrt(1 + rx^2 + ry^2), alpha = atan(rx), beta = atan(ry).
  //  (0,0,1): d = 1.4577, alpha min, beta min      -> normalised (0, 0, 0)       -> bins (0, 0, 0)
  //  (3,0,2): d = 2.9155 (max), alpha max, beta min -> (1, 1, 0)                 -> bins (9, 5, 0)
  //  (0,3,1): d = 1.4577, alpha min, beta max      -> (0, 0, 1)                  -> bins (0, 0, 5)
  //  (1,2,1.5): d = 1.5910 -> 0.0914; alpha = atan(-0.25) -> 0.3097; beta = atan(0.25) -> 0.6903
  //                                                                               -> bins (0, 1, 4)
  // Index = (id * 6 + ia) * 6 + ib: 0, 354, 5, 10; a quarter of the points each.
  const Feature f = shapeContext(tinyImage());
  ASSERT_EQ(f.size(), 360u);
  for (const size_t i : {0u, 354u, 5u, 10u}) EXPECT_FLOAT_EQ(f[i], 0.25f) << "bin " << i;
  EXPECT_FLOAT_EQ(std::accumulate(f.begin(), f.end(), 0.0f), 1.0f);
}

TEST(ShapeContext, BinCountsAreParameters) {
  ShapeContextParams p;
  p.binsD = 2;
  p.binsAlpha = 3;
  p.binsBeta = 1;
  const Feature f = shapeContext(tinyImage(), p);
  ASSERT_EQ(f.size(), 6u);
  // d bins: 0,1,0,0; alpha bins: 0,2,0,0 (0.3097*3 = 0.93 -> 0); beta: all 0.
  EXPECT_FLOAT_EQ(f[0], 0.75f);
  EXPECT_FLOAT_EQ(f[(1 * 3 + 2) * 1], 0.25f);
}

TEST(ShapeContext, EmptyImageGivesAnEmptyFeature) {
  DepthImage img;
  img.depth.assign(static_cast<size_t>(img.camera.width * img.camera.height), 0.0f);
  const Feature f = shapeContext(img);
  EXPECT_EQ(std::accumulate(f.begin(), f.end(), 0.0f), 0.0f);
}

TEST(ShapeContext, ScaledObjectGivesNearlyTheSameFeature) {
  // The camera backs off with the object's size and every dimension is normalised per image,
  // so a copy twice as large must give the same histogram up to pixel rounding.
  TriangleMesh small = test::boxMesh({-0.03, -0.02, 0}, {0.03, 0.02, 0.08});
  TriangleMesh big = small;
  big.scale(2.0);
  auto rs = makeEmbreeRenderer(small), rb = makeEmbreeRenderer(big);
  for (const ViewDirection d : {ViewDirection{10, 20}, ViewDirection{45, 200}, ViewDirection{70, 330}}) {
    const Feature fs = shapeContext(rs->render(viewCamera(small.bounds(), d, {})));
    const Feature fb = shapeContext(rb->render(viewCamera(big.bounds(), d, {})));
    // 0.01 chi-squared is far below the distance between neighbouring map entries 2 deg apart.
    EXPECT_LT(chi2Distance(fs.data(), fb.data(), 360), 0.01) << d.latDeg << "," << d.lonDeg;
  }
}

TEST(Chi2, DefinitionAndProperties) {
  const float a[4] = {0.5f, 0.5f, 0.0f, 0.0f}, b[4] = {0.0f, 0.5f, 0.5f, 0.0f};
  // 1/2 [ (0.5)^2/0.5 + 0 + (0.5)^2/0.5 ] = 0.5; the bin empty in both is skipped.
  EXPECT_NEAR(chi2Distance(a, b, 4), 0.5, 1e-7);
  EXPECT_NEAR(chi2Distance(a, a, 4), 0.0, 1e-12);
  EXPECT_NEAR(chi2Distance(a, b, 4), chi2Distance(b, a, 4), 1e-12);
}

}  // namespace
}  // namespace semgrasp
