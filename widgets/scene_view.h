#pragma once
// The 3-D view of one grasp scene: the object (with its part regions as coloured outlines), the
// table or door plane z = 0, the Barrett hand posed by a HandState, and the contacts with their
// friction cones. Everything is in the object frame, metres, z up, as in core/.
#include <memory>
#include <vector>

#include "core/contact/auto_grasp.h"
#include "core/hand/hand_model.h"
#include "core/mesh/object_model.h"
#include "widgets/vtk_gl_widget.h"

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
  void setHandState(const HandState& state);  // moves the link actors: no geometry rebuilt
  void setHandVisible(bool visible);
  // Contacts as points with friction cones of half-angle atan(mu), pointing into the object.
  void setContacts(const std::vector<Contact>& contacts, double mu);
  void setPartsVisible(bool visible);
  void resetCamera();  // a three-quarter view of the object from the front, +z up

  int objectTriangles() const { return objectTriangles_; }
  size_t contactCount() const { return contactCount_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int objectTriangles_ = 0;
  size_t contactCount_ = 0;
};

// A VTK surface of a core mesh (no normals: VTK computes flat shading).
vtkSmartPointer<vtkPolyData> toPolyData(const TriangleMesh& mesh);

}  // namespace semgrasp::widgets
