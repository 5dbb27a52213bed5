// How the app finds and keeps objects, without a window: a bare mesh in millimetres opened in the
// unit that fits, the planning targets of a class (bundled targets, not sources, then the
// person's own), saving one's own object so it is found by name, and the plan session keeping
// those lists and the objects it holds.
#include <QDir>
#include <gtest/gtest.h>

#include "app/session/object_loading.h"
#include "app/session/plan_session.h"
#include "core/mesh/object_setup.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {

TEST(ObjectLoading, ABareMeshInMillimetresOpensInMillimetres) {
  const std::string dir = test::tempDir("object-loading-units");
  const QString box = QString::fromStdString(test::lyingBoxObj(dir));
  EXPECT_THROW(app::loadAnyObject(box.toStdString()), std::exception) << "120 m long: no graspable object in metres";
  const std::optional<app::ScaledMesh> mm = app::loadInOtherUnits(box);
  ASSERT_TRUE(mm.has_value());
  EXPECT_EQ(mm->unit, "millimetres");
  EXPECT_EQ(mm->scale, 0.001);
  EXPECT_EQ(mm->object.info.name, "lying_box");
  // Its longest side, 120 mm (to a micrometre: the mesh is re-centred, not re-scaled, after the unit).
  EXPECT_NEAR(mm->object.mesh.bounds().sizes().maxCoeff(), 0.120, 1e-6);
  EXPECT_FALSE(app::isBundled(mm->object));
  EXPECT_FALSE(app::loadInOtherUnits(QString::fromStdString(dir + "/none.obj")).has_value());
  EXPECT_FALSE(app::loadInOtherUnits(QString::fromStdString(test::modelsDir() + "/objects/mug_wide/object.json")).has_value())
      << "an object.json is no bare mesh";
}

// Set up again (stood upright), a person's own object keeps the part regions drawn on it and its
// attribution, and its mesh turns.
TEST(ObjectLoading, SettingUpAgainKeepsThePartsAndTurnsTheMesh) {
  std::optional<app::ScaledMesh> box = app::loadInOtherUnits(QString::fromStdString(test::lyingBoxObj(test::tempDir("object-loading-setup"))));
  ASSERT_TRUE(box.has_value());
  box->object.info.parts = {PartRegion{"opening", Eigen::AlignedBox3d(Eigen::Vector3d(-0.02, -0.02, 0.1), Eigen::Vector3d(0.02, 0.02, 0.12))}};
  box->object.info.attribution = "drawn by a person";
  const ObjectModel upright = app::setUpAgain(
      box->object, ObjectSetup{.name = "lying_box", .objectClass = "mug", .scale = 0.001, .rpyDeg = Eigen::Vector3d(0.0, -90.0, 0.0)});
  ASSERT_EQ(upright.info.parts.size(), 1u);
  EXPECT_EQ(upright.info.parts[0].name, "opening");
  EXPECT_EQ(upright.info.attribution, "drawn by a person");
  EXPECT_EQ(upright.info.objectClass, "mug");
  // 120 mm along x lying; stood up, its 120 mm is its height (to a micrometre, as above).
  EXPECT_NEAR(box->object.mesh.bounds().sizes().x(), 0.120, 1e-6);
  EXPECT_NEAR(upright.mesh.bounds().sizes().z(), 0.120, 1e-6);
}

TEST(ObjectLoading, TargetsOfAClassAreTheBundledTargetsThenTheOwnObjects) {
  const QStringList mugs = app::listTargetsOfClass("mug");
  EXPECT_TRUE(mugs.contains("mug_wide"));
  EXPECT_FALSE(mugs.contains("ycb_025_mug")) << "a source is no target";
  EXPECT_FALSE(mugs.contains("handle_lever")) << "another class";
  EXPECT_TRUE(app::isBundled(app::loadAnyObject("mug_wide")));
  // A person's own mug (saved where the app looks for objects by name) is offered too, after a
  // plan session forgets what it listed.
  app::PlanSession plans(test::barrett());
  const int before = static_cast<int>(plans.targetsOfClass("mug").size());
  ObjectModel mine = loadObject(test::folderMugTarget(test::tempDir("object-loading-own")), test::modelsDir());
  const ObjectModel saved = app::saveAndReload(mine, QString::fromStdString(userModelsDir()));
  EXPECT_EQ(saved.info.name, "my_mug");
  EXPECT_EQ(saved.contentHash(), mine.contentHash()) << "the saved copy is the same object";
  EXPECT_TRUE(app::sameObject(&saved, &mine));
  EXPECT_FALSE(app::isBundled(saved));
  EXPECT_EQ(plans.targetsOfClass("mug").size(), static_cast<size_t>(before)) << "listed once per class";
  plans.forgetTargets();
  EXPECT_TRUE(plans.targetsOfClass("mug").contains("my_mug"));
  EXPECT_EQ(plans.targetsOfClass("mug").size(), static_cast<size_t>(before + 1));
  EXPECT_EQ(app::saveAndReload(mine, QString::fromStdString(userModelsDir())).contentHash(), mine.contentHash()) << "saved again: the same";
  std::optional<app::ScaledMesh> box = app::loadInOtherUnits(QString::fromStdString(test::lyingBoxObj(test::tempDir("object-loading-box"))));
  ASSERT_TRUE(box.has_value());
  box->object.info.name = "my_mug";
  EXPECT_THROW(app::saveAndReload(box->object, QString::fromStdString(userModelsDir())), std::exception)
      << "another object under a name that is taken";
  QDir(QString::fromStdString(userModelsDir() + "/objects/my_mug")).removeRecursively();
}

TEST(ObjectLoading, APlanSessionHandsBackTheObjectsItHoldsByNameAndContent) {
  app::PlanSession plans(test::barrett());
  QString error;
  ASSERT_TRUE(plans.openTarget(QString::fromStdString(test::bareMugScan(test::tempDir("object-loading-held"))), nullptr, &error));
  const auto& scan = plans.target();
  EXPECT_EQ(plans.heldObject("my_scan", scan->contentHash()), scan);
  EXPECT_EQ(plans.heldObject("my_scan", "another hash"), nullptr);
  EXPECT_EQ(plans.heldObject("mug_wide", scan->contentHash()), nullptr);
}

}  // namespace
}  // namespace semgrasp
