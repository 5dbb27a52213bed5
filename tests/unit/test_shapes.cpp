// The procedural mesh builders (tools/shapes): closed surfaces with outward triangles, volumes
// close to the analytic ones, the expected bounds; and the generated objects built from them.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.h"
#include "tools/shapes/catalog.h"
#include "tools/shapes/mesh_ops.h"
#include "tools/shapes/primitives.h"
#include "tools/shapes/tube.h"

namespace semgrasp::shapes {
namespace {

void expectBounds(const TriangleMesh& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                  double tol) {
  const Eigen::AlignedBox3d b = m.bounds();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.min()[i], lo[i], tol) << "min along axis " << i;
    EXPECT_NEAR(b.max()[i], hi[i], tol) << "max along axis " << i;
  }
}

TEST(Shapes, LatheCylinderIsClosedAndHasTheCylinderVolume) {
  const double r = 0.03, h = 0.1;
  const TriangleMesh m = cylinder(r, h, 64);
  EXPECT_TRUE(isClosed(m));
  // A 64-gon has 0.16 % less area than its circle: 0.5 % covers it.
  EXPECT_NEAR(signedVolume(m), M_PI * r * r * h, 0.005 * M_PI * r * r * h);
  expectBounds(m, {-r, -r, 0}, {r, r, h}, 1e-12);
}

TEST(Shapes, ThickWalledLatheIsClosedWithTheCavityCarvedOut) {
  // A cup: bottom, outside, flat rim, inside, inner floor; solid on the left of the profile.
  const double R = 0.04, t = 0.005, H = 0.08, f = 0.01;
  const TriangleMesh m = lathe({{0, 0}, {R, 0}, {R, H}, {R - t, H}, {R - t, f}, {0, f}}, 128);
  EXPECT_TRUE(isClosed(m));
  const double v = M_PI * (R * R * H - (R - t) * (R - t) * (H - f));
  EXPECT_NEAR(signedVolume(m), v, 0.005 * v);
}

TEST(Shapes, SharpBoxHasTheExactVolume) {
  const TriangleMesh m = roundedBox({0.1, 0.06, 0.04}, 0.0);
  EXPECT_TRUE(isClosed(m));
  EXPECT_NEAR(signedVolume(m), 0.1 * 0.06 * 0.04, 1e-12);
  expectBounds(m, {-0.05, -0.03, -0.02}, {0.05, 0.03, 0.02}, 1e-12);
}

TEST(Shapes, RoundedBoxIsClosedWithTheRoundedBoxVolume) {
  const double a = 0.1, b = 0.06, c = 0.04, r = 0.01;
  const TriangleMesh m = roundedBox({a, b, c}, r, 8);
  EXPECT_TRUE(isClosed(m));
  const double ia = a - 2 * r, ib = b - 2 * r, ic = c - 2 * r;
  const double v = ia * ib * ic + 2 * r * (ia * ib + ib * ic + ia * ic) +
                   M_PI * r * r * (ia + ib + ic) + 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(signedVolume(m), v, 0.01 * v);
  expectBounds(m, {-a / 2, -b / 2, -c / 2}, {a / 2, b / 2, c / 2}, 1e-12);
}

TEST(Shapes, EllipsoidIsClosedWithTheEllipsoidVolume) {
  const Eigen::Vector3d s(0.05, 0.03, 0.02);
  const TriangleMesh m = ellipsoid(s, 64, 32);
  EXPECT_TRUE(isClosed(m));
  const double v = 4.0 / 3.0 * M_PI * s.prod();
  EXPECT_NEAR(signedVolume(m), v, 0.01 * v);
  expectBounds(m, -s, s, 1e-9);
}

TEST(Shapes, StraightTubeIsAClosedCylinder) {
  const double r = 0.01, l = 0.12;
  TubeOptions o;
  o.radiusN = o.radiusB = r;
  o.sides = 64;
  const TriangleMesh m = sweptTube({{0, 0, 0}, {l / 2, 0, 0}, {l, 0, 0}}, o);
  EXPECT_TRUE(isClosed(m));
  EXPECT_NEAR(signedVolume(m), M_PI * r * r * l, 0.005 * M_PI * r * r * l);
  expectBounds(m, {0, -r, -r}, {l, r, r}, 1e-12);
}

TEST(Shapes, RoundCapsAddHalfSpheres) {
  const double r = 0.01, l = 0.1;
  TubeOptions o;
  o.radiusN = o.radiusB = r;
  o.sides = 64;
  o.roundCaps = true;
  o.capRings = 16;
  const TriangleMesh m = sweptTube({{0, 0, 0}, {l, 0, 0}}, o);
  EXPECT_TRUE(isClosed(m));
  const double v = M_PI * r * r * l + 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(signedVolume(m), v, 0.01 * v);
  expectBounds(m, {-r, -r, -r}, {l + r, r, r}, 1e-9);
}

TEST(Shapes, TubeAlongAnArcFollowsPappus) {
  // A half torus: volume = section area x path length of the section's centre.
  const double big = 0.05, r = 0.008;
  TubeOptions o;
  o.radiusN = o.radiusB = r;
  o.sides = 48;
  o.normalHint = Eigen::Vector3d::UnitY();
  const auto path = arc3d({0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), big,
                          -0.5 * M_PI, 0.5 * M_PI, 96);
  const TriangleMesh m = sweptTube(path, o);
  EXPECT_TRUE(isClosed(m));
  const double v = M_PI * r * r * M_PI * big;
  EXPECT_NEAR(signedVolume(m), v, 0.01 * v);
  // The flat end caps lie across the first and last chords, tilted by half a step (0.1 mm).
  expectBounds(m, {0, -r, -big - r}, {big + r, r, big + r}, 3e-4);
}

TEST(Shapes, SuperellipseSectionFillsTowardARectangle) {
  TubeOptions o;
  o.radiusN = 0.01;  // N = y for a path along x with hint y
  o.radiusB = 0.005;
  o.exponent = 8.0;
  o.sides = 64;
  o.normalHint = Eigen::Vector3d::UnitY();
  const TriangleMesh m = sweptTube({{0, 0, 0}, {0.1, 0, 0}}, o);
  EXPECT_TRUE(isClosed(m));
  const double rect = 0.02 * 0.01 * 0.1, ellipse = M_PI * 0.01 * 0.005 * 0.1;
  EXPECT_GT(signedVolume(m), ellipse * 1.15);
  EXPECT_LT(signedVolume(m), rect);
  expectBounds(m, {0, -0.01, -0.005}, {0.1, 0.01, 0.005}, 1e-12);
}

TEST(Shapes, CatmullRomPassesThroughItsControlPoints) {
  const std::vector<Eigen::Vector3d> c{{0, 0, 0}, {1, 1, 0}, {2, 0, 1}, {3, 1, 1}};
  const auto path = catmullRom(c, 10);
  ASSERT_EQ(path.size(), 31u);
  for (size_t i = 0; i < c.size(); ++i) EXPECT_LT((path[i * 10] - c[i]).norm(), 1e-12);
}

TEST(Shapes, WeldMergesIdenticalVerticesAndDropsCollapsedTriangles) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 1, 0}};
  m.triangles = {{0, 1, 2}, {3, 5, 4}, {5, 6, 4}};
  weldVertices(m);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles.size(), 2u);
}

TEST(Shapes, EveryGeneratedObjectIsClosedOutwardAndLabelled) {
  for (const auto& name : generatedObjectNames()) {
    SCOPED_TRACE(name);
    const GeneratedObject obj = buildGeneratedObject(name);
    EXPECT_EQ(obj.name, name);
    // A union of closed pieces: every edge still pairs with its opposite.
    EXPECT_TRUE(isClosed(obj.mesh));
    EXPECT_GT(signedVolume(obj.mesh), 0.0);
    EXPECT_GE(obj.mesh.triangles.size(), 2000u);
    EXPECT_LE(obj.mesh.triangles.size(), 30000u);
    const Eigen::AlignedBox3d b = obj.mesh.bounds();
    EXPECT_NEAR(b.min().z(), 0.0, 1e-12);
    EXPECT_NEAR(b.center().x(), 0.0, 1e-12);
    EXPECT_NEAR(b.center().y(), 0.0, 1e-12);
    EXPECT_GT(b.sizes().maxCoeff(), 0.1);  // hand-sized: 10..25 cm
    EXPECT_LT(b.sizes().maxCoeff(), 0.25);
    EXPECT_GE(obj.parts.size(), 3u);
    for (const auto& p : obj.parts) EXPECT_FALSE(p.box.isEmpty()) << p.name;
  }
}

TEST(Shapes, UnknownGeneratedObjectNamesTheKnownOnes) {
  try {
    buildGeneratedObject("mug_square");
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("mug_wide"), std::string::npos);
  }
}

}  // namespace
}  // namespace semgrasp::shapes
