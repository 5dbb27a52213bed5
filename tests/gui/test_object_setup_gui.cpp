// A person's own mesh in the main window: open a mesh file drawn lying down in millimetres (it
// opens as millimetres), say in the object panel that it is a mug turned upright; apply; save it as an object; find
// it by name and as a planning target of the mug map. Bundled objects cannot be changed.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QTest>
#include <fstream>

#include "app/gui/main_window.h"
#include "tests/gui/gui_support.h"
#include "tests/support/test_support.h"
#include "widgets/object_panel.h"
#include "widgets/planning_panel.h"

namespace semgrasp {
namespace {

using test::barrett;

// A 120 x 40 x 40 mm box along x: a "mug" drawn lying on its side, in millimetres.
std::string lyingBoxObj(const std::string& dir) {
  const std::string path = dir + "/lying_box.obj";
  std::ofstream f(path);
  for (int i = 0; i < 8; ++i) f << "v " << (i & 1 ? 120 : 0) << ' ' << (i & 2 ? 40 : 0) << ' ' << (i & 4 ? 40 : 0) << '\n';
  const int q[6][4] = {{1, 3, 4, 2}, {5, 6, 8, 7}, {1, 2, 6, 5}, {3, 7, 8, 4}, {1, 5, 7, 3}, {2, 4, 8, 6}};
  for (const auto& v : q) f << "f " << v[0] << ' ' << v[1] << ' ' << v[2] << "\nf " << v[0] << ' ' << v[2] << ' ' << v[3] << '\n';
  return path;
}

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
  const std::string mesh = lyingBoxObj(test::tempDir("gui-object-setup"));
  ASSERT_TRUE(w.openObject(QString::fromStdString(mesh), true)) << w.lastError().toStdString();
  widgets::ObjectPanel* panel = w.objectPanel();
  ASSERT_TRUE(panel->editable()) << "a bare mesh can be set up";
  EXPECT_DOUBLE_EQ(panel->setup().scale, 0.001) << "120 m across is not metres: opened as millimetres";
  EXPECT_NEAR(w.object()->mesh.bounds().sizes().x(), 0.120, 1e-9);
  // As a person: name, class, unit, a quarter turn about y (x, the long axis, goes to z), Apply.
  auto* name = child<QLineEdit>(panel, "nameField");
  name->selectAll();
  QTest::keyClicks(name, "my_box_mug");
  child<QComboBox>(panel, "classCombo")->setCurrentText("mug");
  child<QDoubleSpinBox>(panel, "pitchField")->setValue(90.0);
  QTest::mouseClick(child<QPushButton>(panel, "applyButton"), Qt::LeftButton);
  ASSERT_NE(w.object(), nullptr);
  EXPECT_EQ(w.object()->info.name, "my_box_mug");
  EXPECT_EQ(w.object()->info.objectClass, "mug");
  const Eigen::AlignedBox3d box = w.object()->mesh.bounds();
  EXPECT_NEAR(box.sizes().z(), 0.120, 1e-9) << "stood up, in metres";
  EXPECT_NEAR(box.sizes().x(), 0.040, 1e-9);
  EXPECT_NEAR(box.min().z(), 0.0, 1e-12) << "resting on the table";
  // A bad value is refused with the file's name; the object stays as it was.
  ObjectSetup bad = panel->setup();
  bad.scale = 0.0;
  EXPECT_FALSE(w.applyObjectSetup(bad));
  EXPECT_TRUE(w.lastError().contains("lying_box.obj")) << w.lastError().toStdString();
  EXPECT_NEAR(w.object()->mesh.bounds().sizes().z(), 0.120, 1e-9);
  // Saved among the person's objects: reopened by name, offered as a target of the mug map.
  ASSERT_TRUE(w.saveObjectTo(app::MainWindow::userModelsDir())) << w.lastError().toStdString();
  EXPECT_TRUE(QFile::exists(app::MainWindow::userModelsDir() + "/objects/my_box_mug/object.json"));
  const std::string hash = w.object()->contentHash;
  ASSERT_TRUE(w.openObject("ycb_025_mug", true));
  EXPECT_FALSE(w.objectPanel()->editable()) << "bundled objects are as their object.json says";
  ASSERT_TRUE(w.openObject("my_box_mug", true)) << w.lastError().toStdString();
  EXPECT_EQ(w.object()->contentHash, hash);
  test::mugMapWithExemplar(w, "object-setup");
  EXPECT_GE(w.planningPanel()->targetBox()->findText("my_box_mug"), 0) << "the person's own mug is a planning target";
  // The map's source cannot be set up again under it.
  EXPECT_FALSE(w.applyObjectSetup(ObjectSetup{"ycb_025_mug", "mug", 2.0, Eigen::Vector3d::Zero()}));
  EXPECT_TRUE(w.lastError().contains("source of the open map")) << w.lastError().toStdString();
}

}  // namespace
}  // namespace semgrasp
