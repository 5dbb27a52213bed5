#pragma once
// "Estimate from a depth image…", a window of its own: the frame's inputs (FrameInputs), Estimate
// and "Plan from this frame"; then the frame as a person checks it (depth in grey, the pixels the
// cut kept in orange), the estimate in words (where the sensor saw the object from, the approach
// direction in the map's object frame, the heading), the k nearest map entries with their χ², and
// the map's directions seen from above with the estimate marked. "Plan from this frame" plans on
// the target turned by the yaw beside it: the estimate's heading, which the person may change. It
// only shows and asks; its owner reads the frame and plans.
#include <QImage>
#include <QString>
#include <QWidget>
#include <memory>

#include "core/map/affordance_map.h"
#include "core/map/approach_estimator.h"

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace semgrasp::widgets {

class FrameInputs;
class ViewSphereBrowser;

class FrameEstimateWindow : public QWidget {
  Q_OBJECT

 public:
  explicit FrameEstimateWindow(QWidget* parent = nullptr);

  FrameInputs* inputs() const { return inputs_; }
  // An estimate: the frame's picture, its summary, and the estimate on `map` (its neighbours
  // named by their entries' directions; the chosen one marked on the disk), with the object's
  // heading (degrees about +z) as the yaw to plan at. Clears the error.
  void showEstimate(const QImage& picture, const QString& summary, std::shared_ptr<const AffordanceMap> map, const ApproachEstimate& estimate,
                    double headingDeg);
  double planYawDeg() const;  // the yaw "Plan from this frame" plans the target at
  void showError(const QString& error);  // over what is shown, which stays
  QString errorText() const;
  void setPlanEnabled(bool enabled);     // "Plan from this frame": an estimate, and no job running

  QPushButton* estimateButton() const { return estimate_; }
  QPushButton* planButton() const { return plan_; }
  QDoubleSpinBox* planYawBox() const { return planYaw_; }
  QLabel* pictureLabel() const { return picture_; }
  const QImage& picture() const { return image_; }  // the frame as shown, at full size
  QLabel* summary() const { return summary_; }
  QTableWidget* neighbours() const { return neighbours_; }
  ViewSphereBrowser* sphere() const { return sphere_; }

 signals:
  void estimateRequested();  // Estimate, with the inputs complete (else the window says what is missing)
  void planRequested();

 private:
  FrameInputs* inputs_ = nullptr;
  QPushButton* estimate_ = nullptr;
  QPushButton* plan_ = nullptr;
  QDoubleSpinBox* planYaw_ = nullptr;
  QLabel* error_ = nullptr;
  QLabel* picture_ = nullptr;
  QImage image_;
  QLabel* summary_ = nullptr;
  QTableWidget* neighbours_ = nullptr;
  ViewSphereBrowser* sphere_ = nullptr;
};

}  // namespace semgrasp::widgets
