// Setting up a bare mesh as an object (class, scale, upright rotation) and saving it so that
// loadObject reopens the same canonical mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/vocabulary/task_vocabulary.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/object_setup.h"
#include "core/grasp/task_constraints.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
namespace fs = std::filesystem;

// A fresh folder under the build's test output, so a failing run leaves its files to look at.
std::string freshDir(const std::string& name) {
  const fs::path p = fs::path(test::outputDir()) / "object_setup" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

// A box 20 x 100 x 30 mm in millimetres, lying on its side: long along file y, off-centre.
std::string lyingBoxObj(const std::string& dir) {
  const std::string path = dir + "/lying_box.obj";
  saveObj(test::boxMesh({5, 10, -3}, {25, 110, 27}), path);
  return path;
}

ObjectSetup setupOf(const std::string& name, const std::string& cls, double scale, const Eigen::Vector3d& rpy) {
  ObjectSetup s;
  s.name = name;
  s.objectClass = cls;
  s.scale = scale;
  s.rpyDeg = rpy;
  return s;
}

TEST(ObjectSetup, ScaleAndRollStandALyingMeshUp) {
  const std::string mesh = lyingBoxObj(freshDir("stand-up"));
  const ObjectModel o = setUpObject(mesh, setupOf("box", "mug", 0.001, {90, 0, 0}));
  const Eigen::AlignedBox3d b = o.mesh.bounds();
  // Roll 90 turns file y onto z: the 100 mm axis is now vertical, in metres.
  EXPECT_NEAR(b.sizes().x(), 0.020, 1e-12);
  EXPECT_NEAR(b.sizes().y(), 0.030, 1e-12);
  EXPECT_NEAR(b.sizes().z(), 0.100, 1e-12);
  EXPECT_NEAR(b.min().z(), 0.0, 1e-12);
  EXPECT_NEAR(b.center().x(), 0.0, 1e-12);
  EXPECT_NEAR(b.center().y(), 0.0, 1e-12);
  EXPECT_EQ(o.info.name, "box");
  EXPECT_EQ(o.info.objectClass, "mug");
  EXPECT_EQ(o.info.role, "");
  EXPECT_EQ(o.info.attribution, "");
  EXPECT_EQ(o.info.meshPath, mesh);
  EXPECT_EQ(o.info.scale, 0.001);
  EXPECT_TRUE(o.info.parts.empty());
  EXPECT_EQ(o.contentHash(), o.mesh.contentHash());

  // Yaw 90 then turns the file's x (20 mm) onto y; scale 0.01 reads the file as centimetres.
  const Eigen::AlignedBox3d c = setUpObject(mesh, setupOf("box", "", 0.01, {90, 0, 90})).mesh.bounds();
  EXPECT_NEAR(c.sizes().x(), 0.30, 1e-12);
  EXPECT_NEAR(c.sizes().y(), 0.20, 1e-12);
  EXPECT_NEAR(c.sizes().z(), 1.00, 1e-12);
  EXPECT_NEAR(c.min().z(), 0.0, 1e-12);
}

TEST(ObjectSetup, SavedObjectReloadsWithTheSameHash) {
  const std::string dir = freshDir("round-trip");
  const std::string mesh = lyingBoxObj(dir);
  // An odd scale and angles whose rotation is not exactly representable in short decimals.
  const ObjectModel o = setUpObject(mesh, setupOf("my_box-1.0", "handle", 0.0254, {90, -12.5, 33.3}));
  const std::string objects = dir + "/objects";
  saveObject(o, objects);
  const std::string saved = objects + "/my_box-1.0";
  ASSERT_TRUE(fs::exists(saved + "/object.json"));
  ASSERT_TRUE(fs::exists(saved + "/lying_box.obj"));  // the file's own bytes, copied
  EXPECT_EQ(readFileBytes(saved + "/lying_box.obj"), readFileBytes(mesh));

  const ObjectModel back = loadObject(saved, test::modelsDir());
  EXPECT_EQ(back.contentHash(), o.contentHash());
  EXPECT_EQ(back.info.name, "my_box-1.0");
  EXPECT_EQ(back.info.objectClass, "handle");
  EXPECT_EQ(back.info.scale, 0.0254);
  EXPECT_EQ(back.info.rotation, o.info.rotation);  // bitwise: the typed angles were written
  ASSERT_EQ(back.mesh.vertices.size(), o.mesh.vertices.size());
  for (size_t i = 0; i < o.mesh.vertices.size(); ++i) EXPECT_EQ(back.mesh.vertices[i], o.mesh.vertices[i]);

  const auto j = nlohmann::json::parse(readFileBytes(saved + "/object.json"));
  EXPECT_EQ(j["format"], "semgrasp-object");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["mesh"], "lying_box.obj");
  EXPECT_EQ(j["role"], "");
  EXPECT_EQ(j["attribution"], "");
  EXPECT_TRUE(j["parts"].is_object() && j["parts"].empty());
  EXPECT_EQ(j["rotation_rpy_deg"], nlohmann::json({90.0, -12.5, 33.3}));

  // Saving the same object again (say with another class) is fine; a different one is refused.
  saveObject(o, objects);
  const ObjectModel other = setUpObject(mesh, setupOf("my_box-1.0", "handle", 0.001, {0, 0, 0}));
  try {
    saveObject(other, objects);
    FAIL() << "overwrote a different object";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("holds a different object"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(saved), std::string::npos) << e.what();
  }
  EXPECT_EQ(loadObject(saved, test::modelsDir()).contentHash(), o.contentHash());  // untouched
  saveObject(other, objects, /*overwrite=*/true);
  EXPECT_EQ(loadObject(saved, test::modelsDir()).contentHash(), other.contentHash());
}

TEST(ObjectSetup, BundledMeshSetUpByItsMetadataIsTheBundledObject) {
  // A person opening a real object's mesh file and typing its object.json values gets the very
  // object (same hash: maps built on it match); saving a copy keeps its parts and metadata.
  const ObjectModel bundled = loadObject("gazebo_cordless_drill", test::modelsDir());
  const ObjectModel o = setUpObject(test::modelsDir() + "/objects/gazebo_cordless_drill/cordless_drill.stl",
                                    setupOf("gazebo_cordless_drill", "drill", 1.0, {0, 0, -90}));
  EXPECT_EQ(o.contentHash(), bundled.contentHash());
  const std::string dir = freshDir("bundled-copy");
  saveObject(bundled, dir);
  const ObjectModel copy = loadObject(dir + "/gazebo_cordless_drill", test::modelsDir());
  EXPECT_EQ(copy.contentHash(), bundled.contentHash());
  EXPECT_EQ(copy.info.role, bundled.info.role);
  EXPECT_EQ(copy.info.attribution, bundled.info.attribution);
  ASSERT_EQ(copy.info.parts.size(), bundled.info.parts.size());
  for (const PartRegion& p : bundled.info.parts) {
    ASSERT_NE(copy.part(p.name), nullptr) << p.name;
    EXPECT_EQ(copy.part(p.name)->box.min(), p.box.min()) << p.name;
    EXPECT_EQ(copy.part(p.name)->box.max(), p.box.max()) << p.name;
  }
}

TEST(ObjectSetup, SavingRefusesAMeshThatWouldNotReloadTheSame) {
  // A bare mesh off the origin, taken as is: its saved description would re-centre it, so the
  // saved object would not be the same geometry (a map on it could never find it again).
  const std::string dir = freshDir("not-canonical");
  saveObj(test::boxMesh({0.01, 0.02, 0.03}, {0.05, 0.06, 0.07}), dir + "/off.obj");
  const ObjectModel bare = loadObject(dir + "/off.obj", test::modelsDir());
  try {
    saveObject(bare, dir + "/objects");
    FAIL() << "saved an object that reloads differently";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("does not reload as the same mesh"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir + "/objects/off"));  // nothing half-made left behind
}

TEST(ObjectSetup, BadInputsNameTheFileAndTheProblem) {
  const std::string mesh = lyingBoxObj(freshDir("bad"));
  auto expectInvalid = [&](const ObjectSetup& s, const std::string& problem) {
    try {
      setUpObject(mesh, s);
      FAIL() << "no error for " << problem;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(mesh), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expectInvalid(setupOf("b", "", 0.0, {0, 0, 0}), "scale must be a positive finite number");
  expectInvalid(setupOf("b", "", -1.0, {0, 0, 0}), "scale must be a positive finite number");
  expectInvalid(setupOf("b", "", inf, {0, 0, 0}), "scale must be a positive finite number");
  expectInvalid(setupOf("b", "", 1.0, {0, nan, 0}), "rotation (roll, pitch, yaw) must be finite");
  expectInvalid(setupOf("b", "cup", 1.0, {0, 0, 0}), "unknown object class 'cup' (known: mug, phone, handle, drill");
  for (const char* name : {"", "a/b", "..", "my mug", "mug\\1"})
    expectInvalid(setupOf(name, "", 1.0, {0, 0, 0}), "is not a safe directory name");
  try {
    setUpObject(mesh + ".missing.obj", setupOf("b", "", 1.0, {0, 0, 0}));
    FAIL() << "no error for a missing mesh";
  } catch (const FileError& e) {
    EXPECT_EQ(e.path(), mesh + ".missing.obj");
    EXPECT_EQ(e.problem(), "no such file");
  }
}

TEST(ObjectSetup, KnownClassesAreTheOnesWithTasks) {
  ASSERT_FALSE(taskClasses().empty());
  for (const auto& c : taskClasses()) EXPECT_FALSE(tasksOfClass(c).empty()) << c;
  // Every bundled object's class is a known one, so the panel's class list can show it.
  for (const auto& name : listObjects(test::modelsDir())) {
    const std::string cls =
        nlohmann::json::parse(readFileBytes(test::modelsDir() + "/objects/" + name + "/object.json"))["class"];
    EXPECT_NE(std::find(taskClasses().begin(), taskClasses().end(), cls), taskClasses().end())
        << name << ": " << cls;
  }
}

TEST(ObjectSetup, RpyDecompositionInvertsRotationFromRpyDeg) {
  // Typed angles come back exactly as typed, so a saved rotation_rpy_deg reads like the input.
  for (const Eigen::Vector3d& rpy : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(90, 0, 0), Eigen::Vector3d(30, -45, 170),
                                     Eigen::Vector3d(-120, 10, -90), Eigen::Vector3d(0.1234567, 89.5, -179.25)}) {
    EXPECT_EQ(rpyDegFromRotation(rotationFromRpyDeg(rpy)), rpy) << rpy.transpose();
  }
  // Gimbal lock: roll and yaw share an axis; the rotation, not the angles, must come back.
  const Eigen::Matrix3d locked = rotationFromRpyDeg({20, 90, 50});
  EXPECT_LT((rotationFromRpyDeg(rpyDegFromRotation(locked)) - locked).norm(), 1e-9);
}

}  // namespace
}  // namespace semgrasp
