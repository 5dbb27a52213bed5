#include "widgets/object_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <cmath>
#include <initializer_list>

#include "core/vocabulary/task_vocabulary.h"

namespace semgrasp::widgets {
namespace {

struct Unit {
  const char* label;
  double metres;  // per file unit
};
// Index 0 is "custom": whatever the scale field holds when it matches no preset.
constexpr std::array<Unit, 5> kUnits = {{{"custom", 0}, {"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"inch", 0.0254}}};

int unitIndex(double scale) {
  for (int i = 1; i < static_cast<int>(kUnits.size()); ++i)
    if (std::abs(scale - kUnits[static_cast<size_t>(i)].metres) <= 1e-12 * kUnits[static_cast<size_t>(i)].metres) return i;
  return 0;
}

QDoubleSpinBox* makeField(double lo, double hi, int decimals, const QString& suffix, const QString& name) {
  auto* f = new QDoubleSpinBox;
  f->setRange(lo, hi);
  f->setDecimals(decimals);
  f->setSuffix(suffix);
  f->setKeyboardTracking(false);  // one change per typed number, not per keystroke
  f->setObjectName(name);
  return f;
}

QPushButton* makeButton(const QString& text, const QString& name) {
  auto* b = new QPushButton(text);
  b->setObjectName(name);
  return b;
}

}  // namespace

ObjectPanel::ObjectPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("objectPanel");
  name_ = new QLineEdit;
  name_->setObjectName("nameField");
  // Only names that are safe as a directory of their own (isSafeObjectName).
  name_->setValidator(new QRegularExpressionValidator(QRegularExpression("[A-Za-z0-9_.-]{1,200}"), name_));
  class_ = new QComboBox;
  class_->setObjectName("classCombo");
  class_->addItem("(none)", QString());
  for (const auto& c : taskClasses()) class_->addItem(QString::fromStdString(c), QString::fromStdString(c));

  scaleField_ = makeField(1e-6, 1000.0, 7, " m per unit", "scaleField");
  scaleField_->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
  unit_ = new QComboBox;
  unit_->setObjectName("unitCombo");
  for (const Unit& u : kUnits) unit_->addItem(u.label);
  auto* scaleRow = new QHBoxLayout;
  scaleRow->addWidget(scaleField_, 1);
  scaleRow->addWidget(unit_);

  auto* upright = new QGroupBox("Upright rotation (file axes → canonical)");
  auto* grid = new QGridLayout(upright);
  const std::array<const char*, 3> names = {"roll", "pitch", "yaw"};
  const std::array<const char*, 3> axes = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<size_t>(i);
    rpyFields_[k] = makeField(-180, 180, 3, " °", QString(names[k]) + "Field");
    rpyFields_[k]->setWrapping(true);
    grid->addWidget(new QLabel(names[k]), 0, 2 * i);
    grid->addWidget(rpyFields_[k], 0, 2 * i + 1);
    connect(rpyFields_[k], &QDoubleSpinBox::valueChanged, this, [this, i](double v) { rpy_[i] = v; });
    turnButtons_[k] = makeButton(QString("+90° about %1").arg(axes[k]), QString("turn%1Button").arg(QChar(axes[k][0]).toUpper()));
    turnButtons_[k]->setToolTip(QString("Turn the object as shown by 90° about the canonical %1 axis").arg(axes[k]));
    grid->addWidget(turnButtons_[k], 1, 2 * i, 1, 2);
    connect(turnButtons_[k], &QPushButton::clicked, this, [this, i] { turn(i); });
  }

  triangles_ = new QLabel;
  triangles_->setObjectName("trianglesLabel");
  size_ = new QLabel;
  size_->setObjectName("sizeLabel");
  mode_ = new QLabel("No object");
  mode_->setObjectName("modeLabel");
  mode_->setWordWrap(true);
  tasks_ = new QLabel;
  tasks_->setObjectName("tasksLabel");
  tasks_->setWordWrap(true);
  tasks_->setTextFormat(Qt::PlainText);

  auto* form = new QFormLayout;
  form->addRow("Name", name_);
  form->addRow("Class", class_);
  form->addRow("Scale", scaleRow);
  form->addRow("Triangles", triangles_);
  form->addRow("Size", size_);
  form->addRow("Tasks", tasks_);

  apply_ = makeButton("Apply", "applyButton");
  save_ = makeButton("Save as object…", "saveButton");
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(apply_);
  buttons->addWidget(save_);

  auto* column = new QVBoxLayout(this);
  column->addWidget(mode_);
  column->addLayout(form);
  column->addWidget(upright);
  column->addLayout(buttons);
  column->addStretch();

  connect(scaleField_, &QDoubleSpinBox::valueChanged, this, &ObjectPanel::onScale);
  connect(unit_, &QComboBox::activated, this, &ObjectPanel::onUnit);
  connect(name_, &QLineEdit::textChanged, this, [this] { updateEnabled(); });
  connect(class_, &QComboBox::currentIndexChanged, this, [this] { showTasks(); });
  connect(apply_, &QPushButton::clicked, this, &ObjectPanel::onApply);
  connect(save_, &QPushButton::clicked, this, &ObjectPanel::saveRequested);
  showSetup();
  showTasks();
  updateEnabled();
}

void ObjectPanel::showTasks() {
  QStringList lines;
  for (const TaskEntry& e : taskVocabulary()) {
    if (e.objectClass != class_->currentData().toString().toStdString()) continue;
    QString parts;
    for (const auto& p : e.parts) parts += (parts.isEmpty() ? "" : ", ") + QString::fromStdString(p);
    lines << QString("%1: %2 (parts: %3)").arg(QString::fromStdString(e.task), QString::fromStdString(e.sentence), parts);
  }
  tasks_->setText(lines.isEmpty() ? QString("none: grasps take free-form labels, checked for stability only") : lines.join("\n"));
}

void ObjectPanel::setObject(const ObjectModel& object, bool editable) {
  const ObjectInfo& info = object.info;
  hasObject_ = true;
  editable_ = editable;
  scale_ = info.scale;
  rpy_ = rpyDegFromRotation(info.rotation);
  {
    const QSignalBlocker blockName(name_), blockClass(class_);
    QString name = QString::fromStdString(info.name);
    // A mesh file's stem may hold spaces and the like: offer the nearest safe directory name.
    if (editable) name.replace(QRegularExpression("[^A-Za-z0-9_.-]"), "_");
    name_->setText(name);
    const QString cls = QString::fromStdString(info.objectClass);
    if (class_->findData(cls) < 0) class_->addItem(cls, cls);  // shown as it is, though unknown
    class_->setCurrentIndex(class_->findData(cls));
  }
  showSetup();
  showTasks();
  triangles_->setText(QString::number(object.mesh.triangles.size()));
  const Eigen::Vector3d s = object.mesh.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(object.mesh.bounds().sizes() * 1000.0);
  size_->setText(QString("%1 × %2 × %3 mm").arg(s.x(), 0, 'f', 1).arg(s.y(), 0, 'f', 1).arg(s.z(), 0, 'f', 1));
  mode_->setText(editable ? "Mesh file: set its class, scale and upright rotation, then Apply"
                          : "Bundled object (read-only)");
  updateEnabled();
}

ObjectSetup ObjectPanel::setup() const {
  ObjectSetup s;
  s.name = name_->text().toStdString();
  s.objectClass = class_->currentData().toString().toStdString();
  s.scale = scale_;
  s.rpyDeg = rpy_;
  return s;
}

void ObjectPanel::onApply() {
  // Text typed but not yet committed (no Enter) counts: take it before reading the values.
  scaleField_->interpretText();
  for (auto* f : rpyFields_) f->interpretText();
  emit applyRequested(setup());
}

void ObjectPanel::onUnit(int index) {
  if (index > 0) scaleField_->setValue(kUnits[static_cast<size_t>(index)].metres);  // onScale follows
}

void ObjectPanel::onScale(double value) {
  scale_ = value;
  const QSignalBlocker block(unit_);
  unit_->setCurrentIndex(unitIndex(value));
}

void ObjectPanel::turn(int axis) {
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::Unit(axis)).toRotationMatrix() * rotationFromRpyDeg(rpy_);
  // Round off the last bits of the product: 90-degree turns of typed angles stay readable.
  rpy_ = ((rpyDegFromRotation(r) * 1e9).array().round() / 1e9).matrix() + Eigen::Vector3d::Zero();  // no -0
  showSetup();
}

void ObjectPanel::showSetup() {
  const QSignalBlocker blockScale(scaleField_), blockUnit(unit_);
  scaleField_->setValue(scale_);
  unit_->setCurrentIndex(unitIndex(scale_));
  for (size_t i = 0; i < 3; ++i) {
    const QSignalBlocker block(rpyFields_[i]);
    rpyFields_[i]->setValue(rpy_[static_cast<Eigen::Index>(i)]);
  }
}

void ObjectPanel::updateEnabled() {
  const bool edit = hasObject_ && editable_;
  for (QWidget* w : std::initializer_list<QWidget*>{name_, class_, scaleField_, unit_}) w->setEnabled(edit);
  for (auto* f : rpyFields_) f->setEnabled(edit);
  for (auto* b : turnButtons_) b->setEnabled(edit);
  const bool named = name_->hasAcceptableInput() && name_->text() != "." && name_->text() != "..";
  apply_->setEnabled(edit && named);
  save_->setEnabled(edit && named);
}

}  // namespace semgrasp::widgets
