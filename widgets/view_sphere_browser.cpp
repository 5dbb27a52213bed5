#include "widgets/view_sphere_browser.h"

#include "widgets/label_colours.h"

#include <QFontMetricsF>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QStringList>
#include <QToolTip>
#include <algorithm>
#include <cmath>

namespace semgrasp::widgets {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kEmptyDot = 2.5;   // px radius of an entry with an empty bag
constexpr double kGraspDot = 5.0;   // px radius of an entry holding grasps
constexpr double kRing = 8.0;       // px radius of the selection ring
constexpr double kPickRadius = 6.0; // px: a press this close to a dot hits it
const QColor kSelected(0, 120, 215);
const QColor kMarked(255, 140, 0);  // the frame picture's orange (core/render/frame_picture.cpp)
constexpr double kMarkArm = 9.0;    // px: half the mark's cross
constexpr double kLabelGap = 3.0;   // px of air between the disk's rim and a longitude label

QString degrees(double d) { return QString::number(d, 'g', 6); }

}  // namespace

ViewSphereBrowser::ViewSphereBrowser(QWidget* parent) : QWidget(parent) {
  setObjectName("viewSphereBrowser");
  QSizePolicy policy(QSizePolicy::Preferred, QSizePolicy::Preferred);
  policy.setHeightForWidth(true);
  setSizePolicy(policy);
}

void ViewSphereBrowser::setMap(std::shared_ptr<const AffordanceMap> map) {
  if (map != map_) marked_.reset();  // a mark is a direction estimated on the map it was set on
  map_ = std::move(map);
  if (!valid(selected_)) selected_ = -1;
  refresh();
}

void ViewSphereBrowser::refresh() {
  withGrasps_ = 0;
  if (map_)
    for (const MapEntry& e : map_->entries) withGrasps_ += e.grasps.empty() ? 0 : 1;
  if (!valid(selected_)) selected_ = -1;  // the map may have shrunk under us
  update();
}

void ViewSphereBrowser::setSelected(long entry) {
  selected_ = valid(entry) ? entry : -1;
  update();
}

void ViewSphereBrowser::setMarkedDirection(std::optional<ViewDirection> direction) {
  marked_ = direction;
  update();
}

QPointF ViewSphereBrowser::markedPosition() const { return marked_ ? project(marked_->latDeg, marked_->lonDeg) : QPointF(); }

bool ViewSphereBrowser::valid(long entry) const {
  return map_ && entry >= 0 && static_cast<size_t>(entry) < map_->size();
}

QPointF ViewSphereBrowser::centre() const { return QRectF(rect()).center(); }

double ViewSphereBrowser::horizonRadius() const {
  // Room for what lies past the horizon: the rim (rimRadius(0) is its reach past the horizon),
  // the gap, the widest longitude label ("315°"), and 2 px to the widget's edge.
  const double margin = rimRadius(0.0) + kLabelGap + QFontMetricsF(font()).horizontalAdvance("315°") + 2;
  return std::max(10.0, std::min(width(), height()) / 2.0 - margin);
}

double ViewSphereBrowser::rimRadius() const { return rimRadius(horizonRadius()); }

// An entry on the horizon (lat 0) is drawn past it: its dot, and when selected its ring with half
// the ring's 2 px pen. That is the disk's edge as a person sees it.
double ViewSphereBrowser::rimRadius(double horizon) { return horizon + kRing + 1.0; }

QRectF ViewSphereBrowser::longitudeLabelRect(int lonDeg) const {
  const QFontMetricsF fm(font());
  const double w = fm.horizontalAdvance(QString("%1°").arg(lonDeg)), h = fm.height(), a = lonDeg * kDeg;
  // Clear of the rim, moved out by the label's half-extent along the spoke.
  const double out = rimRadius() + kLabelGap + 0.5 * (w * std::abs(std::cos(a)) + h * std::abs(std::sin(a)));
  const QPointF c = centre();
  return {c.x() + out * std::cos(a) - w / 2, c.y() - out * std::sin(a) - h / 2, w, h};
}

QPointF ViewSphereBrowser::project(double latDeg, double lonDeg) const {
  // Equidistant: the distance from the centre grows linearly with the angle from the zenith.
  // Directions below the horizon (lat < 0) land outside the outer circle.
  const double rho = horizonRadius() * (90.0 - latDeg) / 90.0;
  const QPointF c = centre();
  return {c.x() + rho * std::cos(lonDeg * kDeg), c.y() - rho * std::sin(lonDeg * kDeg)};
}

QPointF ViewSphereBrowser::entryPosition(long entry) const {
  if (!valid(entry)) return {};
  const ViewDirection& d = map_->entries[static_cast<size_t>(entry)].direction;
  return project(d.latDeg, d.lonDeg);
}

long ViewSphereBrowser::entryAt(const QPointF& p) const {
  if (!map_) return -1;
  long best = -1;
  double bestD2 = kPickRadius * kPickRadius;
  for (size_t i = 0; i < map_->size(); ++i) {
    const QPointF d = entryPosition(static_cast<long>(i)) - p;
    const double d2 = QPointF::dotProduct(d, d);
    if (best < 0 ? d2 <= bestD2 : d2 < bestD2) {  // ties (the pole's entries): the first
      best = static_cast<long>(i);
      bestD2 = d2;
    }
  }
  return best;
}

QString ViewSphereBrowser::entryText(long entry) const {
  if (!valid(entry)) return {};
  const MapEntry& e = map_->entries[static_cast<size_t>(entry)];
  QString text = QString("entry %1: lat %2, lon %3, ")
                     .arg(entry)
                     .arg(degrees(e.direction.latDeg), degrees(e.direction.lonDeg));
  if (e.grasps.empty()) return text + "no grasps";
  QStringList labels;  // distinct, in bag order
  for (const GraspRecord& g : e.grasps)
    if (!labels.contains(QString::fromStdString(g.label))) labels << QString::fromStdString(g.label);
  return text + QString("%1 grasp%2 (%3)")
                    .arg(e.grasps.size())
                    .arg(QString(e.grasps.size() == 1 ? "" : "s"), labels.join(", "));
}

bool ViewSphereBrowser::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    const auto* help = static_cast<QHelpEvent*>(event);
    const long e = entryAt(help->pos());
    if (e >= 0) {
      QToolTip::showText(help->globalPos(), entryText(e), this);
    } else {
      QToolTip::hideText();
      event->ignore();
    }
    return true;
  }
  return QWidget::event(event);
}

void ViewSphereBrowser::mousePressEvent(QMouseEvent* event) {
  const long e = event->button() == Qt::LeftButton ? entryAt(event->position()) : -1;
  if (e < 0) {
    QWidget::mousePressEvent(event);
    return;
  }
  if (e != selected_) {
    setSelected(e);
    emit selectionChanged(e);
  }
  emit entryClicked(e);
}

void ViewSphereBrowser::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), palette().base());
  const QPointF c = centre();
  const double r = horizonRadius();
  QColor grid = palette().color(QPalette::Text);
  grid.setAlpha(60);
  QColor label = palette().color(QPalette::Text);
  label.setAlpha(150);
  const QFontMetricsF fm(font());

  // Latitude rings every 30 degrees (lat 0 is the outer circle); their labels come last, over the dots.
  for (int lat = 0; lat < 90; lat += 30) {
    const double rho = r * (90 - lat) / 90.0;
    painter.setPen(QPen(grid, 1));
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(c, rho, rho);
  }
  // Longitude spokes every 45 degrees, labelled outside the rim.
  for (int lon = 0; lon < 360; lon += 45) {
    painter.setPen(QPen(grid, 1));
    painter.drawLine(c, project(0, lon));
    painter.setPen(label);
    painter.drawText(longitudeLabelRect(lon), Qt::AlignCenter, QString("%1°").arg(lon));
  }

  if (!map_) {
    painter.setPen(label);
    painter.drawText(rect(), Qt::AlignCenter, "no map");
    return;
  }
  // The bottom-left corner is clear of the circle and its labels.
  painter.setPen(label);
  painter.drawText(QRectF(4, height() - 2 * fm.height() - 4, width() / 2.0, 2 * fm.height()),
                   Qt::AlignLeft | Qt::AlignBottom,
                   QString("%1 directions\n%2 with grasps").arg(map_->size()).arg(withGrasps_));
  // Empty bags first so that the entries holding grasps are drawn on top.
  painter.setPen(Qt::NoPen);
  painter.setBrush(kEmptyEntryColour);
  for (size_t i = 0; i < map_->size(); ++i)
    if (map_->entries[i].grasps.empty())
      painter.drawEllipse(entryPosition(static_cast<long>(i)), kEmptyDot, kEmptyDot);
  // Each ring's label just inside it, between two spokes, on a plate of the base colour, over the
  // empty dots and under those with grasps: drawn under all the dots it was hidden, and outside
  // the horizon "lat 0" ran into the "0°" label.
  for (int lat = 0; lat < 90; lat += 30) {
    const QString text = QString("lat %1").arg(lat);
    const double w = fm.horizontalAdvance(text) + 4, h = fm.height();
    // Its centre inside the ring by half the plate's diagonal, so no corner crosses the ring.
    const double rho = r * (90 - lat) / 90.0 - 0.5 * std::hypot(w, h) - 2;
    const QPointF at(c.x() + rho * std::cos(22.5 * kDeg), c.y() - rho * std::sin(22.5 * kDeg));
    const QRectF box(at.x() - w / 2, at.y() - h / 2, w, h);
    QColor plate = palette().color(QPalette::Base);
    plate.setAlpha(200);
    painter.setPen(Qt::NoPen);
    painter.setBrush(plate);
    painter.drawRoundedRect(box, 3, 3);
    painter.setPen(label);
    painter.drawText(box, Qt::AlignCenter, text);
  }
  for (size_t i = 0; i < map_->size(); ++i)
    if (!map_->entries[i].grasps.empty()) {
      const QColor colour = entryColour(*map_, map_->entries[i]);  // by label, as the 3-D sphere
      painter.setPen(QPen(colour.darker(150), 1));
      painter.setBrush(colour);
      painter.drawEllipse(entryPosition(static_cast<long>(i)), kGraspDot, kGraspDot);
    }
  if (selected_ >= 0) {
    painter.setPen(QPen(kSelected, 2));
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(entryPosition(selected_), kRing, kRing);
  }
  if (marked_) {
    const QPointF m = markedPosition();
    painter.setPen(QPen(kMarked, 3, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(m + QPointF(-kMarkArm, -kMarkArm), m + QPointF(kMarkArm, kMarkArm));
    painter.drawLine(m + QPointF(-kMarkArm, kMarkArm), m + QPointF(kMarkArm, -kMarkArm));
    painter.setPen(palette().color(QPalette::Text));  // the word in the text's colour: orange on grey dots does not read
    painter.drawText(m + QPointF(kMarkArm + 2, -kMarkArm), "frame");
  }
}

}  // namespace semgrasp::widgets
