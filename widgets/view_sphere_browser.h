#pragma once
// The map's sampled approach directions seen from above the object: an azimuthal equidistant
// projection of the upper hemisphere (lat 90 at the centre, lat 0 on the outer circle, lon 0 to
// the right, lon 90 up). Each entry is a dot, grey when its bag is empty and a larger dot coloured
// by its label when it holds grasps (widgets/label_colours.h, as the 3-D sphere); the selected
// entry wears a ring; a direction estimated from a sensor's frame, when marked, is an orange cross
// (the frame picture's orange). Hover names an entry; a click selects it.
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>
#include <memory>
#include <optional>

#include "core/map/affordance_map.h"

namespace semgrasp::widgets {

class ViewSphereBrowser : public QWidget {
  Q_OBJECT

 public:
  explicit ViewSphereBrowser(QWidget* parent = nullptr);

  // nullptr clears. The selection is kept while it is still an entry of the new map.
  void setMap(std::shared_ptr<const AffordanceMap> map);
  const std::shared_ptr<const AffordanceMap>& map() const { return map_; }
  void refresh();  // the bags changed (the map is shared, so it may change under us): recount, redraw

  void setSelected(long entry);  // -1 (or any index outside the map): none. Never emits.
  long selected() const { return selected_; }
  // A direction of the map's object frame to mark (the frame's estimate); nullopt: none. Another
  // map (setMap) takes the mark away.
  void setMarkedDirection(std::optional<ViewDirection> direction);
  const std::optional<ViewDirection>& markedDirection() const { return marked_; }
  QPointF markedPosition() const;  // where the mark is drawn; null QPointF when there is none
  int entriesWithGrasps() const { return withGrasps_; }

  // Geometry in widget coordinates for the current size.
  QPointF entryPosition(long entry) const;  // null QPointF for an index outside the map
  long entryAt(const QPointF& p) const;     // nearest entry within a few pixels, else -1
  QPointF centre() const;                   // where lat 90 lies
  double horizonRadius() const;             // pixels from the centre to lat 0
  double rimRadius() const;                 // pixels from the centre to the disk's drawn edge
  QRectF longitudeLabelRect(int lonDeg) const;  // where "lonDeg°" is drawn, outside the rim
  // "entry 123: lat 30, lon 45, 2 grasps (pour-water, ...)", the hover tooltip; empty if invalid.
  QString entryText(long entry) const;

  QSize sizeHint() const override { return {360, 360}; }
  QSize minimumSizeHint() const override { return {160, 160}; }
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int w) const override { return w; }

 signals:
  void entryClicked(long entry);
  void selectionChanged(long entry);

 protected:
  bool event(QEvent* event) override;  // tooltips
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  static double rimRadius(double horizon);
  QPointF project(double latDeg, double lonDeg) const;
  bool valid(long entry) const;

  std::shared_ptr<const AffordanceMap> map_;
  long selected_ = -1;
  std::optional<ViewDirection> marked_;
  int withGrasps_ = 0;
};

}  // namespace semgrasp::widgets
