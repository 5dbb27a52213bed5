#include "widgets/hand_panel.h"

#include <QDebug>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/mesh/object_model.h"
#include "widgets/row_table.h"

namespace semgrasp::widgets {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

QDoubleSpinBox* makeField(double lo, double hi, int decimals, double step, const QString& suffix) {
  auto* f = new QDoubleSpinBox;
  f->setRange(lo, hi);
  f->setDecimals(decimals);
  f->setSingleStep(step);
  f->setSuffix(suffix);
  f->setKeyboardTracking(false);  // one change per typed number, not per keystroke
  return f;
}

}  // namespace

HandPanel::HandPanel(std::shared_ptr<const HandModel> hand, QWidget* parent)
    : QWidget(parent), hand_(std::move(hand)) {
  setObjectName("handPanel");
  const auto& dofs = hand_->dofs();
  const int n = static_cast<int>(dofs.size());
  // Start at the eigengrasp origin, where every amplitude slider reads 0.
  dofs_ = hand_->eigengrasps().origin.size() == n ? hand_->eigengrasps().origin
                                                  : Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) dofs_[i] = clampDof(i, dofs_[i]);

  auto* joints = new QGroupBox("Joints");
  auto* jointGrid = new QGridLayout(joints);
  for (int i = 0; i < n; ++i) {
    const QString name = QString::fromStdString(dofs[i].name);
    auto* slider = new QSlider(Qt::Horizontal);
    slider->setRange(0, kDofSteps);
    slider->setObjectName("dofSlider_" + name);
    auto* field = makeField(dofs[i].lower, dofs[i].upper, 4, 0.01, " rad");
    field->setObjectName("dofField_" + name);
    jointGrid->addWidget(new QLabel(name), i, 0);
    jointGrid->addWidget(slider, i, 1);
    jointGrid->addWidget(field, i, 2);
    connect(slider, &QSlider::valueChanged, this, [this, i](int p) { onDofSlider(i, p); });
    connect(field, &QDoubleSpinBox::valueChanged, this, [this, i](double v) { onDofField(i, v); });
    dofSliders_.push_back(slider);
    dofFields_.push_back(field);
  }

  auto* eigen = new QGroupBox("Eigengrasps");
  auto* eigenGrid = new QGridLayout(eigen);
  for (int k = 0; k < static_cast<int>(hand_->eigengrasps().axes.size()); ++k) {
    auto* slider = new QSlider(Qt::Horizontal);
    slider->setRange(-kEigengraspSteps, kEigengraspSteps);
    slider->setObjectName(QString("eigengraspSlider_%1").arg(k));
    eigenGrid->addWidget(new QLabel(QString("eigengrasp %1").arg(k + 1)), k, 0);
    eigenGrid->addWidget(slider, k, 1);
    connect(slider, &QSlider::valueChanged, this, [this] { onEigengrasp(); });
    eigenSliders_.push_back(slider);
  }

  auto* wristBox = new QGroupBox("Wrist (object from hand base)");
  auto* wristGrid = new QGridLayout(wristBox);
  const std::array<const char*, 6> names = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int i = 0; i < 6; ++i) {
    // 1 µm and 1e-4 degree steps: finer than any pose the planner tells apart.
    QDoubleSpinBox* f = i < 3 ? makeField(-10000, 10000, 3, 1.0, " mm")
                              : makeField(i == 4 ? -90 : -180, i == 4 ? 90 : 180, 4, 1.0, " °");
    f->setWrapping(i == 3 || i == 5);
    f->setObjectName(QString("wrist_") + names[i]);
    wristGrid->addWidget(new QLabel(names[i]), i / 3, 2 * (i % 3));
    wristGrid->addWidget(f, i / 3, 2 * (i % 3) + 1);
    connect(f, &QDoubleSpinBox::valueChanged, this, [this, i](double v) { onWristField(i, v); });
    wristFields_[i] = f;
  }

  close_ = new QPushButton("Close");
  close_->setObjectName("closeButton");
  open_ = new QPushButton("Open");
  open_->setObjectName("openButton");
  connect(close_, &QPushButton::clicked, this, &HandPanel::closeRequested);
  connect(open_, &QPushButton::clicked, this, &HandPanel::openRequested);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(close_);
  buttons->addWidget(open_);

  quality_ = new QLabel;
  quality_->setObjectName("qualityLabel");
  quality_->setWordWrap(true);  // a long reason (why epsilon is 0) must not widen the dock
  quality_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  setQuality(std::nan(""), std::nan(""));

  auto* column = new QVBoxLayout(this);
  column->addWidget(joints);
  column->addWidget(eigen);
  column->addWidget(wristBox);
  column->addLayout(buttons);
  column->addWidget(quality_);
  column->addStretch();
  showDofs();
  showAmplitudes();
}

double HandPanel::clampDof(int i, double value) const {
  const HandDof& d = hand_->dofs()[i];
  return std::clamp(value, d.lower, d.upper);
}

int HandPanel::sliderPosition(int i) const {
  const HandDof& d = hand_->dofs()[i];
  return d.upper > d.lower ? qRound((dofs_[i] - d.lower) / (d.upper - d.lower) * kDofSteps) : 0;
}

Eigen::Isometry3d HandPanel::wrist() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose_[0], pose_[1], pose_[2]);
  t.linear() = (Eigen::AngleAxisd(pose_[5], Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pose_[4], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(pose_[3], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

void HandPanel::setDofs(const Eigen::VectorXd& dofs) {
  if (dofs.size() != dofs_.size() || !dofs.allFinite()) {
    qWarning() << "HandPanel: setDofs needs" << dofs_.size() << "finite values; ignored";
    return;
  }
  for (int i = 0; i < dofs.size(); ++i) dofs_[i] = clampDof(i, dofs[i]);
  showDofs();
  showAmplitudes();
}

void HandPanel::setWrist(const Eigen::Isometry3d& wrist) {
  if (!wrist.matrix().allFinite()) {
    qWarning() << "HandPanel: setWrist needs a finite pose; ignored";
    return;
  }
  const Eigen::Vector3d rpy = rpyFromRotation(wrist.linear());  // R = Rz(yaw) Ry(pitch) Rx(roll)
  const Eigen::Vector3d p = wrist.translation();
  pose_ = {p.x(), p.y(), p.z(), rpy.x(), rpy.y(), rpy.z()};
  for (int i = 0; i < 6; ++i) {
    const QSignalBlocker block(wristFields_[i]);
    wristFields_[i]->setValue(i < 3 ? pose_[i] * 1000.0 : pose_[i] / kDeg);
  }
}

void HandPanel::setQuality(double epsilon, double volume, const QString& reason) {
  // ε with the planning table's digits (figureText), so a grasp reads the same in both; the
  // volume is tiny (1e-3 to 1e-6), so it keeps four significant figures.
  const QString eps = std::isfinite(epsilon) ? figureText(epsilon, 4) : QString("–");
  const QString vol = std::isfinite(volume) ? QString::number(volume, 'g', 4) : QString("–");
  QString text = QString("epsilon %1   volume %2").arg(eps, vol);
  if (!reason.isEmpty()) text += "   (" + reason + ")";
  quality_->setText(text);
}

Eigen::VectorXd HandPanel::amplitudes() const {
  Eigen::VectorXd a(static_cast<Eigen::Index>(eigenSliders_.size()));
  for (size_t k = 0; k < eigenSliders_.size(); ++k)
    a[static_cast<Eigen::Index>(k)] = eigenSliders_[k]->value() / double{kEigengraspSteps};
  return a;
}

QSlider* HandPanel::dofSlider(int i) const { return dofSliders_.at(static_cast<size_t>(i)); }
QDoubleSpinBox* HandPanel::dofField(int i) const { return dofFields_.at(static_cast<size_t>(i)); }
QSlider* HandPanel::eigengraspSlider(int i) const {
  return eigenSliders_.at(static_cast<size_t>(i));
}
QDoubleSpinBox* HandPanel::wristField(int i) const {
  return wristFields_.at(static_cast<size_t>(i));
}

void HandPanel::onDofSlider(int i, int position) {
  const HandDof& d = hand_->dofs()[i];
  dofs_[i] = d.lower + (d.upper - d.lower) * position / double{kDofSteps};
  const QSignalBlocker block(dofFields_[i]);
  dofFields_[i]->setValue(dofs_[i]);
  showAmplitudes();
  emit dofsChanged(dofs_);
}

void HandPanel::onDofField(int i, double value) {
  dofs_[i] = clampDof(i, value);
  const QSignalBlocker block(dofSliders_[i]);
  dofSliders_[i]->setValue(sliderPosition(i));
  showAmplitudes();
  emit dofsChanged(dofs_);
}

void HandPanel::onEigengrasp() {
  // The amplitude sliders are the input here; fitting them back to the clamped DOFs would pull
  // the slider out from under the person dragging it.
  const Eigengrasps& e = hand_->eigengrasps();
  const Eigen::VectorXd a = amplitudes();
  Eigen::VectorXd d = e.origin;
  for (size_t k = 0; k < e.axes.size(); ++k) d += a[static_cast<Eigen::Index>(k)] * e.axes[k];
  for (int i = 0; i < d.size(); ++i) dofs_[i] = clampDof(i, d[i]);
  showDofs();
  emit dofsChanged(dofs_);
}

void HandPanel::onWristField(int i, double value) {
  pose_[i] = i < 3 ? value / 1000.0 : value * kDeg;
  emit wristChanged(wrist());
}

void HandPanel::showDofs() {
  for (int i = 0; i < dofs_.size(); ++i) {
    const QSignalBlocker blockSlider(dofSliders_[i]), blockField(dofFields_[i]);
    dofSliders_[i]->setValue(sliderPosition(i));
    dofFields_[i]->setValue(dofs_[i]);
  }
}

void HandPanel::showAmplitudes() {
  const Eigengrasps& e = hand_->eigengrasps();
  if (e.axes.empty()) return;
  Eigen::MatrixXd axes(dofs_.size(), static_cast<Eigen::Index>(e.axes.size()));
  for (size_t k = 0; k < e.axes.size(); ++k) axes.col(static_cast<Eigen::Index>(k)) = e.axes[k];
  const Eigen::VectorXd a = axes.colPivHouseholderQr().solve(dofs_ - e.origin);
  for (size_t k = 0; k < eigenSliders_.size(); ++k) {
    const QSignalBlocker block(eigenSliders_[k]);
    eigenSliders_[k]->setValue(
        qRound(std::clamp(a[static_cast<Eigen::Index>(k)], -1.0, 1.0) * kEigengraspSteps));
  }
}

}  // namespace semgrasp::widgets
