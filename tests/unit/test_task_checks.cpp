// The task checks say what a person would say: for each rule a hand-made grasp a person would
// reject fails, and one they would accept passes. Hook (push-sideways): two fingers curled behind
// the bar, palm free, so a fingertip pinch fails. Knuckles count with the palm. Grips (answer-call,
// hold-and-drill): held from two sides, so a one-finger poke fails. Pour-water: link surfaces,
// not only vertices, are kept out of the opening's column.
#include <gtest/gtest.h>

#include "core/contact/pregrasp_spec.h"
#include "core/contact/grasp_placement.h"
#include "core/grasp/grasp_outcome.h"
#include "core/grasp/internal/task_geometry.h"
#include "core/grasp/task_constraints.h"
#include "tests/support/test_support.h"
#include "tools/shapes/handle_builder.h"

using namespace semgrasp;

namespace {

using test::barrett;

Contact on(const char* link, const Eigen::Vector3d& p) { return test::contactOn(link, p); }

// The open hand with its palm centre at `palm`, approach axis (palm normal) along `facing`.
HandState palmAt(const Eigen::Vector3d& palm, const Eigen::Vector3d& facing) {
  const HandModel& hand = *barrett();
  Eigen::Isometry3d palmPose = Eigen::Isometry3d::Identity();
  palmPose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), facing.normalized()).toRotationMatrix();
  palmPose.translation() = palm;
  return hand.stateFromDofs(palmPose * hand.palmFrame().inverse(), Eigen::VectorXd::Zero(4));
}

bool has(const ConstraintCheck& c, const std::string& text) { return c.detail.find(text) != std::string::npos; }

// handle_bar: a straight bar along x, 19 mm square in y and z, centred at y = 0, z = 0.05.
struct Bar {
  ObjectModel handle = loadObject("handle_bar", test::modelsDir());
  Eigen::AlignedBox3d grip = handle.part("grip")->box;
  Eigen::Vector3d mid = handle.part("grip_mid")->box.center();
  double half = 0.5 * grip.sizes().y();  // the bar's half thickness (y and z alike)
  // The palm 2 cm in front of the bar (on its -y side), facing it.
  HandState front = palmAt(mid - Eigen::Vector3d(0, half + 0.02, 0), Eigen::Vector3d::UnitY());
  Eigen::Vector3d dx{0.02, 0, 0};  // fingers 1 and 2 sit 4 cm apart along the bar
  ConstraintCheck check(const std::string& task, const std::vector<Contact>& c) const {
    return checkTaskConstraint(task, handle, *barrett(), front, c);
  }
};

}  // namespace

// A fingertip pinch across the bar touches it on its top and bottom: perpendicular to the palm-bar
// direction, not behind the bar. It has fingers and no palm, which the old check took for a hook.
TEST(TaskChecks, APinchIsNoHook) {
  const Bar b;
  const Eigen::Vector3d top(0, 0, b.half), bottom(0, 0, -b.half);
  const std::vector<Contact> pinch = {on("bh_finger_13_link", b.mid - b.dx + top), on("bh_finger_23_link", b.mid + b.dx + top),
                                      on("bh_finger_33_link", b.mid + bottom)};
  const ConstraintCheck c = b.check("push-sideways", pinch);
  EXPECT_FALSE(c.ok) << c.detail;
  EXPECT_TRUE(has(c, "0 curl behind the bar")) << c.detail;
  EXPECT_TRUE(has(c, "FAILS: a hook needs 2 fingers")) << c.detail;
  EXPECT_GT(c.shortfall, 0.0);
  // Fingertips pressing just past the sides (a tenth of the half thickness) are still a pinch.
  const Eigen::Vector3d past(0, 0.1 * b.half, 0);
  const std::vector<Contact> tight = {on("bh_finger_13_link", b.mid - b.dx + top + past),
                                      on("bh_finger_23_link", b.mid + b.dx + top + past), on("bh_finger_33_link", b.mid + bottom + past)};
  EXPECT_FALSE(b.check("push-sideways", tight).ok) << b.check("push-sideways", tight).detail;
}

// A hook: fingers 1 and 2 curled behind the bar (its +y side, away from the palm), the palm free.
TEST(TaskChecks, FingersCurledBehindTheBarAreAHook) {
  const Bar b;
  const Eigen::Vector3d behind(0, b.half, 0);
  const std::vector<Contact> hook = {on("bh_finger_13_link", b.mid - b.dx + behind), on("bh_finger_23_link", b.mid + b.dx + behind)};
  const ConstraintCheck c = b.check("push-sideways", hook);
  EXPECT_TRUE(c.ok) << c.detail;
  EXPECT_EQ(c.shortfall, 0.0);
  EXPECT_TRUE(has(c, "2 curl behind the bar")) << c.detail;
  // Only one finger in its curl (the other on the bar's top) is not enough.
  const std::vector<Contact> one = {on("bh_finger_13_link", b.mid - b.dx + behind),
                                    on("bh_finger_23_link", b.mid + b.dx + Eigen::Vector3d(0, 0, b.half))};
  const ConstraintCheck o = b.check("push-sideways", one);
  EXPECT_FALSE(o.ok) << o.detail;
  EXPECT_GT(o.shortfall, 0.0);
  const std::vector<Contact> none = {on("bh_finger_13_link", b.mid - b.dx + Eigen::Vector3d(0, 0, b.half)), one[1]};
  EXPECT_LT(o.shortfall, b.check("push-sideways", none).shortfall) << "one curled finger is nearer a hook than none";
  // Two links of one finger are one finger.
  const std::vector<Contact> sameFinger = {on("bh_finger_13_link", b.mid - b.dx + behind), on("bh_finger_12_link", b.mid + behind)};
  EXPECT_FALSE(b.check("push-sideways", sameFinger).ok);
  // The palm on the bar spoils it: a hook keeps the palm free.
  std::vector<Contact> palm = hook;
  palm.push_back(on("bh_base_link", b.mid - behind));
  const ConstraintCheck p = b.check("push-sideways", palm);
  EXPECT_FALSE(p.ok);
  EXPECT_TRUE(has(p, "a hook keeps the palm free")) << p.detail;
  // The near side comes from the palm: the same contacts seen from a palm behind the bar are
  // on the palm's side of the centre line, not in any curl.
  const HandState behindPalm = palmAt(b.mid + Eigen::Vector3d(0, b.half + 0.02, 0), -Eigen::Vector3d::UnitY());
  EXPECT_FALSE(checkTaskConstraint("push-sideways", b.handle, *barrett(), behindPalm, hook).ok);
}

// A round knob has no long axis, so no bar direction of its own: the same hook, turned a quarter
// turn with the knob (which it does not change), must be judged alike. Reading the bar along the
// box's longest side (a tie, x) the check passed the hook from the front and failed it from the
// side: the palm's offset then lay along the bar, so no side of it was near.
TEST(TaskChecks, AHookOnARoundKnobIsJudgedAlikeFromEverySide) {
  const shapes::GeneratedObject made = shapes::buildKnobHandle(shapes::KnobHandleParams{}, "knob", "trial", "test object");
  ObjectModel knob;
  knob.info.objectClass = made.objectClass;
  knob.info.parts = made.parts;
  knob.mesh = made.mesh;
  const Eigen::AlignedBox3d head = knob.part("grip")->box;
  const Eigen::Vector3d c = head.center();
  const double r = 0.5 * head.sizes().x();
  for (int quarter = 0; quarter < 4; ++quarter) {
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(quarter * M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d toPalm = turn * Eigen::Vector3d::UnitX(), across = turn * Eigen::Vector3d::UnitY();
    const HandState palm = palmAt(c + (r + 0.02) * toPalm, -toPalm);
    // Two fingertips behind the head (on its far side from the palm), 2 cm apart.
    const std::vector<Contact> hook = {on("bh_finger_13_link", c - 0.8 * r * toPalm - 0.01 * across),
                                       on("bh_finger_23_link", c - 0.8 * r * toPalm + 0.01 * across)};
    const ConstraintCheck h = checkTaskConstraint("push-sideways", knob, *barrett(), palm, hook);
    EXPECT_TRUE(h.ok) << "quarter " << quarter << ": " << h.detail;
    // Its counterexample, turned alike: the same fingertips on the head's near face are no hook.
    const std::vector<Contact> front = {on("bh_finger_13_link", c + 0.8 * r * toPalm - 0.01 * across),
                                        on("bh_finger_23_link", c + 0.8 * r * toPalm + 0.01 * across)};
    const ConstraintCheck f = checkTaskConstraint("push-sideways", knob, *barrett(), palm, front);
    EXPECT_FALSE(f.ok) << "quarter " << quarter << ": " << f.detail;
  }
}

// The hook of the bundled exemplar, closed on the source door handle: the hand comes from above
// and the fingers curl under the lever.
TEST(TaskChecks, TheExemplarHookOnTheDoorHandlePasses) {
  const ObjectModel handle = loadObject("gazebo_door_handle", test::modelsDir());
  const GraspWorld world(barrett(), handle.mesh, {true, 0.0});
  Eigen::VectorXd flex = Eigen::VectorXd::Constant(4, 1.0);
  flex[0] = 0.0;
  HandState s = PregraspSpec::onViewSphere(*barrett(), {89, 0}, {0.035, 0, 0.07}, M_PI / 2, 0.25, flex).moveIn(world);
  const GraspOutcome g = closeAndEvaluate(world, s);
  const ConstraintCheck c = checkTaskConstraint("push-sideways", handle, *barrett(), g.grasp.state, g.grasp.contacts);
  EXPECT_TRUE(c.ok) << c.detail;
  EXPECT_FALSE(checkTaskConstraint("pull-push", handle, *barrett(), g.grasp.state, g.grasp.contacts).ok);
}

// The knuckles (the spread links 11 and 21, and the fixed 31) are moved by no closing DOF: they
// push from the palm's side of the fingers' curl and count as the palm.
TEST(TaskChecks, KnucklesCountAsThePalm) {
  const Bar b;
  const Eigen::Vector3d behind(0, b.half, 0), front(0, -b.half, 0);
  const std::vector<Contact> hook = {on("bh_finger_13_link", b.mid - b.dx + behind), on("bh_finger_23_link", b.mid + b.dx + behind)};
  ASSERT_TRUE(b.check("push-sideways", hook).ok);
  for (const char* knuckle : {"bh_finger_11_link", "bh_finger_21_link", "bh_finger_31_link"}) {
    std::vector<Contact> c = hook;
    c.push_back(on(knuckle, b.mid + front));
    const ConstraintCheck k = b.check("push-sideways", c);
    EXPECT_FALSE(k.ok) << knuckle << ": " << k.detail;
    EXPECT_TRUE(has(k, "palm side (palm or knuckle) touches")) << k.detail;
  }
  // A power grasp with a knuckle on the bar in place of the palm: the palm side and three fingers.
  const std::vector<Contact> power = {on("bh_finger_11_link", b.mid + front), on("bh_finger_13_link", b.mid - b.dx + behind),
                                      on("bh_finger_23_link", b.mid + b.dx + behind), on("bh_finger_33_link", b.mid + behind)};
  EXPECT_TRUE(b.check("pull-push", power).ok) << b.check("pull-push", power).detail;
  const std::vector<Contact> noPalm(power.begin() + 1, power.end());
  const ConstraintCheck n = b.check("pull-push", noPalm);
  EXPECT_FALSE(n.ok);
  EXPECT_TRUE(has(n, "palm side does not touch")) << n.detail;
  std::vector<Contact> twoFingers = power;
  twoFingers.pop_back();
  EXPECT_FALSE(b.check("pull-push", twoFingers).ok) << "a power grasp needs every finger";
}

// answer-call: a single fingertip poke on the handset's grip is on the grip but holds nothing.
TEST(TaskChecks, APokeDoesNotHoldTheHandset) {
  const ObjectModel phone = loadObject("phone_handset", test::modelsDir());
  const Eigen::AlignedBox3d grip = phone.part("grip")->box;
  const Eigen::Vector3d top(grip.center().x(), 0, grip.max().z()), side(grip.center().x(), grip.max().y(), grip.center().z());
  const HandState s = palmAt(top + Eigen::Vector3d(0, 0, 0.05), -Eigen::Vector3d::UnitZ());
  auto check = [&](const std::vector<Contact>& c) { return checkTaskConstraint("answer-call", phone, *barrett(), s, c); };
  const ConstraintCheck poke = check({on("bh_finger_33_link", top)});
  EXPECT_FALSE(poke.ok) << poke.detail;
  EXPECT_TRUE(has(poke, "held from 1 side")) << poke.detail;
  EXPECT_TRUE(has(poke, "FAILS: a grip is held from at least 2 sides")) << poke.detail;
  EXPECT_GT(poke.shortfall, 0.0);
  EXPECT_FALSE(check({on("bh_finger_33_link", top), on("bh_finger_32_link", side)}).ok) << "two links of one finger";
  // Two fingers from the grip's two sides, or the palm and a finger, hold it.
  const Eigen::Vector3d other(side.x(), grip.min().y(), side.z());
  EXPECT_TRUE(check({on("bh_finger_13_link", side), on("bh_finger_33_link", other)}).ok);
  EXPECT_TRUE(check({on("bh_base_link", top), on("bh_finger_23_link", other)}).ok);
  EXPECT_EQ(check({on("bh_base_link", top), on("bh_finger_23_link", other)}).shortfall, 0.0);
  // A knuckle counts as the palm side here too.
  EXPECT_TRUE(check({on("bh_finger_21_link", top), on("bh_finger_23_link", other)}).ok);
  // Held from two sides but one contact off the grip (on the earpiece): fails on "where".
  const ConstraintCheck off = check({on("bh_finger_13_link", side), on("bh_finger_33_link", phone.part("earpiece")->box.center())});
  EXPECT_FALSE(off.ok);
  EXPECT_TRUE(has(off, "1 of 2 contacts on the grip")) << off.detail;
}

// hold-and-drill: the same rule on the drill's grip.
TEST(TaskChecks, APokeDoesNotHoldTheDrill) {
  const ObjectModel drill = loadObject("ycb_035_power_drill", test::modelsDir());
  const Eigen::Vector3d g = drill.part("grip")->box.center();
  const HandState s = palmAt(g - Eigen::Vector3d(0.06, 0, 0), Eigen::Vector3d::UnitX());
  EXPECT_FALSE(checkTaskConstraint("hold-and-drill", drill, *barrett(), s, {on("bh_finger_13_link", g)}).ok);
  EXPECT_TRUE(checkTaskConstraint("hold-and-drill", drill, *barrett(), s, {on("bh_base_link", g), on("bh_finger_13_link", g)}).ok);
}

// The separating-axis test itself: a triangle through a box with every vertex outside overlaps it;
// one that only passes a corner (its bounding box overlapping the box) does not.
TEST(TaskChecks, TriangleBoxSeparatingAxes) {
  using internal::Triangle;
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
  const Triangle through{Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(5, -5, 0), Eigen::Vector3d(0, 8, 0)};
  EXPECT_TRUE(internal::triangleOverlapsBox(through, box));
  const Triangle beside{Eigen::Vector3d(-5, -5, 2), Eigen::Vector3d(5, -5, 2), Eigen::Vector3d(0, 8, 2)};
  EXPECT_FALSE(internal::triangleOverlapsBox(beside, box));
  // The plane x + y + z = 3.3 passes the corner (1, 1, 1) by 0.3 / sqrt(3): the box's axes do
  // not separate it (its bounding box holds the corner), the triangle's normal does.
  const Triangle corner{Eigen::Vector3d(3.3, 0, 0), Eigen::Vector3d(0, 3.3, 0), Eigen::Vector3d(0, 0, 3.3)};
  EXPECT_FALSE(internal::triangleOverlapsBox(corner, box));
  const Triangle touching{Eigen::Vector3d(-5, -5, 1), Eigen::Vector3d(5, -5, 1), Eigen::Vector3d(0, 8, 1)};
  EXPECT_TRUE(internal::triangleOverlapsBox(touching, box)) << "touching the top face counts";
  // A tilted triangle (plane z = x / 2 - 1/2, which cuts the box) beside the box's vertical edge
  // at x = 1, y = -1: all of it has x - y >= 2.3, the box at most 2. Neither the box's axes nor
  // the triangle's normal separate it; an edge x z-axis cross product, (1, -1, 0), does.
  auto tilted = [](double c) {
    auto at = [](double x, double y) { return Eigen::Vector3d(x, y, 0.5 * x - 0.5); };
    return Triangle{at(c, 0), at(0, -c), at(3, -3)};
  };
  EXPECT_FALSE(internal::triangleOverlapsBox(tilted(2.3), box));
  EXPECT_TRUE(internal::triangleOverlapsBox(tilted(1.8), box)) << "its edge midpoint (0.9, -0.9, -0.05) is in the box";

  // The prism: the box's footprint from its bottom upward without limit.
  bool over = false;
  const Triangle high{Eigen::Vector3d(-5, -5, 50), Eigen::Vector3d(5, -5, 50), Eigen::Vector3d(0, 8, 50)};
  EXPECT_FALSE(internal::triangleOverlapsBox(high, box));
  EXPECT_GT(internal::trianglePrismDepth(high, box, &over), 0.0);
  EXPECT_TRUE(over) << "far above the box, still over its footprint";
  EXPECT_EQ(internal::trianglePrismDepth(beside, Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, 3), Eigen::Vector3d(1, 1, 4)), &over), 0.0);
  EXPECT_FALSE(over) << "below the prism's bottom";
  // Deeper in, deeper: a triangle reaching 0.5 into the footprint's side, then 1.0.
  auto reach = [&](double into) {
    const Triangle t{Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(-1 + into, 0, 0), Eigen::Vector3d(-5, 5, 0)};
    bool o = false;
    const double d = internal::trianglePrismDepth(t, box, &o);
    EXPECT_TRUE(o);
    return d;
  };
  EXPECT_NEAR(reach(0.5), 0.5, 1e-12);
  EXPECT_GT(reach(1.0), reach(0.5));
}

namespace {

// A mug of the test's own making: only its opening part matters to pour-water.
ObjectModel mugWithOpening(const Eigen::AlignedBox3d& opening) {
  ObjectModel mug = test::boxObject();
  mug.info.name = "column";
  mug.info.objectClass = "mug";
  mug.info.parts = {{"opening", opening}};
  return mug;
}

}  // namespace

// A link triangle crossing the opening's column with all its vertices (and every other vertex of
// the hand) outside: a vertex test lets it pass, the surface test does not.
TEST(TaskChecks, ALinkSurfaceOverTheOpeningFailsPourWater) {
  const HandModel& hand = *barrett();
  const HandState s = hand.stateFromDofs(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(4));
  const auto poses = hand.linkPoses(s);
  std::vector<Eigen::Vector3d> all;
  for (size_t l = 0; l < poses.size(); ++l)
    for (const auto& v : hand.links()[l].mesh.vertices) all.push_back(poses[l] * v);
  // A 2 mm column under the centroid of the largest upward-facing link triangle, starting 1 mm below it.
  auto columnUnder = [](const Eigen::Vector3d& p) {
    return Eigen::AlignedBox3d(p - Eigen::Vector3d(0.001, 0.001, 0.001), p + Eigen::Vector3d(0.001, 0.001, 0.01));
  };
  auto vertexInside = [&](const Eigen::AlignedBox3d& col) {
    for (const auto& v : all)
      if (v.x() >= col.min().x() && v.x() <= col.max().x() && v.y() >= col.min().y() && v.y() <= col.max().y() && v.z() >= col.min().z())
        return true;
    return false;
  };
  double bestArea = 0.0;
  Eigen::AlignedBox3d column;
  std::string link;
  for (size_t l = 0; l < poses.size(); ++l) {
    const TriangleMesh& m = hand.links()[l].mesh;
    for (const auto& t : m.triangles) {
      const Eigen::Vector3d a = poses[l] * m.vertices[t[0]], b = poses[l] * m.vertices[t[1]], c = poses[l] * m.vertices[t[2]];
      const Eigen::Vector3d n = (b - a).cross(c - a);
      const double area = 0.5 * n.norm();
      if (area <= bestArea || std::abs(n.normalized().z()) < 0.5) continue;
      const Eigen::AlignedBox3d col = columnUnder((a + b + c) / 3.0);
      if (vertexInside(col)) continue;
      bestArea = area;
      column = col;
      link = hand.links()[l].name;
    }
  }
  ASSERT_GT(bestArea, 0.0) << "no link triangle to put a column under";
  const ConstraintCheck c = checkTaskConstraint("pour-water", mugWithOpening(column), hand, s, {});
  EXPECT_FALSE(c.ok) << "a column under " << link << " with no vertex in it: " << c.detail;
  EXPECT_TRUE(has(c, "FAILS: no hand over the opening")) << c.detail;
  EXPECT_TRUE(has(c, link)) << c.detail;
  EXPECT_GT(c.shortfall, 0.0);
  // The same column 30 cm aside is free, with shortfall 0.
  Eigen::AlignedBox3d aside = column;
  aside.translate(Eigen::Vector3d(0.3, 0, 0));
  const ConstraintCheck free = checkTaskConstraint("pour-water", mugWithOpening(aside), hand, s, {});
  EXPECT_TRUE(free.ok) << free.detail;
  EXPECT_EQ(free.shortfall, 0.0);
  // A wider column swallows more of the hand: a larger shortfall, for searches to climb down.
  Eigen::AlignedBox3d wide = column;
  wide.min().head<2>() -= Eigen::Vector2d(0.02, 0.02);
  wide.max().head<2>() += Eigen::Vector2d(0.02, 0.02);
  EXPECT_GT(checkTaskConstraint("pour-water", mugWithOpening(wide), hand, s, {}).shortfall, c.shortfall);
}

// A round mouth: the column over the ellipse inscribed in the opening box. A triangle in the
// box's corner, outside the inscribed circle, is clear; one crossing the circle with all its
// vertices outside it is not; the depth grows as it reaches further in.
TEST(TaskChecks, ThePourWaterColumnIsRoundAndCatchesASurfaceBetweenItsVertices) {
  using internal::Triangle;
  const Eigen::AlignedBox3d opening(Eigen::Vector3d(-0.04, -0.04, 0.06), Eigen::Vector3d(0.04, 0.04, 0.10));
  bool over = true;
  const Triangle corner{Eigen::Vector3d(0.036, 0.036, 0.07), Eigen::Vector3d(0.039, 0.034, 0.07), Eigen::Vector3d(0.034, 0.039, 0.08)};
  EXPECT_EQ(internal::triangleRoundColumnDepth(corner, opening, &over), 0.0);
  EXPECT_FALSE(over) << "the box's corner is outside a round mouth";
  bool boxOver = false;
  EXPECT_GT(internal::trianglePrismDepth(corner, opening, &boxOver), 0.0);
  EXPECT_TRUE(boxOver) << "... which the box prism alone would have counted";
  // Vertices beyond the rim on both sides, the edge between them across the mouth.
  const Triangle across{Eigen::Vector3d(-0.05, 0.0, 0.07), Eigen::Vector3d(0.05, 0.0, 0.07), Eigen::Vector3d(0.05, 0.001, 0.07)};
  EXPECT_GT(internal::triangleRoundColumnDepth(across, opening, &over), 0.03);
  EXPECT_TRUE(over);
  // Below the column's bottom nothing counts; a chord near the rim is shallow, one nearer the centre deeper.
  const Triangle below{Eigen::Vector3d(-0.05, 0.0, 0.05), Eigen::Vector3d(0.05, 0.0, 0.05), Eigen::Vector3d(0.0, 0.01, 0.05)};
  EXPECT_EQ(internal::triangleRoundColumnDepth(below, opening, &over), 0.0);
  EXPECT_FALSE(over);
  auto chord = [&](double y) {
    const Triangle t{Eigen::Vector3d(-0.05, y, 0.07), Eigen::Vector3d(0.05, y, 0.07), Eigen::Vector3d(0.0, y + 0.02, 0.07)};
    bool o = false;
    return internal::triangleRoundColumnDepth(t, opening, &o);
  };
  EXPECT_GT(chord(0.02), chord(0.035));
  EXPECT_GT(chord(0.035), 0.0);
}
