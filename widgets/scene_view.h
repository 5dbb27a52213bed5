#pragma once
// The 3-D view of one grasp scene: the object (with its part regions as coloured outlines), the
// table or door plane z = 0, the Barrett hand posed by a HandState, and the contacts with their
// friction cones. Everything is in the object frame, metres, z up, as in core/.
// Optional drag handles at the wrist (widgets/wrist_handles.h) let a person move and turn it.
#include <QRectF>
#include <memory>
#include <vector>

#include "core/contact/auto_grasp.h"
#include "core/hand/hand_model.h"
#include "core/mesh/object_model.h"
#include "widgets/vtk_gl_widget.h"
#include "widgets/wrist_handles.h"

class vtkActor;
class vtkPolyData;

namespace semgrasp::widgets {

class SceneView : public VtkGlWidget {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  void setObject(const ObjectModel& object);  // replaces the object; camera framed on it
  void clearObject();
  void setHand(std::shared_ptr<const HandModel> hand);
  void setHandState(const HandState& state);  // moves the link actors (and the wrist handles)
  void setHandVisible(bool visible);
  // Contacts as points with friction cones of half-angle atan(mu), pointing into the object.
  void setContacts(const std::vector<Contact>& contacts, double mu);
  void setParts(const std::vector<PartRegion>& parts);  // the part outlines only, camera kept
  void setPartsVisible(bool visible);
  void resetCamera();  // a three-quarter view of the object from the front, +z up
  // Frames what matters, seen from where the camera looks now: the object, the hand (when shown)
  // and the contacts, their bounding sphere just inside the narrower of the two view angles. A
  // resize re-frames them until the person moves the camera.
  void fitView();
  // The hand's links' bounding box projected into the view (widget pixels, y down; empty when no
  // hand is shown): what a person sees of the hand, for checks that it is in the picture.
  QRectF handScreenBounds() const;

  // Wrist drag handles, hidden by default and shown only with a hand set. Arrows move the wrist
  // along its own x (red), y (green) and z (blue, for the Barrett the approach axis towards the
  // palm); rings turn it about those axes through the wrist origin. Shift snaps to 5 mm or 5
  // degrees; Escape during a drag puts the wrist back. A left press off the handles turns the
  // camera as usual. The view never moves the hand itself: its owner answers wristDragged with
  // setHandState. The handles are sized from the object (arrows 3 to 6 cm). While a grasp is
  // shown (setGraspShown) they are quiet (WristHandles::setQuiet): translucent but the hovered
  // one, so they do not hide the grasp. The view only draws them: widgets/scene_interaction.h
  // decides what the mouse and keys mean.
  void setWristHandlesVisible(bool visible);
  // Whether the hand shows a grasp to look at (its owner knows: a hand touching the object while
  // it is posed shows contacts too, and is not one).
  void setGraspShown(bool shown);
  bool wristHandlesVisible() const;
  const WristHandles& wristHandles() const;  // pose, picking and grab points (tests, tooltips)

  int objectTriangles() const { return objectTriangles_; }
  size_t contactCount() const { return contactCount_; }

 signals:
  // While a handle is dragged, on every mouse move: the wrist pose it asks for (object frame,
  // metres, object-from-root-link as HandState::wrist).
  void wristDragged(const Eigen::Isometry3d& wrist);
  void wristDragFinished();  // the button was released (or the drag cancelled with Escape)

 protected:
  void resizeGL(int w, int h) override;  // re-frames the object while the person has not moved the camera

 private:
  void updateWristHandlesVisibility();
  Eigen::AlignedBox3d handBounds() const;  // of the visible links, world frame
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int objectTriangles_ = 0;
  size_t contactCount_ = 0;
};

// A VTK surface of a core mesh (no normals: VTK computes flat shading).
vtkSmartPointer<vtkPolyData> toPolyData(const TriangleMesh& mesh);

}  // namespace semgrasp::widgets
