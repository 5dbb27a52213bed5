// The main window's view of step 2 from a sensor's depth frame, over the FrameSession: a window
// asks for the frame and shows it with the cut-out object, the estimate and its neighbours; both
// view spheres mark the estimate; "Plan from this frame" plans with it as plan --depth --yaw does,
// the target turned by the frame's heading (or the yaw the person put in its place).
#include <QDockWidget>
#include <QStatusBar>

#include "app/gui/main_window.h"
#include "widgets/feature_charts.h"
#include "widgets/frame_estimate_window.h"
#include "widgets/frame_inputs.h"
#include "widgets/planning_panel.h"
#include "widgets/view_sphere_3d.h"
#include "widgets/view_sphere_browser.h"

namespace semgrasp::app {

void MainWindow::showFrameWindow() {
  if (!frameWindow_) {
    frameWindow_ = new widgets::FrameEstimateWindow(this);  // a child for its lifetime, a window of its own
    frameWindow_->setWindowFlag(Qt::Window);
    frameWindow_->setWindowTitle("Estimate from a depth image");
    frameWindow_->inputs()->setMethods(FrameSession::methods());
    connect(frameWindow_, &widgets::FrameEstimateWindow::estimateRequested, this, [this] { estimateFromFrame(); });
    connect(frameWindow_, &widgets::FrameEstimateWindow::planRequested, this, [this] { planFromFrame(); });
    showFramePlanEnabled();
  }
  frameWindow_->show();
  frameWindow_->raise();
}

bool MainWindow::estimateFromFrame() {
  showFrameWindow();
  if (!frames_->estimate(frameWindow_->inputs()->source(), doc_->map(), frameWindow_->inputs()->method(), &lastError_)) {
    frameWindow_->showError(lastError_);
    statusBar()->showMessage(lastError_);
    return false;
  }
  frameWindow_->showEstimate(widgets::toQImage(frames_->picture()), frames_->summary(), frames_->map(), frames_->approach(),
                             frames_->headingDeg());
  sphere_->setMarkedDirection(frames_->approach().direction);
  sphere3d_->setMarkedDirection(frames_->approach().direction);
  selectEntry(static_cast<long>(frames_->approach().entry));  // the map's own view of the estimate, in the detail
  showFramePlanEnabled();
  statusBar()->showMessage(QString("step 2 from %1: the object is turned %2° about +z")
                               .arg(frames_->frameName())
                               .arg(frames_->headingDeg(), 0, 'f', 1));
  return true;
}

bool MainWindow::planFromFrame() {
  if (!frames_->hasEstimate()) {
    lastError_ = "estimate from a depth frame first";
    return false;
  }
  if (!plans_->running()) planning_->setYawDeg(frameWindow_ ? frameWindow_->planYawDeg() : frames_->headingDeg());
  startPlanning(planning_->target(), planning_->task(), frames_->planStep());
  if (!plans_->running()) {
    if (frameWindow_) frameWindow_->showError(lastError_);
    return false;
  }
  return true;
}

void MainWindow::showFramePlanEnabled() {
  if (frameWindow_) frameWindow_->setPlanEnabled(frames_->hasEstimate() && !plans_->running());
}

}  // namespace semgrasp::app
