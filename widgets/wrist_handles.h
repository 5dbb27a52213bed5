#pragma once
// A translate/rotate gizmo at the hand's wrist frame (HandState::wrist, object frame, metres):
// three arrows along the wrist's +x, +y, +z for translation along them, and three rings about
// them for rotation, coloured x red, y green, z blue. For the Barrett the wrist's +z is the
// approach axis (towards the palm and fingers, see core/hand/hand_model.h); x and y are the
// base link's. The arrows have length size(); the rings lie outside them (radius
// kRingRatio * size()) so that no arrow crosses a ring.
//
// The gizmo is drawn by its own renderer on layer 1 of the scene's render window, sharing the
// scene camera, so it stays visible through the hand and the object. Picking is a vtkCellPicker
// restricted to the six handles. It knows nothing of Qt: positions are VTK display coordinates
// (pixels, y up). During a drag it moves itself; its owner decides what to do with the poses.
//
// Drawn on top, the rings (about 16 cm across at the largest size) would cover a closed grasp's
// palm, fingers and contacts. So the gizmo can be quiet: every handle translucent
// (kQuietOpacity), the grasp showing through, except the hovered or dragged one, which is drawn
// whole so a person sees what they are about to turn. Quiet handles pick as loud ones do.
#include <Eigen/Geometry>
#include <array>

#include <vtkSmartPointer.h>

class vtkActor;
class vtkCallbackCommand;
class vtkCellPicker;
class vtkObject;
class vtkRenderer;

namespace semgrasp::widgets {

class WristHandles {
 public:
  enum class Handle { None = -1, MoveX, MoveY, MoveZ, TurnX, TurnY, TurnZ };
  static constexpr double kRingRatio = 1.35;
  // A quiet handle changes what lies under it by at most a fifth of the colours' difference: the
  // hand shows through, and the faint rings still say where to grab.
  static constexpr double kQuietOpacity = 0.2;

  // Adds the overlay renderer to scene's render window (which must exist); hidden at first.
  explicit WristHandles(vtkRenderer* scene);
  ~WristHandles();
  WristHandles(const WristHandles&) = delete;
  WristHandles& operator=(const WristHandles&) = delete;

  void setVisible(bool visible);
  bool visible() const { return visible_; }
  void setPose(const Eigen::Isometry3d& wrist);
  const Eigen::Isometry3d& pose() const { return pose_; }
  void setSize(double arrowLengthM);
  double size() const { return size_; }
  vtkRenderer* overlay() const { return overlay_; }

  // The handle under a display position (None when hidden or off the handles).
  Handle pick(double x, double y) const;
  // A world point on a handle (the arrow's shaft middle; for a ring, the point at angleRad from
  // the next axis towards the one after: about x from +y towards +z, about y from +z, about z from +x).
  Eigen::Vector3d grabPoint(Handle h, double angleRad = 0.785) const;

  // A drag: begin returns false (and does nothing) off the handles. update returns the new wrist
  // pose for the mouse now at (x, y) and poses the gizmo there; snap rounds to 5 mm or 5 degrees.
  bool beginDrag(double x, double y);
  Eigen::Isometry3d updateDrag(double x, double y, bool snap);
  void endDrag();
  bool dragging() const { return active_ != Handle::None; }
  Handle active() const { return active_; }
  const Eigen::Isometry3d& dragStart() const { return start_; }

  void setHighlight(Handle h);  // the hovered or dragged handle is drawn yellow (and whole when quiet)
  Handle highlight() const { return highlight_; }
  void setQuiet(bool quiet);
  bool quiet() const { return quiet_; }
  double opacity(Handle h) const;  // as drawn now: 1, or kQuietOpacity

 private:
  struct Ray {
    Eigen::Vector3d origin, dir;  // dir unit
  };
  Ray rayAt(double x, double y) const;
  Eigen::Vector2d toDisplay(const Eigen::Vector3d& p) const;
  void rebuild();
  void applyColours();
  static void onSceneStart(vtkObject*, unsigned long, void* self, void*);

  vtkRenderer* scene_;
  vtkSmartPointer<vtkRenderer> overlay_;
  vtkSmartPointer<vtkCellPicker> picker_;
  vtkSmartPointer<vtkCallbackCommand> startCallback_;
  std::array<vtkSmartPointer<vtkActor>, 6> actors_;
  vtkSmartPointer<vtkActor> centre_;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
  double size_ = 0.045;
  bool visible_ = false;
  bool quiet_ = false;
  Handle highlight_ = Handle::None;
  // Drag state: the pose, the handle and what the press hit.
  Handle active_ = Handle::None;
  Eigen::Isometry3d start_ = Eigen::Isometry3d::Identity();
  double startAlong_ = 0.0;                            // translation: axis parameter at the press
  Eigen::Vector3d startRadial_ = Eigen::Vector3d::Zero();  // rotation: grab point - centre
  bool planeMode_ = true;  // rotation: ray/plane angle, or along the screen tangent when edge-on
  Eigen::Vector2d pressDisplay_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d tangentDisplay_ = Eigen::Vector2d::Zero();  // pixels per radian at the press
};

}  // namespace semgrasp::widgets
