#pragma once
// The map's view sphere in 3-D, around its source object (the paper's Fig. 3): every sampled
// direction a point on a sphere centred on the object's bounding-box centre, small and grey when
// its bag is empty, larger and coloured by label when it holds grasps (the same colours as the 2-D
// disk). The selected entry carries a camera glyph looking at the object; the hand's approach
// direction is a blue ball, a direction estimated from a sensor's frame an orange one. Drag to orbit, scroll to zoom; a click (press and release without a
// drag) on a point selects its entry.
#include <QPointF>
#include <memory>
#include <optional>

#include "core/map/affordance_map.h"
#include "core/mesh/object_model.h"
#include "widgets/vtk_gl_widget.h"

namespace semgrasp::widgets {

class ViewSphere3D : public VtkGlWidget {
  Q_OBJECT

 public:
  explicit ViewSphere3D(QWidget* parent = nullptr);
  ~ViewSphere3D() override;

  // The map and the object it was built on (either may be null). The selection is kept while it
  // is still an entry of the new map.
  void setMap(std::shared_ptr<const AffordanceMap> map, std::shared_ptr<const ObjectModel> source);
  void refresh();  // the bags changed: recolour
  void setSelected(long entry);  // -1 or outside the map: none. Never emits.
  long selected() const { return selected_; }
  // The palm's approach axis (the wrist's z, object frame): marked where the hand comes from.
  void setHandApproach(const Eigen::Vector3d& approachAxis);
  // A direction of the map's object frame to mark (the frame's estimate); nullopt: none. Another
  // map (setMap) takes the mark away.
  void setMarkedDirection(std::optional<ViewDirection> direction);
  std::optional<Eigen::Vector3d> markedPoint() const;  // where its ball is (object frame)

  // Geometry, for tooltips and tests.
  double radius() const { return radius_; }  // metres, from the object's centre
  Eigen::Vector3d pointOf(long entry) const;  // where the entry's point is drawn (object frame)
  Eigen::Vector3d handMarker() const { return handMarker_; }
  // The selected entry's camera glyph as drawn (object frame): its apex, the eye, and the centre of
  // its base, the way it looks. None when no entry is selected.
  struct GlyphAxis {
    Eigen::Vector3d eye, baseCentre;
  };
  std::optional<GlyphAxis> cameraGlyph() const;
  // Widget pixels of an entry's point as the camera sees it; null when it is outside the map or on
  // the far side of the sphere (hidden behind it).
  QPointF entryPosition(long entry) const;
  long entryAt(const QPointF& p) const;  // the nearest front entry within a few pixels, else -1

  QSize sizeHint() const override { return {320, 320}; }
  QSize minimumSizeHint() const override { return {160, 160}; }

 signals:
  void entryClicked(long entry);

 protected:
  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;

 private:
  void rebuild();          // the points and their colours from the map
  void rebuildShell();     // the translucent sphere under the points, over the map's latitudes
  void placeGlyph();       // the selected entry's camera
  void placeMark();        // the marked direction's ball
  void resetCamera();      // the whole sphere from lat 30, lon 240, as the scene view looks

  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::shared_ptr<const AffordanceMap> map_;
  std::shared_ptr<const ObjectModel> source_;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d handMarker_ = Eigen::Vector3d::Zero();
  double radius_ = 0.15;
  long selected_ = -1;
  std::optional<ViewDirection> marked_;
  QPointF pressAt_;
};

}  // namespace semgrasp::widgets
