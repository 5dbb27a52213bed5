#pragma once
// What a person's mouse and keys mean in the 3-D view (widgets/scene_view.h), so the view only
// draws. An event filter on the view: it sees each press, move, release, wheel, key, enter and
// leave first and either takes it (a wrist handle drag, widgets/wrist_handles.h) or lets it
// through to the view's VTK interactor, which turns the camera.
//  - A left press on a handle starts a drag; moves then ask for a wrist pose (wristDragged),
//    Shift snapping; the release ends it (wristDragFinished). Other buttons during a drag do nothing.
//  - Escape during a drag puts the wrist back: wristDragged(start), then wristDragFinished.
//  - Without a button held, the handle under the pointer is lit and the cursor an open hand.
//  - A press or wheel off the handles moves the camera: cameraTouched tells the view so that it
//    stops re-framing the object on resize.
// It never moves the hand itself: the view's owner answers wristDragged.
#include <Eigen/Geometry>
#include <QObject>

class QMouseEvent;
class QPointF;

namespace semgrasp::widgets {

class VtkGlWidget;
class WristHandles;

class SceneInteraction : public QObject {
  Q_OBJECT

 public:
  // Filters view's events from now on; both must outlive this object.
  SceneInteraction(VtkGlWidget& view, WristHandles& handles);

  // The handles are about to be hidden: a drag in progress ends (wristDragFinished) and the
  // cursor goes back to the view's own.
  void handlesHiding();

 signals:
  void wristDragged(const Eigen::Isometry3d& wrist);
  void wristDragFinished();
  void cameraTouched();  // a press or wheel the camera answers (not a handle drag)

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  // Each returns true when it took the event (the camera never sees it).
  bool press(QMouseEvent* e);
  bool doubleClick(QMouseEvent* e);
  bool move(QMouseEvent* e);
  bool release(QMouseEvent* e);
  bool escape();
  void enter(const QPointF& p);
  void leave();

  Eigen::Vector2d displayOf(const QPointF& p) const;  // Qt widget position -> VTK display pixels
  bool beginDrag(QMouseEvent* e);
  void hover(const Eigen::Vector2d& display);

  VtkGlWidget& view_;
  WristHandles& handles_;
};

}  // namespace semgrasp::widgets
