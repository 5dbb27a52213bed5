#pragma once
// The current object's setup: name, class, scale (file units -> metres, with unit presets) and
// upright rotation (roll, pitch, yaw in degrees, plus quick 90-degree turns), with its triangle
// count and canonical size. Apply asks for the mesh to be set up again with these values; Save
// asks for it to be written as an object. Bundled objects are shown read-only.
// Like HandPanel it keeps the exact values it was given, so an unchanged object re-applies to
// the same geometry although the fields show fewer decimals. Setters never emit.
// Child objectNames: nameField, classCombo, scaleField, unitCombo, rollField, pitchField,
// yawField, turnXButton, turnYButton, turnZButton, trianglesLabel, sizeLabel, modeLabel,
// applyButton, saveButton.
#include <Eigen/Core>
#include <QMetaType>
#include <QWidget>
#include <array>

#include "core/mesh/object_setup.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace semgrasp::widgets {

class ObjectPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ObjectPanel(QWidget* parent = nullptr);

  // Shows `object`; editable = false (bundled objects) disables every field and button.
  void setObject(const ObjectModel& object, bool editable);
  bool editable() const { return editable_; }
  ObjectSetup setup() const;

 signals:
  void applyRequested(semgrasp::ObjectSetup setup);
  void saveRequested();  // the host saves the object as last applied (apply first if setup() differs)

 private:
  void onApply();
  void onUnit(int index);
  void onScale(double value);
  void turn(int axis);  // +90 degrees about canonical x, y or z, applied after the current rotation
  void showSetup();     // fields from scale_ and rpy_, without signals
  void updateEnabled();
  void showTasks();     // the chosen class's tasks, as the vocabulary states them

  bool editable_ = false;
  bool hasObject_ = false;
  double scale_ = 1.0;                                 // exact, file units -> metres
  Eigen::Vector3d rpy_ = Eigen::Vector3d::Zero();      // exact, degrees
  QLineEdit* name_ = nullptr;
  QComboBox* class_ = nullptr;
  QDoubleSpinBox* scaleField_ = nullptr;
  QComboBox* unit_ = nullptr;
  std::array<QDoubleSpinBox*, 3> rpyFields_{};
  std::array<QPushButton*, 3> turnButtons_{};
  QLabel* triangles_ = nullptr;
  QLabel* size_ = nullptr;
  QLabel* mode_ = nullptr;
  QLabel* tasks_ = nullptr;
  QPushButton* apply_ = nullptr;
  QPushButton* save_ = nullptr;
};

}  // namespace semgrasp::widgets

Q_DECLARE_METATYPE(semgrasp::ObjectSetup)
