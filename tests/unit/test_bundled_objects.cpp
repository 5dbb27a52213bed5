// The bundled objects (models/objects): each loads, obeys its class's canonical frame and
// heading (models/objects/README.md), has sensible part boxes; the generated ones are exactly
// what `semgrasp make-objects` writes.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "app/cli/commands.h"
#include "core/common/atomic_file.h"
#include "core/mesh/object_model.h"
#include "tools/shapes/catalog.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
namespace fs = std::filesystem;

const std::map<std::string, std::vector<std::string>> kClassParts{
    {"mug", {"body", "handle", "opening"}},
    {"phone", {"earpiece", "mouthpiece", "grip"}},
    {"handle", {"base", "grip", "grip_mid"}},
    {"drill", {"battery", "grip", "body", "chuck"}}};

const std::vector<ObjectModel>& bundled() {
  static const std::vector<ObjectModel> objects = [] {
    std::vector<ObjectModel> v;
    for (const auto& name : listObjects(test::modelsDir()))
      v.push_back(loadObject(name, test::modelsDir()));
    return v;
  }();
  return objects;
}

Eigen::AlignedBox3d part(const ObjectModel& o, const std::string& name) {
  const PartRegion* p = o.part(name);
  return p != nullptr ? p->box : Eigen::AlignedBox3d();
}

// Surface area of the triangles whose centroid satisfies `keep`.
template <typename F>
double areaWhere(const TriangleMesh& m, F keep) {
  double a = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d &p0 = m.vertices[t[0]], &p1 = m.vertices[t[1]], &p2 = m.vertices[t[2]];
    if (keep((p0 + p1 + p2) / 3.0)) a += 0.5 * (p1 - p0).cross(p2 - p0).norm();
  }
  return a;
}

TEST(BundledObjects, TheExpectedObjectsAreThere) {
  const std::vector<std::string> names = listObjects(test::modelsDir());
  const std::set<std::string> have(names.begin(), names.end());
  for (const char* n : {"ycb_025_mug", "mujoco_mug", "ycb_035_power_drill", "gazebo_cordless_drill",
                        "gazebo_door_handle"}) {
    EXPECT_EQ(have.count(n), 1u) << n;
  }
  for (const auto& n : shapes::generatedObjectNames()) EXPECT_EQ(have.count(n), 1u) << n;
}

TEST(BundledObjects, EachClassHasOneSourceAndTwoOrMoreTargets) {
  std::map<std::string, std::pair<int, int>> counts;  // class -> (sources, targets)
  for (const auto& o : bundled()) {
    SCOPED_TRACE(o.info.name);
    ASSERT_EQ(kClassParts.count(o.info.objectClass), 1u) << "class " << o.info.objectClass;
    ASSERT_TRUE(o.info.role == "source" || o.info.role == "target") << o.info.role;
    EXPECT_FALSE(o.info.attribution.empty());
    (o.info.role == "source" ? counts[o.info.objectClass].first
                             : counts[o.info.objectClass].second)++;
  }
  for (const auto& [cls, parts] : kClassParts) {
    EXPECT_EQ(counts[cls].first, 1) << cls;
    EXPECT_GE(counts[cls].second, 2) << cls;
  }
}

TEST(BundledObjects, MeshesAreCanonicalAndHandSized) {
  for (const auto& o : bundled()) {
    SCOPED_TRACE(o.info.name);
    const Eigen::AlignedBox3d b = o.mesh.bounds();
    EXPECT_NEAR(b.min().z(), 0.0, 1e-9);
    EXPECT_NEAR(b.center().x(), 0.0, 1e-9);
    EXPECT_NEAR(b.center().y(), 0.0, 1e-9);
    EXPECT_GT(b.sizes().maxCoeff(), 0.08);  // metres, not millimetres or centimetres
    EXPECT_LT(b.sizes().maxCoeff(), 0.30);
  }
}

TEST(BundledObjects, PartBoxesAreNamedAndOnTheMesh) {
  for (const auto& o : bundled()) {
    SCOPED_TRACE(o.info.name);
    for (const auto& name : kClassParts.at(o.info.objectClass))
      EXPECT_NE(o.part(name), nullptr) << name;
    const Eigen::AlignedBox3d b = o.mesh.bounds();
    // The mug opening reaches 3 cm above the rim; nothing else leaves the mesh bounds.
    const Eigen::AlignedBox3d roomy(b.min().array() - 1e-4,
                                    b.max().array() + Eigen::Array3d(1e-4, 1e-4, 0.0301));
    for (const auto& p : o.info.parts) {
      EXPECT_FALSE(p.box.isEmpty()) << p.name;
      EXPECT_TRUE(roomy.contains(p.box)) << p.name;
      EXPECT_FALSE(b.intersection(p.box).isEmpty()) << p.name;
    }
  }
}

TEST(BundledObjects, HeadingsFollowTheClassConventions) {
  for (const auto& o : bundled()) {
    SCOPED_TRACE(o.info.name);
    const std::string& c = o.info.objectClass;
    if (c == "mug") {
      const auto body = part(o, "body"), handle = part(o, "handle"), opening = part(o, "opening");
      EXPECT_GT(handle.center().x(), 0.0);
      EXPECT_GT(handle.center().x(), body.center().x());
      // More surface beyond the body at +x (the handle) than at -x (nothing).
      const double plus =
          areaWhere(o.mesh, [&](const Eigen::Vector3d& p) { return p.x() > body.max().x(); });
      const double minus =
          areaWhere(o.mesh, [&](const Eigen::Vector3d& p) { return p.x() < body.min().x(); });
      EXPECT_GT(plus, 10.0 * minus + 1e-4);
      // The opening is at the top: over the rim.
      EXPECT_NEAR(opening.min().z(), body.max().z() - 0.01, 2e-3);
      EXPECT_LT(opening.sizes().x(), body.sizes().x());
    } else if (c == "drill") {
      const auto battery = part(o, "battery"), grip = part(o, "grip"), body = part(o, "body"),
                 chuck = part(o, "chuck");
      EXPECT_GT(chuck.center().x(), 0.0);
      EXPECT_GT(chuck.center().x(), body.center().x());
      EXPECT_LT(battery.center().z(), grip.center().z());
      EXPECT_LT(grip.center().z(), body.center().z());
      EXPECT_NEAR(battery.min().z(), 0.0, 1e-3);
    } else if (c == "phone") {
      const auto ear = part(o, "earpiece"), mouth = part(o, "mouthpiece"), grip = part(o, "grip");
      EXPECT_GT(ear.center().x(), 0.0);
      EXPECT_LT(mouth.center().x(), 0.0);
      EXPECT_GT(grip.center().x(), mouth.center().x());
      EXPECT_LT(grip.center().x(), ear.center().x());
      // Lying on its back: the cups rise above the grip.
      EXPECT_GT(ear.max().z(), grip.max().z());
      EXPECT_GT(mouth.max().z(), grip.max().z());
      EXPECT_GT(o.mesh.bounds().sizes().x(), 2.0 * o.mesh.bounds().sizes().y());
    } else if (c == "handle") {
      const auto base = part(o, "base"), grip = part(o, "grip"), mid = part(o, "grip_mid");
      EXPECT_NEAR(base.min().z(), 0.0, 1e-3);  // on the door
      EXPECT_GT(grip.min().z(), base.max().z());
      EXPECT_GT(grip.sizes().x(), 2.0 * grip.sizes().y());  // the bar runs along x
      EXPECT_TRUE(grip.contains(mid));
      EXPECT_NEAR(mid.sizes().x(), grip.sizes().x() / 3.0, 1e-3);
      EXPECT_LE(base.center().x(), mid.center().x() + 1e-3);  // a lever's pivot is at -x
    }
  }
}

TEST(BundledObjects, RegeneratingGivesTheCommittedBytes) {
  const std::string tmp = test::tempDir("make-objects");
  ASSERT_EQ(cli::runSemgrasp({"make-objects", "--out", tmp}), 0);
  const fs::path committed = fs::path(test::modelsDir()) / "objects";
  for (const auto& name : shapes::generatedObjectNames()) {
    SCOPED_TRACE(name);
    for (const auto& file :
         {name + ".obj", std::string("object.json"), std::string("ATTRIBUTION.md")}) {
      ASSERT_TRUE(fs::exists(committed / name / file)) << file << ": run scripts/make-objects.sh";
      EXPECT_TRUE(readFileBytes((fs::path(tmp) / name / file).string()) ==
                  readFileBytes((committed / name / file).string()))
          << file << " differs from a fresh `semgrasp make-objects`: regenerate, never hand-edit";
    }
  }
  fs::remove_all(tmp);
}

TEST(BundledObjects, MakeObjectsRejectsAnUnknownName) {
  const std::string tmp = test::tempDir("make-objects-bad");
  EXPECT_NE(cli::runSemgrasp({"make-objects", "--out", tmp, "--only", "no_such_object"}), 0);
  EXPECT_EQ(cli::runSemgrasp({"make-objects", "--out", tmp, "--only", "handle_bar"}), 0);
  EXPECT_TRUE(fs::exists(fs::path(tmp) / "handle_bar" / "object.json"));
  EXPECT_FALSE(fs::exists(fs::path(tmp) / "mug_wide"));
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace semgrasp
