#include "widgets/tactile_panel.h"

#include <QCursor>
#include <QDebug>
#include <QFontMetricsF>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <algorithm>
#include <cmath>

namespace semgrasp::widgets {
namespace {

constexpr double kMargin = 8.0;    // px around everything
constexpr double kPadGap = 16.0;   // px between pads
constexpr double kCellFill = 0.9;  // the sidecar's cells abut; drawn at 90 % at most to stand apart
const QColor kIdle(211, 211, 211);  // 0 N

// A unit vector, or `fallback` when v is too short to have a direction.
Eigen::Vector3d unitOr(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback) {
  return v.norm() > 1e-9 ? Eigen::Vector3d(v.normalized()) : fallback;
}

// One pad's cells in metres on its plane: origin the mean cell, n the mean normal, u the mean
// uAxis made normal to n, v = n x u (drawn upwards). Fingertip cells sit on a curved surface, so
// their own frames differ a little from the pad's.
std::vector<QRectF> padRects(const std::vector<TactileCell>& cells, const TactilePad& pad) {
  if (pad.cellCount <= 0) return {};
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero(),
                  u = Eigen::Vector3d::Zero();
  for (int i = pad.firstCell; i < pad.firstCell + pad.cellCount; ++i) {
    origin += cells[i].centre;
    n += cells[i].normal;
    u += cells[i].uAxis;
  }
  origin /= pad.cellCount;
  n = unitOr(n, cells[pad.firstCell].normal);
  u = unitOr(u - u.dot(n) * n, n.unitOrthogonal());
  const Eigen::Vector3d v = n.cross(u);
  std::vector<QPointF> at;
  for (int i = pad.firstCell; i < pad.firstCell + pad.cellCount; ++i) {
    const Eigen::Vector3d d = cells[i].centre - origin;
    at.emplace_back(d.dot(u), -d.dot(v));  // -v: screen y grows down
  }
  // Each rect is its cell's width x height times a fill factor per axis: kCellFill, or kCellFill
  // of the room left where a neighbour sits closer. Each pair is kept apart along the axis on
  // which it is further apart (relative to its size). The Barrett's outermost fingertip rows are
  // snapped onto the rounded tip and crowd together (2-3 mm apart for 6 mm cells): drawn thin.
  const auto cellOf = [&](size_t k) -> const TactileCell& {
    return cells[pad.firstCell + static_cast<int>(k)];
  };
  std::vector<double> fu(at.size(), kCellFill), fv(at.size(), kCellFill);
  for (size_t a = 0; a < at.size(); ++a)
    for (size_t b = 0; b < a; ++b) {
      const double ru = 2 * std::abs(at[a].x() - at[b].x()) / (cellOf(a).width + cellOf(b).width);
      const double rv = 2 * std::abs(at[a].y() - at[b].y()) / (cellOf(a).height + cellOf(b).height);
      std::vector<double>& f = ru >= rv ? fu : fv;
      f[a] = std::min(f[a], kCellFill * std::max(ru, rv));
      f[b] = std::min(f[b], kCellFill * std::max(ru, rv));
    }
  std::vector<QRectF> out;
  for (size_t k = 0; k < at.size(); ++k) {
    const double w = cellOf(k).width * fu[k], h = cellOf(k).height * fv[k];
    out.emplace_back(at[k].x() - w / 2, at[k].y() - h / 2, w, h);
  }
  return out;
}

}  // namespace

TactilePanel::TactilePanel(std::shared_ptr<const HandModel> hand, QWidget* parent)
    : QWidget(parent), hand_(std::move(hand)) {
  const auto& cells = hand_->tactileCells();
  readings_.assign(cells.size(), 0.0);
  padCells_.resize(cells.size());
  for (const TactilePad& pad : hand_->tactilePads()) {
    QRectF extent;
    const std::vector<QRectF> rects = padRects(cells, pad);
    for (int k = 0; k < pad.cellCount; ++k) {
      padCells_[pad.firstCell + k] = rects[k];
      extent = extent.isNull() ? rects[k] : extent.united(rects[k]);
    }
    padExtent_.push_back(extent);
  }
  setMouseTracking(true);
  setObjectName("tactilePanel");
}

void TactilePanel::setReadings(const std::vector<double>& newtons) {
  if (newtons.size() != readings_.size()) {
    qWarning().nospace() << "TactilePanel: " << newtons.size() << " readings for "
                         << readings_.size() << " cells; ignored";
    return;
  }
  if (!std::all_of(newtons.begin(), newtons.end(), [](double r) { return std::isfinite(r); })) {
    qWarning() << "TactilePanel: a reading is not finite; ignored";
    return;
  }
  readings_ = newtons;
  if (hovered_ >= 0 && QToolTip::isVisible())
    QToolTip::showText(QCursor::pos(), cellText(hovered_), this);
  update();
}

double TactilePanel::reading(int cell) const {
  return cell >= 0 && cell < static_cast<int>(readings_.size()) ? readings_[cell] : 0.0;
}

int TactilePanel::activeCells() const {
  return static_cast<int>(
      std::count_if(readings_.begin(), readings_.end(), [](double r) { return r > 0; }));
}

void TactilePanel::setFullScale(double newtons) {
  if (!(std::isfinite(newtons) && newtons > 0)) {
    qWarning() << "TactilePanel: full scale must be positive and finite, not" << newtons;
    return;
  }
  fullScale_ = newtons;
  update();
}

TactilePanel::Layout TactilePanel::layout() const {
  const QFontMetricsF fm(font());
  const double lineH = fm.height();
  Layout out;
  out.status = QRectF(kMargin, height() - kMargin - lineH, width() - 2 * kMargin, lineH);
  const double top = kMargin + lineH + 2;  // below the pad names
  const double availH = out.status.top() - 4 - top;
  const double availW = width() - 2 * kMargin;
  const auto& pads = hand_->tactilePads();
  std::vector<double> nameW;
  double maxH = 0;
  for (size_t p = 0; p < pads.size(); ++p) {
    nameW.push_back(fm.horizontalAdvance(QString::fromStdString(pads[p].name)));
    maxH = std::max(maxH, padExtent_[p].height());
  }
  // One scale for all pads; each column is as wide as its pad or its name, whichever is wider.
  auto rowWidth = [&](double s) {
    double w = kPadGap * static_cast<double>(pads.size() > 0 ? pads.size() - 1 : 0);
    for (size_t p = 0; p < pads.size(); ++p) w += std::max(padExtent_[p].width() * s, nameW[p]);
    return w;
  };
  double lo = 0, hi = maxH > 0 ? std::max(availH, 0.0) / maxH : 0;
  if (rowWidth(hi) <= availW) lo = hi;
  for (int it = 0; it < 50 && lo < hi;
       ++it) {  // width binds: bisect for the largest scale that fits
    const double mid = (lo + hi) / 2;
    (rowWidth(mid) > availW ? hi : lo) = mid;
  }
  const double s = lo;
  double x = kMargin + std::max(0.0, (availW - rowWidth(s)) / 2);
  out.cells.resize(padCells_.size());
  for (size_t p = 0; p < pads.size(); ++p) {
    const double colW = std::max(padExtent_[p].width() * s, nameW[p]);
    const QPointF corner(x + (colW - padExtent_[p].width() * s) / 2,
                         top + (availH - padExtent_[p].height() * s) / 2);
    for (int i = pads[p].firstCell; i < pads[p].firstCell + pads[p].cellCount; ++i) {
      const QRectF& r = padCells_[i];
      out.cells[i] = QRectF(corner + (r.topLeft() - padExtent_[p].topLeft()) * s, r.size() * s);
    }
    out.names.emplace_back(x, corner.y() - lineH - 2, colW, lineH);
    x += colW + kPadGap;
  }
  return out;
}

QRectF TactilePanel::cellRect(int cell) const {
  if (cell < 0 || cell >= static_cast<int>(padCells_.size())) return {};
  return layout().cells[cell];
}

int TactilePanel::cellAt(const QPointF& p) const {
  const Layout l = layout();
  for (size_t i = 0; i < l.cells.size(); ++i)
    if (l.cells[i].contains(p)) return static_cast<int>(i);
  return -1;
}

QString TactilePanel::cellText(int cell) const {
  if (cell < 0 || cell >= static_cast<int>(readings_.size())) return {};
  const TactilePad& pad = hand_->tactilePads()[hand_->tactileCells()[cell].pad];
  return QString("%1 cell %2: %3 N")
      .arg(QString::fromStdString(pad.name))
      .arg(cell - pad.firstCell)
      .arg(readings_[cell], 0, 'f', 2);
}

QString TactilePanel::statusText() const {
  if (hovered_ >= 0) return cellText(hovered_);
  const int active = activeCells();
  if (active == 0) return QString("no contact (%1 cells)").arg(readings_.size());
  double total = 0, peak = 0;
  for (double r : readings_) {
    if (r <= 0) continue;
    total += r;
    peak = std::max(peak, r);
  }
  return QString("%1 of %2 cells active, peak %3 N, total %4 N")
      .arg(active)
      .arg(readings_.size())
      .arg(peak, 0, 'f', 2)
      .arg(total, 0, 'f', 2);
}

void TactilePanel::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  const Layout l = layout();
  const auto& pads = hand_->tactilePads();
  painter.setPen(palette().color(QPalette::WindowText));
  for (size_t p = 0; p < pads.size(); ++p)
    painter.drawText(l.names[p], Qt::AlignHCenter | Qt::AlignBottom,
                     QString::fromStdString(pads[p].name));
  for (size_t i = 0; i < l.cells.size(); ++i) {
    const double r = readings_[i];
    // Yellow (255, 255, 0) at the least force to red (255, 0, 0) at full scale and beyond.
    const double t = std::clamp(r / fullScale_, 0.0, 1.0);
    painter.setBrush(r > 0 ? QColor(255, qRound(255 * (1 - t)), 0) : kIdle);
    painter.setPen(QPen(QColor(120, 120, 120), 1));
    painter.drawRect(l.cells[i]);
  }
  if (hovered_ >= 0) {
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(palette().color(QPalette::WindowText), 2));
    painter.drawRect(l.cells[hovered_]);
  }
  painter.setPen(palette().color(QPalette::WindowText));
  painter.drawText(
      l.status, Qt::AlignLeft | Qt::AlignVCenter,
      QFontMetricsF(font()).elidedText(statusText(), Qt::ElideRight, l.status.width()));
}

void TactilePanel::setHovered(int cell, const QPoint& globalPos) {
  if (cell >= 0)
    QToolTip::showText(globalPos, cellText(cell), this);
  else if (hovered_ >= 0)
    QToolTip::hideText();
  if (cell != hovered_) {
    hovered_ = cell;
    update();
  }
}

void TactilePanel::mouseMoveEvent(QMouseEvent* event) {
  setHovered(cellAt(event->position()), event->globalPosition().toPoint());
  QWidget::mouseMoveEvent(event);
}

void TactilePanel::leaveEvent(QEvent* event) {
  setHovered(-1, {});
  QWidget::leaveEvent(event);
}

}  // namespace semgrasp::widgets
