// Grasp wrench space quality against answers derived without qhull: closed forms (cross-polytope,
// hypercube, simplex), a brute-force facet enumeration for small wrench sets, sampled support
// functions and a Monte Carlo volume; plus the invariances epsilon must have.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <algorithm>
#include <cstring>
#include <numbers>
#include <random>

#include "core/common/error.h"
#include "core/quality/grasp_quality.h"
#include "core/quality/wrench_hull.h"

namespace semgrasp {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

// Brute force, independent of qhull: every 6-subset spanning a hyperplane that has all points on
// one side is a facet plane. Returns the signed distance of the nearest one (> 0: origin inside)
// and, optionally, the planes (outward normal n, offset c: n.x <= c inside).
double bruteForceNearest(const std::vector<Wrench>& w, std::vector<std::pair<Wrench, double>>* planes = nullptr) {
  const int n = static_cast<int>(w.size());
  double nearest = std::numeric_limits<double>::infinity();
  int idx[6] = {0, 1, 2, 3, 4, 5};
  while (true) {
    Eigen::MatrixXd a(5, 6);  // dynamic: GCC 12 warns spuriously inside the fixed-size SVD
    for (int r = 0; r < 5; ++r) a.row(r) = (w[static_cast<size_t>(idx[r + 1])] - w[static_cast<size_t>(idx[0])]).transpose();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
    if (svd.singularValues()[4] > 1e-9 * svd.singularValues()[0]) {
      Wrench normal = svd.matrixV().col(5);
      double c = normal.dot(w[static_cast<size_t>(idx[0])]);
      double lo = 0, hi = 0;
      for (const Wrench& p : w) {
        lo = std::min(lo, normal.dot(p) - c);
        hi = std::max(hi, normal.dot(p) - c);
      }
      if (lo >= -1e-10) {
        normal = -normal;
        c = -c;
        std::swap(lo, hi);
        hi = -hi;
      }
      if (hi <= 1e-10) {
        nearest = std::min(nearest, c);
        if (planes != nullptr) planes->push_back({normal, c});
      }
    }
    int k = 5;  // next 6-subset in lexicographic order
    while (k >= 0 && idx[k] == n - 6 + k) --k;
    if (k < 0) break;
    ++idx[k];
    for (int j = k + 1; j < 6; ++j) idx[j] = idx[j - 1] + 1;
  }
  return nearest;
}

std::vector<Wrench> distinctWrenches(const std::vector<Wrench>& w) {
  std::vector<Wrench> out;
  for (const Wrench& x : w)
    if (std::find(out.begin(), out.end(), x) == out.end()) out.push_back(x);
  return out;
}

double supportAt(const std::vector<Wrench>& w, const Wrench& u) {
  double h = -std::numeric_limits<double>::infinity();
  for (const Wrench& p : w) h = std::max(h, p.dot(u));
  return h;
}

// min over unit u of h(u) = max_i w_i . u by seeded sampling, then random-search descent from
// the best samples: an upper bound on epsilon (every h(u) >= epsilon) that ends up close to it.
double sampledSupportMin(const std::vector<Wrench>& w, int samples, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  auto randomUnit = [&] {
    Wrench u;
    for (int i = 0; i < 6; ++i) u[i] = g(rng);
    return Wrench(u.normalized());
  };
  std::vector<std::pair<double, Wrench>> best;
  for (int s = 0; s < samples; ++s) {
    const Wrench u = randomUnit();
    best.push_back({supportAt(w, u), u});
  }
  std::partial_sort(best.begin(), best.begin() + 20, best.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  double result = best[0].first;
  for (int start = 0; start < 20; ++start) {
    auto [h, u] = best[static_cast<size_t>(start)];
    double step = 0.05;
    for (int it = 0, misses = 0; it < 20000 && step > 1e-9; ++it) {
      const Wrench v = (u + step * randomUnit()).normalized();
      const double hv = supportAt(w, v);
      if (hv < h) {
        h = hv;
        u = v;
        misses = 0;
      } else if (++misses == 60) {
        step *= 0.5;
        misses = 0;
      }
    }
    result = std::min(result, h);
  }
  return result;
}

std::vector<Wrench> crossPolytope() {
  std::vector<Wrench> w;
  for (int i = 0; i < 6; ++i) {
    w.push_back(Wrench::Unit(i));
    w.push_back(-Wrench::Unit(i));
  }
  return w;
}

// Contacts on a sphere of radius r about the origin, normals towards the centre.
WrenchContact onSphere(double r, double latDeg, double lonDeg, double mu) {
  const double la = latDeg * kPi / 180, lo = lonDeg * kPi / 180;
  const Vector3d d(std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la));
  return {r * d, -d, mu};
}

std::vector<WrenchContact> threeFingerSphere(double mu) {
  return {onSphere(0.04, 0, 0, mu), onSphere(0.04, 0, 120, mu), onSphere(0.04, 0, 240, mu)};
}

// 12 frictionless contacts on a 50 mm cube, two per face, offset so that they resist every
// torque (see the torque table in the test below).
std::vector<WrenchContact> frictionlessCube12() {
  const double h = 0.025, a = 0.01;
  std::vector<WrenchContact> c;
  auto add = [&](Vector3d p, Vector3d n) { c.push_back({p, n, 0.0}); };
  for (double s : {1.0, -1.0}) {
    add({h, s * a, 0}, {-1, 0, 0});
    add({-h, 0, s * a}, {1, 0, 0});
    add({0, h, s * a}, {0, -1, 0});
    add({s * a, -h, 0}, {0, 1, 0});
    add({s * a, 0, h}, {0, 0, -1});
    add({0, s * a, -h}, {0, 0, 1});
  }
  return c;
}

std::vector<WrenchContact> randomGrasp(std::mt19937& rng, int contacts, double mu) {
  std::uniform_real_distribution<double> lat(-60, 60), lon(0, 360);
  std::vector<WrenchContact> c;
  for (int i = 0; i < contacts; ++i) c.push_back(onSphere(0.05, lat(rng), lon(rng), mu));
  return c;
}

QualityParams edges(int e, bool volume = true) {
  QualityParams p;
  p.frictionEdges = e;
  p.computeVolume = volume;
  return p;
}

// Random sphere grasps (seeded) until one is force closure.
std::vector<WrenchContact> forceClosureGrasp(unsigned seed, int contacts, double mu) {
  std::mt19937 rng(seed);
  for (int tries = 0; tries < 100; ++tries) {
    auto c = randomGrasp(rng, contacts, mu);
    if (evaluateGraspQuality(c, Vector3d::Zero(), 0.06, edges(8, false)).forceClosure) return c;
  }
  ADD_FAILURE() << "no force-closure grasp drawn";
  return {};
}

// --- wrench generation ---------------------------------------------------------------------

TEST(QualityWrenches, FollowGraspItConventionAndDocumentedBasis) {
  const WrenchContact c{{0.1, 0.0, 0.02}, {0, 0, 1}, 0.5};
  const auto w = contactWrenches({c}, Vector3d::Zero(), 0.2, edges(8));
  ASSERT_EQ(w.size(), 8u);
  // n = z: least aligned axis x, so tX = z x x = y and tY = z x y = -x.
  EXPECT_TRUE(w[0].head<3>().isApprox(Vector3d(0, 0.5, 1), 1e-15));
  EXPECT_TRUE(w[2].head<3>().isApprox(Vector3d(-0.5, 0, 1), 1e-15));
  for (int k = 0; k < 8; ++k) {
    const Vector3d f = w[static_cast<size_t>(k)].head<3>();
    EXPECT_NEAR(f.z(), 1.0, 1e-15) << "unit normal force";
    EXPECT_NEAR((f - Vector3d::UnitZ()).norm(), 0.5, 1e-15) << "edge on the friction circle";
    const Vector3d fNext = w[static_cast<size_t>((k + 1) % 8)].head<3>() - Vector3d::UnitZ();
    EXPECT_NEAR(std::acos((f - Vector3d::UnitZ()).normalized().dot(fNext.normalized())), kPi / 4, 1e-12);
    EXPECT_TRUE(w[static_cast<size_t>(k)].tail<3>().isApprox(c.position.cross(f) / 0.2, 1e-15));
  }
}

TEST(QualityWrenches, NormalsAreNormalisedAndTorqueIsAboutTheCentreOfMass) {
  const Vector3d com(0.01, -0.02, 0.03);
  const WrenchContact c{{0.05, 0.0, 0.0}, {-3, 0, 0}, 0.0};
  const auto w = contactWrenches({c}, com, 0.1, edges(4));
  EXPECT_TRUE(w[0].head<3>().isApprox(Vector3d(-1, 0, 0), 1e-15));
  EXPECT_TRUE(w[0].tail<3>().isApprox((c.position - com).cross(Vector3d(-1, 0, 0)) / 0.1, 1e-15));
}

TEST(QualityWrenches, SoftFingerAddsPlusAndMinusTorsionAboutTheNormal) {
  QualityParams p = edges(6);
  p.softFinger = true;
  p.torsionalFriction = 0.004;  // metres
  const WrenchContact c{{0, 0, 0.03}, {0, 0, -1}, 0.4};  // r parallel to n: only torsion turns about n
  const auto w = contactWrenches({c}, Vector3d::Zero(), 0.08, p);
  ASSERT_EQ(w.size(), 12u);
  for (size_t k = 0; k < w.size(); ++k) {
    EXPECT_NEAR(w[k].tail<3>().dot(Vector3d(0, 0, -1)), (k % 2 == 0 ? 1 : -1) * 0.004 / 0.08, 1e-15);
  }
}

TEST(QualityWrenches, InvalidInputThrowsWithAClearMessage) {
  const Vector3d o = Vector3d::Zero();
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  auto throwsWith = [&](const std::vector<WrenchContact>& c, const Vector3d& com, double r, const QualityParams& p,
                        const std::string& text) {
    try {
      evaluateGraspQuality(c, com, r, p);
      ADD_FAILURE() << "no throw; expected: " << text;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  const WrenchContact good{{0.01, 0, 0}, {-1, 0, 0}, 0.5};
  throwsWith({good, {{nan, 0, 0}, {1, 0, 0}, 0.5}}, o, 0.1, {}, "contact 1: position is not finite");
  throwsWith({{{0, 0, 0}, {inf, 0, 0}, 0.5}}, o, 0.1, {}, "contact 0: normal is not finite");
  throwsWith({{{0, 0, 0}, {0, 0, 0}, 0.5}}, o, 0.1, {}, "normal has zero length");
  throwsWith({{{0, 0, 0}, {1, 0, 0}, -0.1}}, o, 0.1, {}, "friction must be finite and >= 0");
  throwsWith({{{0, 0, 0}, {1, 0, 0}, nan}}, o, 0.1, {}, "friction must be finite");
  throwsWith({good}, o, 0.0, {}, "maxRadius must be finite and > 0");
  throwsWith({good}, o, nan, {}, "maxRadius");
  throwsWith({good}, Vector3d(nan, 0, 0), 0.1, {}, "centerOfMass is not finite");
  throwsWith({good}, o, 0.1, edges(2), "frictionEdges must be between 3 and 256");
  QualityParams soft;
  soft.softFinger = true;
  soft.torsionalFriction = -1;
  throwsWith({good}, o, 0.1, soft, "torsionalFriction");
  // Empty input is valid (a reason, not an error); a non-finite raw wrench is not.
  EXPECT_NO_THROW(evaluateGraspQuality({}, o, 0.1));
  EXPECT_THROW(wrenchSetQuality({Wrench::Constant(nan)}), InvalidArgument);
}

// --- closed-form answers -------------------------------------------------------------------

TEST(QualityKnownAnswer, CrossPolytope) {
  // Facets x . s = 1 for sign vectors s: distance 1/sqrt(6); volume 2^6 / 6!.
  const GraspQuality q = wrenchSetQuality(crossPolytope());
  EXPECT_TRUE(q.forceClosure);
  EXPECT_TRUE(q.reason.empty()) << q.reason;
  EXPECT_NEAR(q.epsilon, 1 / std::sqrt(6.0), 1e-12);
  EXPECT_NEAR(q.volume, 64.0 / 720.0, 1e-12);
  EXPECT_EQ(q.wrenchCount, 12);
}

TEST(QualityKnownAnswer, HypercubeAndScalingLaw) {
  std::vector<Wrench> cube;
  for (int m = 0; m < 64; ++m) {
    Wrench w;
    for (int i = 0; i < 6; ++i) w[i] = (m >> i & 1) != 0 ? 1.0 : -1.0;
    cube.push_back(w);
  }
  const GraspQuality q = wrenchSetQuality(cube);
  EXPECT_NEAR(q.epsilon, 1.0, 1e-12);
  EXPECT_NEAR(q.volume, 64.0, 1e-9);
  // Scaling every wrench by s scales epsilon by s and the volume by s^6.
  for (double s : {0.01, 3.7}) {
    std::vector<Wrench> scaled;
    for (const Wrench& w : cube) scaled.push_back(s * w);
    const GraspQuality qs = wrenchSetQuality(scaled);
    EXPECT_NEAR(qs.epsilon / s, 1.0, 1e-12);
    EXPECT_NEAR(qs.volume / std::pow(s, 6), 64.0, 1e-9);
  }
}

// A random 6-simplex: volume |det| / 6!, facet planes solved directly.
TEST(QualityKnownAnswer, RandomSimplexInsideAndOutside) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Wrench> v(7);
    for (auto& p : v)
      for (int i = 0; i < 6; ++i) p[i] = g(rng);
    Eigen::Matrix<double, 6, 6> e;
    for (int i = 0; i < 6; ++i) e.col(i) = v[static_cast<size_t>(i + 1)] - v[0];
    const double volume = std::abs(e.determinant()) / 720.0;
    double nearest = std::numeric_limits<double>::infinity();
    for (int skip = 0; skip < 7; ++skip) {  // the facet opposite vertex `skip`
      std::vector<Wrench> f;
      for (int i = 0; i < 7; ++i)
        if (i != skip) f.push_back(v[static_cast<size_t>(i)]);
      Eigen::Matrix<double, 5, 6> a;
      for (int r = 0; r < 5; ++r) a.row(r) = (f[static_cast<size_t>(r + 1)] - f[0]).transpose();
      Wrench n = Eigen::FullPivLU<Eigen::Matrix<double, 5, 6>>(a).kernel().col(0).normalized();
      if (n.dot(v[static_cast<size_t>(skip)] - f[0]) > 0) n = -n;  // outward
      nearest = std::min(nearest, n.dot(f[0]));
    }
    const GraspQuality q = wrenchSetQuality(v);
    EXPECT_NEAR(q.volume, volume, 1e-10 * (1 + volume)) << trial;
    if (nearest > 1e-9) {
      ++inside;
      EXPECT_TRUE(q.forceClosure) << trial;
      EXPECT_NEAR(q.epsilon, nearest, 1e-10) << trial;
    } else if (nearest < -1e-9) {
      ++outside;
      EXPECT_FALSE(q.forceClosure) << trial;
      EXPECT_EQ(q.epsilon, 0.0);
      EXPECT_EQ(q.reason, "origin outside the grasp wrench space");
    }
  }
  EXPECT_GT(inside, 0);
  EXPECT_GT(outside, 0);
}

TEST(QualityKnownAnswer, OriginOnAFacetIsNotForceClosure) {
  std::vector<Wrench> w = crossPolytope();  // facet through e_1..e_6: sum x = 1
  for (Wrench& p : w) p -= Wrench::Constant(1.0 / 6);
  const GraspQuality q = wrenchSetQuality(w);
  EXPECT_FALSE(q.forceClosure);
  EXPECT_EQ(q.epsilon, 0.0);
  EXPECT_EQ(q.reason, "origin on the boundary of the grasp wrench space");
}

// --- grasps against the brute-force enumeration ----------------------------------------------

void expectMatchesBruteForce(const std::vector<WrenchContact>& contacts, const QualityParams& p, bool expectClosure) {
  const auto w = distinctWrenches(contactWrenches(contacts, Vector3d::Zero(), 0.05, p));
  const double bf = bruteForceNearest(w);
  const GraspQuality q = evaluateGraspQuality(contacts, Vector3d::Zero(), 0.05, p);
  ASSERT_EQ(q.forceClosure, expectClosure) << q.reason;
  ASSERT_EQ(bf > 1e-9, expectClosure) << bf;
  if (expectClosure) {
    // Both are the distance to the same facet plane, computed two ways: roundoff only.
    EXPECT_NEAR(q.epsilon, bf, 1e-10 * (1 + bf));
  } else {
    EXPECT_EQ(q.epsilon, 0.0);
    EXPECT_FALSE(q.reason.empty());
  }
}

TEST(QualityBruteForce, ThreeFingerSymmetricSphereGrasp) {
  expectMatchesBruteForce(threeFingerSphere(0.5), edges(4), true);
  expectMatchesBruteForce(threeFingerSphere(0.5), edges(6), true);
}

TEST(QualityBruteForce, SixContactsAtCubeFaceCentresWithFriction) {
  std::vector<WrenchContact> c;
  for (int i = 0; i < 3; ++i)
    for (double s : {1.0, -1.0}) c.push_back({0.025 * s * Vector3d::Unit(i), -s * Vector3d::Unit(i), 0.3});
  expectMatchesBruteForce(c, edges(3), true);
}

TEST(QualityBruteForce, FrictionlessTwelveContactsOnACube) {
  // Torques (r x f): +-x faces give tau_z and tau_y, +-y give tau_x and tau_z, +-z give tau_y and
  // tau_x, each with both signs, so twelve frictionless contacts reach force closure.
  expectMatchesBruteForce(frictionlessCube12(), edges(3), true);
  // Without the -z face nothing pushes up: f_z <= 0 for every wrench, and the contacts on the
  // four sides still balance, so the origin sits on the facet f_z = 0 of a 6-D hull.
  auto c = frictionlessCube12();
  std::erase_if(c, [](const WrenchContact& k) { return k.normal.z() > 0.5; });
  expectMatchesBruteForce(c, edges(3), false);
  const GraspQuality q = evaluateGraspQuality(c, Vector3d::Zero(), 0.05);
  EXPECT_EQ(q.reason, "origin on the boundary of the grasp wrench space");
  EXPECT_GT(q.volume, 0.0);
}

TEST(QualityBruteForce, ContactsOnTheUpperCapCannotHoldAgainstUpwardForce) {
  // Normals at latitude >= 30 deg and mu = 0.3 < tan 30 deg: every force points down.
  const std::vector<WrenchContact> c = {onSphere(0.04, 30, 0, 0.3), onSphere(0.04, 40, 120, 0.3),
                                        onSphere(0.04, 35, 240, 0.3)};
  expectMatchesBruteForce(c, edges(4), false);
  const GraspQuality q = evaluateGraspQuality(c, Vector3d::Zero(), 0.05);
  EXPECT_EQ(q.reason, "origin outside the grasp wrench space");
  EXPECT_GT(q.volume, 0.0);
}

TEST(QualityBruteForce, RandomSmallGrasps) {
  std::mt19937 rng(11);
  int closure = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const auto c = randomGrasp(rng, 3 + trial % 2, 0.6);
    const auto w = contactWrenches(c, Vector3d::Zero(), 0.05, edges(4));
    const double bf = bruteForceNearest(w);
    if (std::abs(bf) < 1e-7) continue;  // too close to call either way
    const bool fc = bf > 0;
    closure += fc ? 1 : 0;
    expectMatchesBruteForce(c, edges(4), fc);
  }
  EXPECT_GT(closure, 2);
}

// --- degenerate grasps: epsilon 0 with a reason, never a throw --------------------------------

TEST(QualityDegenerate, TooFewContacts) {
  const GraspQuality none = evaluateGraspQuality({}, Vector3d::Zero(), 0.1);
  EXPECT_EQ(none.reason, "fewer than 2 contacts (got 0)");
  const GraspQuality one = evaluateGraspQuality({onSphere(0.04, 0, 0, 1.0)}, Vector3d::Zero(), 0.1);
  EXPECT_EQ(one.reason, "fewer than 2 contacts (got 1)");
  EXPECT_EQ(one.epsilon, 0.0);
  EXPECT_EQ(one.volume, 0.0);
  EXPECT_EQ(one.wrenchCount, 8);
}

TEST(QualityDegenerate, TwoAntipodalHardContactsCannotResistTorqueAboutTheirLine) {
  const std::vector<WrenchContact> c = {onSphere(0.04, 10, 30, 0.8), onSphere(0.04, -10, 210, 0.8)};
  const GraspQuality q = evaluateGraspQuality(c, Vector3d(0.003, -0.002, 0.001), 0.08);
  EXPECT_EQ(q.reason, "wrenches span only 5 of 6 dimensions");
  EXPECT_EQ(q.epsilon, 0.0);
  EXPECT_FALSE(q.forceClosure);
  // Soft fingers add the missing torsion: the same pinch is force closure.
  QualityParams soft;
  soft.softFinger = true;
  soft.torsionalFriction = 0.005;
  const GraspQuality qs = evaluateGraspQuality(c, Vector3d(0.003, -0.002, 0.001), 0.08, soft);
  EXPECT_TRUE(qs.forceClosure) << qs.reason;
  EXPECT_GT(qs.epsilon, 0.0);
  EXPECT_GT(qs.volume, 0.0);
}

TEST(QualityDegenerate, FrictionlessContactsAndFlatSets) {
  // Frictionless contacts on a sphere: one wrench each (duplicated edges removed), and as every
  // normal passes through the centre the torque (c - centre) x n is linear in the force: the rank
  // is that of the normals, 3 for three contacts off the equator and 2 for any number on it.
  const std::vector<WrenchContact> three = {onSphere(0.04, 20, 0, 0), onSphere(0.04, -30, 120, 0), onSphere(0.04, 10, 240, 0)};
  const GraspQuality q3 = evaluateGraspQuality(three, Vector3d(0.005, 0, 0), 0.05);
  EXPECT_EQ(q3.wrenchCount, 3);
  EXPECT_EQ(q3.reason, "wrenches span only 3 of 6 dimensions");
  std::vector<WrenchContact> planar;
  for (int i = 0; i < 8; ++i) planar.push_back(onSphere(0.04, 0, 45.0 * i, 0.0));
  EXPECT_EQ(evaluateGraspQuality(planar, Vector3d::Zero(), 0.05).reason, "wrenches span only 2 of 6 dimensions");
  // Points spanning a 5-D hyperplane that misses the origin.
  std::vector<Wrench> flat = crossPolytope();
  for (Wrench& w : flat) w[5] = 1.0;
  const GraspQuality qf = wrenchSetQuality(flat);
  EXPECT_NE(qf.reason.find("5-D hyperplane that misses the origin"), std::string::npos) << qf.reason;
  EXPECT_EQ(qf.volume, 0.0);
  // Through the origin instead: linear rank 5.
  for (Wrench& w : flat) w[5] = 0.0;
  EXPECT_EQ(wrenchSetQuality(flat).reason, "wrenches span only 5 of 6 dimensions");
}

// --- invariances ---------------------------------------------------------------------------

TEST(QualityInvariance, TranslatingContactsWithTheCentreOfMass) {
  const auto c = forceClosureGrasp(3, 6, 0.5);
  const GraspQuality q = evaluateGraspQuality(c, Vector3d::Zero(), 0.06);
  ASSERT_TRUE(q.forceClosure);
  const Vector3d t(0.3, -1.2, 0.05);
  auto moved = c;
  for (auto& k : moved) k.position += t;
  const GraspQuality qm = evaluateGraspQuality(moved, t, 0.06);
  // r = (p + t) - (com + t) differs from p - com by roundoff of |t| ~ 1e-16.
  EXPECT_NEAR(qm.epsilon, q.epsilon, 1e-12);
  EXPECT_NEAR(qm.volume, q.volume, 1e-10 * q.volume);
  // Scaling the object (positions, centre of mass, maxRadius) changes nothing either.
  auto big = c;
  for (auto& k : big) k.position *= 10;
  EXPECT_NEAR(evaluateGraspQuality(big, Vector3d::Zero(), 0.6).epsilon, q.epsilon, 1e-12);
}

TEST(QualityInvariance, RotatingTheWholeGrasp) {
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  auto rotated = [&](std::vector<WrenchContact> c) {
    for (auto& k : c) {
      k.position = rot * k.position;
      k.normal = rot * k.normal;
    }
    return c;
  };
  // Frictionless: no tangent basis involved, so the GWS just rotates (an isometry of R^6).
  const auto f = frictionlessCube12();
  const GraspQuality q = evaluateGraspQuality(f, Vector3d::Zero(), 0.05);
  const GraspQuality qr = evaluateGraspQuality(rotated(f), Vector3d::Zero(), 0.05);
  EXPECT_NEAR(qr.epsilon, q.epsilon, 1e-12);
  EXPECT_NEAR(qr.volume, q.volume, 1e-10 * q.volume);
  // With friction the E-gons rotate relative to the grasp; each lies between the circles of radius
  // mu cos(pi/E) and mu, so epsilon is bracketed by the unrotated grasp at those two frictions
  // and at mu / cos(pi/E).
  const double mu = 0.5, shrink = std::cos(kPi / 8);
  const auto g = forceClosureGrasp(5, 5, mu);
  auto withMu = [](std::vector<WrenchContact> c, double m) {
    for (auto& k : c) k.friction = m;
    return c;
  };
  const double eRot = evaluateGraspQuality(rotated(g), Vector3d::Zero(), 0.06, edges(8, false)).epsilon;
  const double eLow = evaluateGraspQuality(withMu(g, mu * shrink), Vector3d::Zero(), 0.06, edges(8, false)).epsilon;
  const double eHigh = evaluateGraspQuality(withMu(g, mu / shrink), Vector3d::Zero(), 0.06, edges(8, false)).epsilon;
  ASSERT_GT(eLow, 0.0);
  EXPECT_GE(eRot, eLow - 1e-12);
  EXPECT_LE(eRot, eHigh + 1e-12);
  EXPECT_LT(eLow, eHigh);
}

TEST(QualityInvariance, DeterministicToTheBit) {
  std::mt19937 rng(9);
  const auto c = randomGrasp(rng, 10, 0.5);
  const GraspQuality a = evaluateGraspQuality(c, Vector3d(0.001, 0, 0), 0.06);
  const GraspQuality b = evaluateGraspQuality(c, Vector3d(0.001, 0, 0), 0.06);
  EXPECT_EQ(std::memcmp(&a.epsilon, &b.epsilon, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&a.volume, &b.volume, sizeof(double)), 0);
  EXPECT_EQ(a.reason, b.reason);
  // And epsilon does not depend on whether the volume was asked for.
  const GraspQuality c2 = evaluateGraspQuality(c, Vector3d(0.001, 0, 0), 0.06, edges(8, false));
  EXPECT_EQ(std::memcmp(&a.epsilon, &c2.epsilon, sizeof(double)), 0);
  EXPECT_EQ(c2.volume, 0.0);
}

// --- larger grasps: the lazy hull against the full hull and sampled support functions --------

TEST(QualityLazyHull, MatchesTheFullHullOnManyGrasps) {
  // The lazy search's answer is the distance to a facet plane of the full hull, so the two agree
  // to roundoff; 1e-9 relative is the tolerance we promise.
  std::mt19937 rng(21);
  int closure = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 3 + trial % 12;
    const auto c = randomGrasp(rng, n, trial % 3 == 0 ? 0.3 : 0.7);
    QualityParams p = edges(trial % 2 == 0 ? 8 : 6);
    p.softFinger = trial % 5 == 0 && n <= 8;
    p.torsionalFriction = 0.003;
    const auto w = contactWrenches(c, Vector3d(0.002, 0.001, -0.003), 0.07, p);
    std::vector<double> flat;
    for (const Wrench& x : w) flat.insert(flat.end(), x.data(), x.data() + 6);
    const hull::FacetDistance lazy = hull::nearestFacetDistance(flat);
    const hull::FacetDistance full = hull::nearestFacetDistanceFullHull(flat);
    ASSERT_TRUE(lazy.ok) << lazy.error;
    ASSERT_TRUE(full.ok) << full.error;
    if (full.distance > 1e-12) {
      EXPECT_NEAR(lazy.distance, full.distance, 1e-9 * full.distance) << trial;
      ++closure;
    } else {
      // Origin outside: the lazy facet is a separating plane, not necessarily the full hull's
      // farthest one; only the verdict must agree.
      EXPECT_LE(lazy.distance, 1e-12) << trial;
    }
    EXPECT_LE(lazy.pointsUsed, static_cast<int>(w.size()));
    EXPECT_EQ(lazy.fallbacks, 0) << trial;
    if (trial % 4 == 0) {
      // The volume of the lazily completed hull against a hull built in qhull's own order.
      const hull::FacetDistance completed = hull::nearestFacetDistance(flat, true);
      const hull::Volume reference = hull::hullVolume(flat);
      ASSERT_TRUE(completed.volumeOk && reference.ok) << reference.error;
      EXPECT_NEAR(completed.volume, reference.volume, 1e-9 * reference.volume) << trial;
      EXPECT_EQ(completed.distance, lazy.distance);
    }
  }
  EXPECT_GT(closure, 12);
}

TEST(QualityLazyHull, EpsilonNeverExceedsTheSampledSupportFunction) {
  // epsilon = min over unit u of max_i w_i . u, so any sampled minimum bounds it from above; with
  // sampling refined by descent the bound is also close: within 2 % (measured well inside).
  for (int contacts : {6, 10}) {
    const auto c = forceClosureGrasp(static_cast<unsigned>(contacts), contacts, 0.6);
    const auto w = contactWrenches(c, Vector3d::Zero(), 0.06, edges(8));
    const GraspQuality q = evaluateGraspQuality(c, Vector3d::Zero(), 0.06, edges(8, false));
    ASSERT_TRUE(q.forceClosure) << q.reason;
    const double bound = sampledSupportMin(w, 20000, 1);
    EXPECT_LE(q.epsilon, bound + 1e-12);
    EXPECT_GE(q.epsilon, 0.98 * bound);
  }
}

TEST(QualityLazyHull, QhullErrorsAreReturnedNotPrinted) {
  // A flat set (the rank check normally stops these first) makes qhull fail in every attempt:
  // the error comes back as text, nothing reaches stderr, and nothing leaks (see the asan preset).
  std::vector<double> flat;
  for (const Wrench& w : crossPolytope()) {
    Wrench x = w;
    x[5] = 0.5;
    flat.insert(flat.end(), x.data(), x.data() + 6);
  }
  testing::internal::CaptureStderr();
  const hull::FacetDistance d = hull::nearestFacetDistance(flat, true);
  const hull::Volume v = hull::hullVolume(flat);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_FALSE(d.ok);
  EXPECT_EQ(d.fallbacks, 2);
  EXPECT_NE(d.error.find("QH"), std::string::npos) << d.error;
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.error.find("QH"), std::string::npos) << v.error;
}

TEST(QualityVolume, MatchesAMonteCarloEstimate) {
  // Inside test from the brute-force facet planes (no qhull). 400k seeded samples in the
  // bounding box, about 5000 inside: 1.4 % standard error, so 5 % is a 3.5-sigma tolerance.
  const auto c = threeFingerSphere(0.5);
  const auto w = contactWrenches(c, Vector3d::Zero(), 0.05, edges(4));
  std::vector<std::pair<Wrench, double>> planes;
  bruteForceNearest(w, &planes);
  Wrench lo = w[0], hi = w[0];
  for (const Wrench& p : w) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  const int samples = 400000;
  int in = 0;
  for (int s = 0; s < samples; ++s) {
    Wrench x;
    for (int i = 0; i < 6; ++i) x[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
    bool inside = true;
    for (const auto& [n, off] : planes) {
      if (n.dot(x) > off) {
        inside = false;
        break;
      }
    }
    in += inside ? 1 : 0;
  }
  const double estimate = (hi - lo).prod() * in / samples;
  const GraspQuality q = evaluateGraspQuality(c, Vector3d::Zero(), 0.05, edges(4));
  ASSERT_GT(in, 2000);
  EXPECT_NEAR(q.volume, estimate, 0.05 * estimate);
}

}  // namespace
}  // namespace semgrasp
