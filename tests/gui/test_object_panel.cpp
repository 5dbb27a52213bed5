// ObjectPanel on whatever platform the run has (no GL needed): a person sets a mesh file's name,
// class, scale and upright rotation and presses Apply; bundled objects are read-only.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include "core/vocabulary/task_vocabulary.h"
#include "core/mesh/object_setup.h"
#include "tests/support/test_support.h"
#include "widgets/object_panel.h"

namespace semgrasp::widgets {
namespace {

template <class T>
T* child(const QWidget& panel, const char* name) {
  T* w = panel.findChild<T*>(name);
  EXPECT_NE(w, nullptr) << name;
  return w;
}

// A bare mesh as loadObject gives it: 20 x 30 x 100 mm box, named after a file with a space.
ObjectModel bareBox() {
  ObjectModel o;
  o.info.name = "my box";
  o.mesh = test::boxMesh({-0.01, -0.015, 0}, {0.01, 0.015, 0.1});
  return o;
}

// Replaces a spin box's text the way a person does: select all, type, Enter.
void type(QDoubleSpinBox* f, const QString& text) {
  f->setFocus();
  f->selectAll();
  QTest::keyClicks(f, text);
  QTest::keyClick(f, Qt::Key_Return);
}

TEST(ObjectPanel, ShowsTheObjectAndEmitsTheEditedSetup) {
  ObjectPanel panel;
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  panel.setObject(bareBox(), true);
  EXPECT_TRUE(panel.editable());
  EXPECT_EQ(child<QLabel>(panel, "trianglesLabel")->text(), "12");
  EXPECT_EQ(child<QLabel>(panel, "sizeLabel")->text(), "20.0 × 30.0 × 100.0 mm");
  auto* name = child<QLineEdit>(panel, "nameField");
  EXPECT_EQ(name->text(), "my_box");  // made a safe directory name
  auto* cls = child<QComboBox>(panel, "classCombo");
  EXPECT_EQ(cls->currentText(), "(none)");
  EXPECT_EQ(cls->count(), 1 + static_cast<int>(taskClasses().size()));

  name->selectAll();
  QTest::keyClicks(name, "cup/1 x");  // '/' and ' ' are refused by the field
  EXPECT_EQ(name->text(), "cup1x");
  auto* tasks = child<QLabel>(panel, "tasksLabel");
  EXPECT_TRUE(tasks->text().startsWith("none")) << tasks->text().toStdString();
  cls->setCurrentIndex(cls->findText("handle"));  // the tasks as the vocabulary states them
  const QString both = tasks->text();
  EXPECT_EQ(both.count('\n'), 1) << both.toStdString();
  for (const char* t : {"pull-push", "push-sideways"})
    EXPECT_TRUE(both.contains(QString(t) + ": " + QString::fromStdString(findTask(t)->sentence))) << both.toStdString();
  EXPECT_TRUE(both.contains("(parts: grip, grip_mid)")) << both.toStdString();
  cls->setCurrentIndex(cls->findText("mug"));
  EXPECT_EQ(tasks->text(), QString("pour-water: ") + QString::fromStdString(findTask("pour-water")->sentence) + " (parts: opening)");
  // The unit preset sets the scale, and typing a scale picks the preset it matches.
  auto* unit = child<QComboBox>(panel, "unitCombo");
  auto* scale = child<QDoubleSpinBox>(panel, "scaleField");
  EXPECT_EQ(unit->currentText(), "m");
  QTest::keyClick(unit, Qt::Key_Down);  // m -> cm -> mm, as with the arrow keys
  QTest::keyClick(unit, Qt::Key_Down);
  EXPECT_EQ(unit->currentText(), "mm");
  EXPECT_DOUBLE_EQ(scale->value(), 0.001);
  type(scale, "0.0254");
  EXPECT_EQ(unit->currentText(), "inch");
  type(scale, "0.5");
  EXPECT_EQ(unit->currentText(), "custom");
  type(child<QDoubleSpinBox>(panel, "rollField"), "90");
  // Typed but not committed with Enter: Apply still takes it.
  auto* yaw = child<QDoubleSpinBox>(panel, "yawField");
  yaw->setFocus();
  yaw->selectAll();
  QTest::keyClicks(yaw, "-45.5");
  panel.grab().save(QString::fromStdString(test::outputDir() + "/object_panel.png"));  // for a look

  ObjectSetup seen;
  QObject::connect(&panel, &ObjectPanel::applyRequested, [&](const ObjectSetup& s) { seen = s; });
  QSignalSpy spy(&panel, &ObjectPanel::applyRequested);
  QTest::mouseClick(child<QPushButton>(panel, "applyButton"), Qt::LeftButton);
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(seen.name, "cup1x");
  EXPECT_EQ(seen.objectClass, "mug");
  EXPECT_EQ(seen.scale, 0.5);
  EXPECT_EQ(seen.rpyDeg, Eigen::Vector3d(90, 0, -45.5));

  QSignalSpy saveSpy(&panel, &ObjectPanel::saveRequested);
  QTest::mouseClick(child<QPushButton>(panel, "saveButton"), Qt::LeftButton);
  EXPECT_EQ(saveSpy.count(), 1);
  EXPECT_EQ(spy.count(), 1);
}

TEST(ObjectPanel, TurnButtonsStandTheObjectUp) {
  ObjectPanel panel;
  panel.setObject(bareBox(), true);
  // +90 about x, then +90 about y, of the object as shown: R = Ry(90) Rx(90).
  QTest::mouseClick(child<QPushButton>(panel, "turnXButton"), Qt::LeftButton);
  EXPECT_EQ(panel.setup().rpyDeg, Eigen::Vector3d(90, 0, 0));
  EXPECT_DOUBLE_EQ(child<QDoubleSpinBox>(panel, "rollField")->value(), 90.0);
  QTest::mouseClick(child<QPushButton>(panel, "turnYButton"), Qt::LeftButton);
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                                   Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_LT((rotationFromRpyDeg(panel.setup().rpyDeg) - expected).norm(), 1e-9) << panel.setup().rpyDeg.transpose();
  QTest::mouseClick(child<QPushButton>(panel, "turnZButton"), Qt::LeftButton);
  EXPECT_LT((rotationFromRpyDeg(panel.setup().rpyDeg) -
             Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix() * expected)
                .norm(),
            1e-9);
}

TEST(ObjectPanel, KeepsExactValuesAndSettersDoNotEmit) {
  ObjectPanel panel;
  QSignalSpy spy(&panel, &ObjectPanel::applyRequested);
  ObjectModel o = bareBox();
  o.info.name = "odd";
  o.info.objectClass = "drill";
  o.info.scale = 0.00123456789;  // more digits than the field shows
  o.info.rotation = rotationFromRpyDeg({12.3456789, -5, 170});
  panel.setObject(o, true);
  EXPECT_EQ(spy.count(), 0);
  EXPECT_EQ(child<QComboBox>(panel, "classCombo")->currentText(), "drill");
  const ObjectSetup s = panel.setup();
  EXPECT_EQ(s.scale, 0.00123456789);
  EXPECT_EQ(rotationFromRpyDeg(s.rpyDeg), o.info.rotation);  // bitwise: re-applies the same mesh
}

TEST(ObjectPanel, BundledObjectsAreReadOnly) {
  const ObjectModel mug = loadObject("ycb_025_mug", test::modelsDir());
  ObjectPanel panel;
  // Before any object nothing can be edited or applied.
  EXPECT_FALSE(child<QPushButton>(panel, "applyButton")->isEnabled());
  panel.setObject(mug, false);
  EXPECT_FALSE(panel.editable());
  EXPECT_EQ(child<QLineEdit>(panel, "nameField")->text(), "ycb_025_mug");
  EXPECT_EQ(child<QComboBox>(panel, "classCombo")->currentText(), "mug");
  EXPECT_NEAR(child<QDoubleSpinBox>(panel, "scaleField")->value(), mug.info.scale, 1e-7);
  for (const char* name : {"nameField", "classCombo", "scaleField", "unitCombo", "rollField", "pitchField", "yawField",
                           "turnXButton", "turnYButton", "turnZButton", "applyButton", "saveButton"})
    EXPECT_FALSE(child<QWidget>(panel, name)->isEnabled()) << name;
  EXPECT_EQ(child<QLabel>(panel, "modeLabel")->text(), "Bundled object (read-only)");
  QSignalSpy spy(&panel, &ObjectPanel::applyRequested);
  QTest::mouseClick(child<QPushButton>(panel, "applyButton"), Qt::LeftButton);
  EXPECT_EQ(spy.count(), 0);
  // The same panel becomes editable again for a mesh file.
  panel.setObject(bareBox(), true);
  EXPECT_TRUE(child<QWidget>(panel, "scaleField")->isEnabled());
  EXPECT_TRUE(child<QWidget>(panel, "applyButton")->isEnabled());
}

}  // namespace
}  // namespace semgrasp::widgets
