// A person's own mesh in the main window: open a mesh file drawn lying down in millimetres (it
// opens as millimetres), say in the object panel that it is a mug turned upright, apply, draw
// its opening as a part region, save it as an object, and find it by name and as a planning
// target of the mug map. Bundled objects cannot be changed.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QTest>

#include "app/gui/main_window.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/object_panel.h"
#include "widgets/parts_editor.h"
#include "widgets/planning_panel.h"

namespace semgrasp {
namespace {

using test::barrett;

template <class T>
T* child(QWidget* w, const char* name) {
  T* c = w->findChild<T*>(name);
  EXPECT_NE(c, nullptr) << name;
  return c;
}

TEST(ObjectSetupGui, SetUpAMeshSaveItAndPlanOnIt) {
  SEMGRASP_NEED_GL_PLATFORM();
  app::MainWindow w(barrett());
  w.show();
  const std::string mesh = test::lyingBoxObj(test::tempDir("gui-object-setup"));
  ASSERT_TRUE(w.openObject(QString::fromStdString(mesh), true)) << w.lastError().toStdString();
  widgets::ObjectPanel* panel = w.objectPanel();
  ASSERT_TRUE(panel->editable()) << "a bare mesh can be set up";
  EXPECT_DOUBLE_EQ(panel->setup().scale, 0.001) << "120 m across is not metres: opened as millimetres";
  EXPECT_NEAR(w.session()->object()->mesh.bounds().sizes().x(), 0.120, 1e-9);
  // As a person: name, class, unit, a quarter turn about y (x, the long axis, goes to z), Apply.
  auto* name = child<QLineEdit>(panel, "nameField");
  name->selectAll();
  QTest::keyClicks(name, "my_box_mug");
  child<QComboBox>(panel, "classCombo")->setCurrentText("mug");
  child<QDoubleSpinBox>(panel, "pitchField")->setValue(90.0);
  QTest::mouseClick(child<QPushButton>(panel, "applyButton"), Qt::LeftButton);
  ASSERT_NE(w.session()->object(), nullptr);
  EXPECT_EQ(w.session()->object()->info.name, "my_box_mug");
  EXPECT_EQ(w.session()->object()->info.objectClass, "mug");
  const Eigen::AlignedBox3d box = w.session()->object()->mesh.bounds();
  EXPECT_NEAR(box.sizes().z(), 0.120, 1e-9) << "stood up, in metres";
  EXPECT_NEAR(box.sizes().x(), 0.040, 1e-9);
  EXPECT_NEAR(box.min().z(), 0.0, 1e-12) << "resting on the table";
  // A bad value is refused with the file's name; the object stays as it was.
  ObjectSetup bad = panel->setup();
  bad.scale = 0.0;
  EXPECT_FALSE(w.applyObjectSetup(bad));
  EXPECT_TRUE(w.lastError().contains("lying_box.obj")) << w.lastError().toStdString();
  EXPECT_NEAR(w.session()->object()->mesh.bounds().sizes().z(), 0.120, 1e-9);
  // Its opening drawn as a part (the pour-water constraint looks it up by name), kept by Save.
  const Eigen::AlignedBox3d top(Eigen::Vector3d(-0.02, -0.02, 0.11), Eigen::Vector3d(0.02, 0.02, 0.14));
  w.partsEditor()->addPart("opening", top);
  ASSERT_EQ(w.session()->object()->info.parts.size(), 1u);
  EXPECT_EQ(w.session()->object()->info.parts[0].name, "opening");
  // Saved among the person's objects: reopened by name, offered as a target of the mug map.
  ASSERT_TRUE(w.saveObjectTo(QString::fromStdString(userModelsDir()))) << w.lastError().toStdString();
  EXPECT_TRUE(QFile::exists(QString::fromStdString(userModelsDir()) + "/objects/my_box_mug/object.json"));
  const std::string hash = w.session()->object()->contentHash();
  ASSERT_TRUE(w.openObject("ycb_025_mug", true));
  EXPECT_FALSE(w.objectPanel()->editable()) << "bundled objects are as their object.json says";
  EXPECT_FALSE(w.setObjectParts({}));
  ASSERT_TRUE(w.openObject("my_box_mug", true)) << w.lastError().toStdString();
  EXPECT_EQ(w.session()->object()->contentHash(), hash);
  ASSERT_NE(w.session()->object()->part("opening"), nullptr) << "the part came back with the object";
  EXPECT_TRUE(w.session()->object()->part("opening")->box.isApprox(top, 1e-12));
  test::mugMapWithExemplar(w, "object-setup");
  EXPECT_GE(w.planningPanel()->targetBox()->findText("my_box_mug"), 0) << "the person's own mug is a planning target";
  // The map's source cannot be set up again under it.
  EXPECT_FALSE(w.applyObjectSetup(ObjectSetup{"ycb_025_mug", "mug", 2.0, Eigen::Vector3d::Zero()}));
  EXPECT_TRUE(w.lastError().contains("source of the open map")) << w.lastError().toStdString();
}

}  // namespace
}  // namespace semgrasp
