// Carrying the source's parts over to a target the planner has not seen: the mirror test that
// tells a bar from a lever, the surface extent that finds where a grip ends, the solid centroid
// a search aims at, and the placed parts on generated handles with other dimensions than any
// bundled one.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <tuple>

#include "core/geometry/solid_centroid.h"
#include "core/mesh/mirror_symmetry.h"
#include "core/mesh/object_model.h"
#include "core/mesh/surface_extent.h"
#include "core/mesh/waist_band.h"
#include "core/planning/part_prior.h"
#include "tools/shapes/drill_builder.h"
#include "tools/shapes/handle_builder.h"
#include "tools/shapes/mesh_ops.h"
#include "tools/shapes/phone_builder.h"
#include "tools/shapes/primitives.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

const Eigen::Isometry3d kId = Eigen::Isometry3d::Identity();

shapes::BarHandleParams unseenBar() {  // longer, thicker and higher than the bundled bar
  shapes::BarHandleParams p;
  p.barLength = 0.21;
  p.postSpacing = 0.17;
  p.barRadius = 0.012;
  p.barHeight = 0.065;
  return p;
}

// Blocks stacked on the z axis, each {side, bottom, top}: a square section `side` wide.
TriangleMesh stack(const std::vector<std::array<double, 3>>& blocks) {
  TriangleMesh out;
  for (const auto& [side, bottom, top] : blocks)
    out.append(shapes::transformed(shapes::roundedBox({side, side, top - bottom}), shapes::translation({0, 0, 0.5 * (bottom + top)})));
  return out;
}

Eigen::AlignedBox3d mapBox(const Eigen::AlignedBox3d& box, const Eigen::AlignedBox3d& from, const Eigen::AlignedBox3d& to) {
  Eigen::AlignedBox3d m(mapByProportions(box.min(), from, to));
  m.extend(mapByProportions(box.max(), from, to));
  return m;
}

size_t partIndex(const std::vector<PartRegion>& parts, const std::string& name) {
  for (size_t i = 0; i < parts.size(); ++i)
    if (parts[i].name == name) return i;
  ADD_FAILURE() << "no part " << name;
  return 0;
}

Eigen::AlignedBox3d partBox(const std::vector<PartRegion>& parts, const std::string& name) {
  for (const PartRegion& r : parts)
    if (r.name == name) return r.box;
  ADD_FAILURE() << "no part " << name;
  return {};
}

using Target = std::tuple<std::string, TriangleMesh, std::vector<PartRegion>>;

// A generated target, then bundled ones, each with its own labelled parts.
std::vector<Target> withBundled(Target generated, std::initializer_list<const char*> names) {
  std::vector<Target> out{std::move(generated)};
  for (const char* name : names) {
    const ObjectModel t = loadObject(name, test::modelsDir());
    out.emplace_back(name, t.mesh, t.info.parts);
  }
  return out;
}

// The prior placed on `mesh` turned by `heading` about +z (the parts come back unturned).
PlacedParts placedTurned(const PartPrior& prior, const TriangleMesh& mesh, double heading) {
  const Eigen::Isometry3d pose(Eigen::AngleAxisd(heading * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  return placeParts(prior, shapes::transformed(mesh, pose), heading);
}

}  // namespace

TEST(MirrorSymmetry, TellsABarFromALeverAndAMug) {
  const auto bar = shapes::buildBarHandle(unseenBar(), "bar", "target", "");
  EXPECT_GE(mirrorAgreement(bar.mesh, kId, 0), kMirrorSymmetric);
  EXPECT_GE(mirrorAgreement(bar.mesh, kId, 1), kMirrorSymmetric);
  // A heading estimate a few degrees off still sees a symmetric bar.
  const Eigen::Isometry3d off(Eigen::AngleAxisd(4.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  EXPECT_GE(mirrorAgreement(bar.mesh, off, 0), kMirrorSymmetric);
  shapes::LeverHandleParams lp;
  lp.armLength = 0.16;
  const auto lever = shapes::buildLeverHandle(lp, "lever", "target", "");
  EXPECT_LT(mirrorAgreement(lever.mesh, kId, 0), 0.8);  // one neck, at one end
  EXPECT_GE(mirrorAgreement(lever.mesh, kId, 1), kMirrorSymmetric);
  for (const char* mug : {"ycb_025_mug", "mujoco_mug", "mug_wide", "mug_thin_concave"})  // the handle
    EXPECT_LT(mirrorAgreement(loadObject(mug, test::modelsDir()).mesh, kId, 0), kMirrorSymmetric) << mug;
}

TEST(SurfaceExtent, ClipsTrianglesToTheSlab) {
  const TriangleMesh cube = shapes::transformed(shapes::roundedBox(Eigen::Vector3d::Ones()),
                                                Eigen::Isometry3d(Eigen::Translation3d(0.5, 0.5, 0.5)));
  const auto e = surfaceExtent(cube, kId, Eigen::AlignedBox3d(Eigen::Vector3d(9, 0.2, 0.2), Eigen::Vector3d(9, 0.4, 0.4)), 0);
  ASSERT_TRUE(e);  // the slab's range on x is ignored
  EXPECT_NEAR(e->min, 0.0, 1e-12);
  EXPECT_NEAR(e->max, 1.0, 1e-12);
  const Eigen::Isometry3d up(Eigen::Translation3d(0, 0, 2));
  EXPECT_FALSE(surfaceExtent(cube, up, Eigen::AlignedBox3d(Eigen::Vector3d(0, 0.2, 0.2), Eigen::Vector3d(1, 0.4, 0.4)), 0));
  // Clipped on every axis: the cube's side and top faces in a box round its upper edge.
  const auto b = surfaceBox(cube, kId, Eigen::AlignedBox3d(Eigen::Vector3d(0.8, 0.2, 0.5), Eigen::Vector3d(1.2, 0.4, 3.0)));
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->min().z(), 0.5, 1e-12);
  EXPECT_NEAR(b->max().z(), 1.0, 1e-12);
  EXPECT_NEAR(b->min().x(), 0.8, 1e-12);
  EXPECT_NEAR(b->max().x(), 1.0, 1e-12);
  EXPECT_NEAR(b->max().y(), 0.4, 1e-12);
}

TEST(SolidCentroid, IsTheMeanOfTheGridPointsInside) {
  const TriangleMesh cube = shapes::transformed(shapes::roundedBox(Eigen::Vector3d::Ones()),
                                                Eigen::Isometry3d(Eigen::Translation3d(0.5, 0.5, 0.5)));
  const MeshQuery q(cube);
  const auto all = solidCentroidIn(q, kId, Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(2)));
  ASSERT_TRUE(all);
  EXPECT_LT((*all - Eigen::Vector3d::Constant(0.5)).norm(), 1e-9);
  // A box half over the cube: its solid is the cube's top half.
  const auto top = solidCentroidIn(q, kId, Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(1, 1, 2.0)));
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->z(), 0.75, 0.02);
  EXPECT_FALSE(solidCentroidIn(q, kId, Eigen::AlignedBox3d(Eigen::Vector3d::Constant(3), Eigen::Vector3d::Constant(4))));
}

TEST(PartPrior, ALeversGripLandsOnAnUnseenBarWhereTheBarIs) {
  const PartPrior prior = sourcePartPrior(loadObject("gazebo_door_handle", test::modelsDir()));
  EXPECT_FALSE(prior.symmetric[0]);  // the lever: one neck at the -x end
  const auto bar = shapes::buildBarHandle(unseenBar(), "bar", "target", "");
  const double heading = 30.0;  // the target posed at 30 degrees, its heading estimated right
  const Eigen::Isometry3d pose(Eigen::AngleAxisd(heading * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  const PlacedParts placed = placeParts(prior, shapes::transformed(bar.mesh, pose), heading);
  EXPECT_TRUE(placed.centred[0]);
  // Symmetry centres the grip; its ends are the bar's; grip_mid is its middle third, as on the
  // lever. Its section is the bar's round one: as wide, and not reaching down to the posts as
  // the lever's band reached down its neck (proportions alone put its bottom 13 mm lower).
  for (const char* name : {"grip", "grip_mid"}) {
    const Eigen::AlignedBox3d got = partBox(placed.parts, name), truth = partBox(bar.parts, name);
    EXPECT_NEAR(got.min().x(), truth.min().x(), 1e-3) << name;
    EXPECT_NEAR(got.max().x(), truth.max().x(), 1e-3) << name;
    for (int a : {1, 2}) {
      EXPECT_NEAR(got.min()[a], truth.min()[a], 1e-3) << name << " axis " << a;
      EXPECT_NEAR(got.max()[a], truth.max()[a], 1e-3) << name << " axis " << a;
    }
  }
  ASSERT_EQ(placed.aims.size(), placed.parts.size());
  ASSERT_EQ(placed.measured.size(), placed.parts.size());
  for (size_t i = 0; i < placed.parts.size(); ++i) {
    if (placed.parts[i].name == "base") continue;
    EXPECT_TRUE(placed.measured[i]) << placed.parts[i].name;
    // The box's height came from the lever's; the search aims at the bar's.
    EXPECT_NEAR(placed.aims[i].z(), unseenBar().barHeight, 0.5 * unseenBar().barRadius) << placed.parts[i].name;
    EXPECT_NEAR(placed.aims[i].x(), 0.0, 1e-3);
  }
}

TEST(PartPrior, ALeverStaysALever) {
  const PartPrior prior = sourcePartPrior(loadObject("gazebo_door_handle", test::modelsDir()));
  shapes::LeverHandleParams lp;
  lp.armLength = 0.16;
  lp.armHeight = 0.07;
  const auto lever = shapes::buildLeverHandle(lp, "lever", "target", "");
  const PlacedParts placed = placeParts(prior, lever.mesh, 0.0);
  EXPECT_FALSE(placed.centred[0]);
  const Eigen::AlignedBox3d grip = partBox(placed.parts, "grip"), mid = partBox(placed.parts, "grip_mid");
  EXPECT_NEAR(grip.max().x(), lever.mesh.bounds().max().x(), 1e-3);  // to the tip, as on the source
  // The grip starts where the neck ends, as on the source (proportions alone put this longer
  // lever's middle 11 mm toward the tip).
  for (const char* name : {"grip", "grip_mid"}) {
    EXPECT_NEAR(partBox(placed.parts, name).min().x(), partBox(lever.parts, name).min().x(), 1e-3) << name;
    EXPECT_NEAR(partBox(placed.parts, name).max().x(), partBox(lever.parts, name).max().x(), 1e-3) << name;
  }
  EXPECT_GT(mid.center().x(), 0.01);  // toward the free end, not centred
  // Its band still reaches down the neck, as the source's does (the section rule is for a bar).
  EXPECT_LT(grip.min().z(), lp.armHeight - lp.armHalfThickness - 0.005);
}

TEST(WaistBand, IsWhereAnUprightObjectNarrowsBetweenWiderParts) {
  // A 6 cm post between two 12 cm blocks: the waist is the post.
  const auto w = waistBand(stack({{0.12, 0, 0.05}, {0.06, 0.05, 0.15}, {0.12, 0.15, 0.2}}), kId, {2, 0}, 0.06, 0.14);
  ASSERT_TRUE(w);
  EXPECT_NEAR(w->min, 0.05, 0.002);
  EXPECT_NEAR(w->max, 0.15, 0.002);
  // Counterexamples: a plain block narrows nowhere; a post on one block has nothing wider above
  // it; a slight taper is no waist; nor is a mug's body.
  EXPECT_FALSE(waistBand(stack({{0.1, 0, 0.2}}), kId, {2, 0}, 0.05, 0.15));
  EXPECT_FALSE(waistBand(stack({{0.12, 0, 0.05}, {0.06, 0.05, 0.15}}), kId, {2, 0}, 0.06, 0.14));
  EXPECT_FALSE(waistBand(stack({{0.12, 0, 0.05}, {0.1, 0.05, 0.15}, {0.12, 0.15, 0.2}}), kId, {2, 0}, 0.06, 0.14));
  for (const char* mug : {"ycb_025_mug", "mug_wide"})
    EXPECT_FALSE(waistBand(loadObject(mug, test::modelsDir()).mesh, kId, {2, 0}, 0.02, 0.08)) << mug;
}

TEST(PartPrior, ADrillsGripIsKeptInsideItsWaist) {
  // The YCB drill's grip is its waist, between battery and housing. On a target the grip carried
  // over by proportions is kept inside the target's waist. The cordless drill's battery is taller:
  // by proportions its grip started 33 mm low, and a Table 1 grasp whose palm sat on the
  // battery's shoulder (77-79 mm) was predicted to fit and failed the check.
  const ObjectModel s = loadObject("ycb_035_power_drill", test::modelsDir());
  const PartPrior prior = sourcePartPrior(s);
  for (size_t i = 0; i < prior.parts.size(); ++i)  // only the grip is a waist
    EXPECT_EQ(prior.fits[i].waist.has_value(), prior.parts[i].name == "grip") << prior.parts[i].name;
  shapes::DrillParams tall;  // a taller battery than any bundled drill's
  tall.batterySize.z() = 0.075;
  tall.bodyBottomZ = 0.165;
  const auto tallDrill = shapes::buildDrill(tall, "drill_tall", "target", "");
  for (const auto& [name, mesh, parts] :
       withBundled({"drill_tall", tallDrill.mesh, tallDrill.parts}, {"drill_compact", "gazebo_cordless_drill"})) {
    const Eigen::AlignedBox3d truth = partBox(parts, "grip");
    const Eigen::AlignedBox3d byProportions = mapBox(partBox(s.info.parts, "grip"), prior.bounds, mesh.bounds());
    for (double heading : {0.0, 200.0}) {
      const PlacedParts placed = placedTurned(prior, mesh, heading);
      const size_t i = partIndex(placed.parts, "grip");
      const Eigen::AlignedBox3d got = placed.parts[i].box;
      // Within 5 mm of the labelled start (the check's slack), never longer than by proportions.
      EXPECT_NEAR(got.min().z(), truth.min().z(), 0.005) << name << " at " << heading;
      EXPECT_GE(got.min().z(), byProportions.min().z() - 1e-9) << name;
      EXPECT_LE(got.max().z(), byProportions.max().z() + 1e-9) << name;
      ASSERT_EQ(placed.axes.size(), placed.parts.size());
      EXPECT_EQ(placed.axes[i], 2) << name;  // along its height, as on the source, however wide proportions made it
      EXPECT_FALSE(placed.measured[i]) << name;  // the fit prediction still shortens it
    }
  }
}

// Blocks in a row along x, each {start, end, width (y), height (z)}, standing on z = 0.
TriangleMesh row(const std::vector<std::array<double, 4>>& blocks) {
  TriangleMesh out;
  for (const auto& [x0, x1, w, h] : blocks)
    out.append(shapes::transformed(shapes::roundedBox({x1 - x0, w, h}), shapes::translation({0.5 * (x0 + x1), 0, 0.5 * h})));
  return out;
}

TEST(WaistBand, IsWhereALyingObjectsSectionNarrowsBetweenWiderEnds) {
  // A handset's grip is both lower and narrower than its cups: its section's area is measured.
  const SectionCut area{0, kSectionArea};
  const auto w = waistBand(row({{-0.1, -0.05, 0.05, 0.045}, {-0.05, 0.05, 0.04, 0.03}, {0.05, 0.1, 0.05, 0.045}}), kId, area, -0.06, 0.06);
  ASSERT_TRUE(w);
  EXPECT_NEAR(w->min, -0.05, 0.002);
  EXPECT_NEAR(w->max, 0.05, 0.002);
  // Its width alone narrows to 0.8 of the cups' and is no waist; its area does, to 0.53.
  EXPECT_FALSE(waistBand(row({{-0.1, -0.05, 0.05, 0.045}, {-0.05, 0.05, 0.04, 0.03}, {0.05, 0.1, 0.05, 0.045}}), kId,
                         SectionCut{0, 1}, -0.06, 0.06));
  // Counterexamples: a box-shaped phone narrows nowhere; a lever's arm, wider only at its rose,
  // has nothing wider beyond its tip; a grip barely thinner than its ends is no waist.
  EXPECT_FALSE(waistBand(row({{-0.07, 0.07, 0.07, 0.01}}), kId, area, -0.05, 0.05));
  EXPECT_FALSE(waistBand(row({{-0.1, -0.07, 0.06, 0.06}, {-0.07, 0.06, 0.02, 0.02}}), kId, area, -0.06, 0.05));
  EXPECT_FALSE(waistBand(row({{-0.1, -0.05, 0.05, 0.045}, {-0.05, 0.05, 0.048, 0.04}, {0.05, 0.1, 0.05, 0.045}}), kId, area, -0.06, 0.06));
}

TEST(PartPrior, AHandsetsGripIsKeptInsideItsWaist) {
  // The source handset's grip is its waist between earpiece and mouthpiece. Carried by
  // proportions onto the fat handset, whose grip is half as long, it reached 15 mm onto both
  // cups; kept inside the target's waist it ends within 3 mm of the labelled grip, never beyond
  // where proportions put it.
  const ObjectModel s = loadObject("phone_handset", test::modelsDir());
  const PartPrior prior = sourcePartPrior(s);
  for (size_t i = 0; i < prior.parts.size(); ++i)  // only the grip is a waist, along its length
    EXPECT_EQ(prior.fits[i].waist.has_value() && prior.fits[i].waist->along == 0, prior.parts[i].name == "grip") << prior.parts[i].name;
  for (const char* source : {"gazebo_door_handle", "ycb_025_mug"}) {  // a lever's grip, a mug's parts: no waist
    const PartPrior other = sourcePartPrior(loadObject(source, test::modelsDir()));
    for (size_t i = 0; i < other.parts.size(); ++i) EXPECT_FALSE(other.fits[i].waist.has_value()) << source << " " << other.parts[i].name;
  }
  shapes::PhoneParams longGrip;  // a handset unlike the bundled ones: far-apart, large cups
  longGrip.cupDistance = 0.19;
  longGrip.ear.radius = longGrip.mouth.radius = 0.032;
  longGrip.gripHalfThickness = 0.009;
  const auto generated = shapes::buildPhone(longGrip, "phone_long", "target", "");
  for (const auto& [name, mesh, parts] :
       withBundled({"phone_long", generated.mesh, generated.parts}, {"phone_fat_short", "phone_thin_grip"})) {
    const Eigen::AlignedBox3d truth = partBox(parts, "grip");
    const Eigen::AlignedBox3d byProportions = mapBox(partBox(s.info.parts, "grip"), prior.bounds, mesh.bounds());
    for (double heading : {0.0, 200.0}) {
      const PlacedParts placed = placedTurned(prior, mesh, heading);
      const Eigen::AlignedBox3d got = partBox(placed.parts, "grip");
      EXPECT_LE(got.max().x(), truth.max().x() + 0.003) << name << " at " << heading;
      EXPECT_GE(got.min().x(), truth.min().x() - 0.003) << name << " at " << heading;
      EXPECT_GE(got.min().x(), byProportions.min().x() - 1e-9) << name;
      EXPECT_LE(got.max().x(), byProportions.max().x() + 1e-9) << name;
      EXPECT_GT(got.sizes().x(), 0.6 * truth.sizes().x()) << name;  // narrowed to the grip, not past it
    }
  }
}

TEST(PartPrior, AMugsOpeningIsMeasured) {
  // A mug's opening reaches the source's top with the source hollow under it: on each target it
  // takes the footprint of the target's hollow (downward rays), within 5 mm of the labelled box
  // and never inside it by more than a grid cell, while proportions alone missed by up to 11 mm.
  const ObjectModel mug = loadObject("ycb_025_mug", test::modelsDir());
  const PartPrior prior = sourcePartPrior(mug);
  for (const char* name : {"mug_wide", "mujoco_mug", "mug_thin_concave"}) {
    const ObjectModel t = loadObject(name, test::modelsDir());
    const PlacedParts placed = placeParts(prior, t.mesh, 0.0);
    const Eigen::AlignedBox3d got = partBox(placed.parts, "opening"), truth = partBox(t.info.parts, "opening");
    for (int a = 0; a < 2; ++a) {
      EXPECT_NEAR(got.min()[a], truth.min()[a], 0.005) << name << " axis " << a;
      EXPECT_NEAR(got.max()[a], truth.max()[a], 0.005) << name << " axis " << a;
    }
    const auto i = static_cast<size_t>(std::find_if(placed.parts.begin(), placed.parts.end(),
                                                    [](const PartRegion& r) { return r.name == "opening"; }) -
                                       placed.parts.begin());
    EXPECT_TRUE(placed.measured[i]) << name;
  }
  // A part on a solid top (no hollow under it) is not an opening: the drill's grip is not measured so.
  const ObjectModel drill = loadObject("ycb_035_power_drill", test::modelsDir());
  for (const PartFit& f : sourcePartPrior(drill).fits) EXPECT_FALSE(f.hollow);
}

}  // namespace semgrasp
