#pragma once
// Controls for one hand state: a slider and a spin box (radians) per DOF, a slider per eigengrasp
// amplitude, the wrist pose as six fields (mm, degrees), Close / Open, and the grasp's quality.
// The panel keeps the exact values it was given, so setDofs/setWrist round-trip through it even
// where a spin box shows fewer decimals. Setters never emit; only a person's edits do.
#include <Eigen/Geometry>
#include <QString>
#include <QWidget>
#include <array>
#include <memory>
#include <vector>

#include "core/hand/hand_model.h"

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;

namespace semgrasp::widgets {

class HandPanel : public QWidget {
  Q_OBJECT

 public:
  // DOF slider positions 0..kDofSteps span [lower, upper]; amplitude slider positions
  // -kEigengraspSteps..kEigengraspSteps span [-1, 1].
  static constexpr int kDofSteps = 1000;
  static constexpr int kEigengraspSteps = 1000;

  explicit HandPanel(std::shared_ptr<const HandModel> hand, QWidget* parent = nullptr);

  Eigen::VectorXd dofs() const { return dofs_; }
  Eigen::Isometry3d wrist() const;
  // Values outside a DOF's limits are clamped; a wrong size or a non-finite value is refused
  // with a qWarning. The eigengrasp sliders move to the amplitudes nearest the new DOFs.
  void setDofs(const Eigen::VectorXd& dofs);
  void setWrist(const Eigen::Isometry3d& wrist);  // non-finite: refused with a qWarning
  // epsilon and volume of the grasp wrench space; reason says why a grasp has none (may be empty).
  void setQuality(double epsilon, double volume, const QString& reason = {});

  // Eigengrasp amplitudes as the sliders show them, each in [-1, 1].
  Eigen::VectorXd amplitudes() const;

  QSlider* dofSlider(int i) const;
  QDoubleSpinBox* dofField(int i) const;
  QSlider* eigengraspSlider(int i) const;
  QDoubleSpinBox* wristField(int i) const;  // 0..5: x, y, z (mm), roll, pitch, yaw (degrees)
  QPushButton* closeButton() const { return close_; }
  QPushButton* openButton() const { return open_; }
  QLabel* qualityLabel() const { return quality_; }

 signals:
  void dofsChanged(const Eigen::VectorXd& dofs);
  void wristChanged(const Eigen::Isometry3d& wrist);
  void closeRequested();
  void openRequested();

 private:
  void onDofSlider(int i, int position);
  void onDofField(int i, double value);
  void onEigengrasp();
  void onWristField(int i, double value);
  void showDofs();        // DOF sliders and fields from dofs_, without signals
  void showAmplitudes();  // eigengrasp sliders from the least-squares fit to dofs_
  double clampDof(int i, double value) const;
  int sliderPosition(int i) const;  // DOF slider position showing dofs_[i]

  std::shared_ptr<const HandModel> hand_;
  Eigen::VectorXd dofs_;
  std::array<double, 6> pose_{};  // x, y, z (m), roll, pitch, yaw (rad): the exact wrist
  std::vector<QSlider*> dofSliders_;
  std::vector<QDoubleSpinBox*> dofFields_;
  std::vector<QSlider*> eigenSliders_;
  std::array<QDoubleSpinBox*, 6> wristFields_{};
  QPushButton* close_ = nullptr;
  QPushButton* open_ = nullptr;
  QLabel* quality_ = nullptr;
};

}  // namespace semgrasp::widgets
