#pragma once
// The hand's tactile cells as a flat map: each pad (palm, fingertips) drawn as its real cell grid,
// projected from the hand model onto the pad's plane, all pads at one scale so their sizes compare.
// Cells are grey when untouched and run yellow to red with force. Hover names a cell and its value.
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>
#include <memory>
#include <vector>

#include "core/hand/hand_model.h"

namespace semgrasp::widgets {

class TactilePanel : public QWidget {
  Q_OBJECT

 public:
  explicit TactilePanel(std::shared_ptr<const HandModel> hand, QWidget* parent = nullptr);

  // One reading per cell of the hand, in newtons. A vector of the wrong size or with a non-finite
  // value is refused with a qWarning and the previous readings stay.
  void setReadings(const std::vector<double>& newtons);
  const std::vector<double>& readings() const { return readings_; }
  double reading(int cell) const;  // 0 for an index out of range
  int activeCells() const;         // cells reading more than 0 N

  // Force at which the colour ramp reaches full red; must be positive and finite.
  void setFullScale(double newtons);
  double fullScale() const { return fullScale_; }

  // Geometry in widget coordinates for the current size.
  QRectF cellRect(int cell) const;     // empty for an index out of range
  int cellAt(const QPointF& p) const;  // -1 if p is on no cell
  QString cellText(int cell) const;    // "finger2_tip cell 7: 1.23 N" (cell index within its pad)
  QString statusText() const;          // the line drawn at the bottom: hovered cell or a summary
  int hoveredCell() const { return hovered_; }

  QSize sizeHint() const override { return {480, 200}; }
  QSize minimumSizeHint() const override { return {240, 120}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  // Pixel layout for the current size and font; cheap (96 rects), so computed on every use.
  struct Layout {
    std::vector<QRectF> cells;
    std::vector<QRectF> names;  // where each pad's name goes, above its cells
    QRectF status;
  };
  Layout layout() const;
  void setHovered(int cell, const QPoint& globalPos);

  std::shared_ptr<const HandModel> hand_;
  // Per cell, in metres on its pad's plane (origin the pad's mean cell, +v up); per pad, extent.
  std::vector<QRectF> padCells_;
  std::vector<QRectF> padExtent_;
  std::vector<double> readings_;
  double fullScale_ = 5.0;
  int hovered_ = -1;
};

}  // namespace semgrasp::widgets
