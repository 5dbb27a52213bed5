#include "widgets/view_detail.h"

#include <QFontMetricsF>
#include <QMouseEvent>
#include <QPainter>
#include <algorithm>

#include "core/features/feature_chart.h"
#include "core/features/shape_context.h"
#include "core/render/depth_image.h"
#include "core/render/depth_renderer.h"
#include "core/geometry/view_sphere.h"
#include "core/map/map_source.h"
#include "widgets/feature_charts.h"

namespace semgrasp::widgets {
namespace {

constexpr double kMargin = 8.0;  // px around and between the parts

// The core's depth colouring (depthFalseColour), as a QImage.
QImage depthToImage(const DepthImage& d) { return toQImage(depthFalseColour(d)); }

QString grasps(size_t n) {
  return n == 0 ? QString("no grasps") : QString("%1 grasp%2").arg(n).arg(QString(n == 1 ? "" : "s"));
}

}  // namespace

ViewDetail::ViewDetail(QWidget* parent) : QWidget(parent) { setObjectName("viewDetail"); }

ViewDetail::~ViewDetail() = default;

void ViewDetail::clear() {
  map_.reset();
  object_.reset();
  renderer_.reset();
  entry_ = -1;
  chi2_ = -1;
  depth_ = feature_ = QImage();
  chart_ = {};
  featureRect_ = {};
  if (window_) window_->hide();
  caption_.clear();
  error_.clear();
}

bool ViewDetail::setSource(std::shared_ptr<const AffordanceMap> map, std::shared_ptr<const ObjectModel> object) {
  clear();
  update();
  if (!map && !object) return true;
  if (!map || !object) {
    error_ = "a view needs both a map and its source object";
    return false;
  }
  if (const std::string why = notBuiltOn(map->meta, *object); !why.empty()) {
    error_ = QString::fromStdString("the map " + why);
    return false;
  }
  renderer_ = makeEmbreeRenderer(object->mesh);
  map_ = std::move(map);
  object_ = std::move(object);
  return true;
}

bool ViewDetail::showEntry(long entry) {
  update();
  if (!map_) {
    error_ = "no map to show an entry of";
    return false;
  }
  if (entry < 0 || static_cast<size_t>(entry) >= map_->size()) {
    error_ = QString("entry %1 is not in the map (entries 0 to %2)").arg(entry).arg(map_->size() - 1);
    return false;
  }
  const size_t i = static_cast<size_t>(entry);
  const MapEntry& e = map_->entries[i];
  // The map builder's camera exactly, so that the same renderer reproduces the stored feature.
  const DepthImage img = renderer_->render(viewCamera(object_->mesh.bounds(), e.direction, map_->meta.camera));
  const Feature f = shapeContext(img, map_->meta.feature);
  chi2_ = chi2Distance(f.data(), map_->feature(i), map_->featureSize());
  entry_ = entry;
  depth_ = depthToImage(img);
  // The fresh feature as bars, the stored one as ticks on them: they coincide when the map fits its object.
  const Feature stored(map_->feature(i), map_->feature(i) + map_->featureSize());
  chart_ = semgrasp::featureChart(f, map_->meta.feature,
                        {.title = "SHAPE CONTEXT F(D) OF ENTRY " + std::to_string(entry), .marks = &stored, .marksName = "STORED IN THE MAP"});
  feature_ = toQImage(drawBarChart(chart_));
  const QString check = chi2_ <= kFeatureMatchChi2
                            ? QString("feature matches the map (chi2 %1)").arg(chi2_, 0, 'f', 4)
                            : QString("feature differs from the map (chi2 %1 > %2)")
                                  .arg(chi2_, 0, 'f', 4)
                                  .arg(kFeatureMatchChi2);
  caption_ = QString("entry %1: lat %2, lon %3 — %4 — %5")
                 .arg(entry)
                 .arg(e.direction.latDeg, 0, 'g', 6)
                 .arg(e.direction.lonDeg, 0, 'g', 6)
                 .arg(grasps(e.grasps.size()), check);
  error_.clear();
  if (window_ && window_->isVisible()) openFeatureWindow();  // the readable chart follows the selection
  return true;
}

bool ViewDetail::openFeatureWindow() {
  if (entry_ < 0) return false;
  if (!window_) {
    // A window of its own (a child for its lifetime), so the chart opens at its full size
    // whatever room the dock leaves.
    window_ = new FeatureCharts(this);
    window_->setObjectName("featureWindow");
    window_->setWindowFlag(Qt::Window);
  }
  window_->setWindowTitle(QString("Feature of entry %1").arg(entry_));
  window_->setPanels({{.title = caption_, .depth = depth_, .chart = chart_}},
                     QString("Bars: the feature of this view rendered now; ticks: the feature the map stores (chi2 %1).")
                         .arg(chi2_, 0, 'f', 4));
  window_->resize(window_->sizeHint());
  window_->show();
  window_->raise();
  return true;
}

void ViewDetail::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && featureRect_.contains(event->position())) openFeatureWindow();
  QWidget::mouseReleaseEvent(event);
}

void ViewDetail::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  const QFontMetricsF fm(font());
  QRectF text(kMargin, kMargin, width() - 2 * kMargin, fm.height());
  painter.setPen(palette().color(QPalette::WindowText));
  const QString line = entry_ >= 0 ? caption_ : QString("no map entry shown");
  painter.drawText(text, Qt::AlignLeft | Qt::AlignVCenter, fm.elidedText(line, Qt::ElideRight, text.width()));
  if (!error_.isEmpty()) {
    text.translate(0, fm.height());
    painter.setPen(QColor(200, 0, 0));
    painter.drawText(text, Qt::AlignLeft | Qt::AlignVCenter, fm.elidedText(error_, Qt::ElideRight, text.width()));
  }
  if (entry_ < 0) return;
  // Depth view square on the left (pixels kept sharp), the histogram in the rest at its aspect.
  const double top = text.bottom() + kMargin, h = height() - kMargin - top;
  const double side = std::max(0.0, std::min(h, 0.4 * (width() - 3 * kMargin)));
  painter.drawImage(QRectF(kMargin, top, side, side), depth_);
  const QRectF room(2 * kMargin + side, top, width() - 3 * kMargin - side, h);
  const QSizeF fit = QSizeF(feature_.size()).scaled(room.size(), Qt::KeepAspectRatio);
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  featureRect_ = QRectF(room.topLeft(), fit);
  painter.drawImage(featureRect_, feature_);
}

}  // namespace semgrasp::widgets
