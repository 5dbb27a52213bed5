#include "widgets/view_detail.h"

#include <QFontMetricsF>
#include <QPainter>
#include <algorithm>

#include "core/features/shape_context.h"
#include "core/render/depth_image.h"
#include "core/render/depth_renderer.h"
#include "core/geometry/view_sphere.h"

namespace semgrasp::widgets {
namespace {

constexpr double kMargin = 8.0;  // px around and between the parts
const QColor kBar(52, 101, 164);  // as core's bar chart

// The core's depth colouring (depthFalseColour), as a QImage.
QImage depthToImage(const DepthImage& d) {
  const RgbImage rgb = depthFalseColour(d);
  return QImage(rgb.data(), rgb.width(), rgb.height(), 3 * rgb.width(), QImage::Format_RGB888)
      .convertToFormat(QImage::Format_RGB32);
}

// The fresh feature as bars, the map's stored value of each bin as a black tick on it (they
// coincide when the map fits its object), the d bins as alternating bands.
QImage featureChart(const Feature& fresh, const float* stored, const ShapeContextParams& p) {
  const int n = p.size(), perD = p.binsAlpha * p.binsBeta;
  const int left = 10, top = 26, plotW = 2 * n, plotH = 160, bottom = 22;
  QImage out(left * 2 + plotW, top + plotH + bottom, QImage::Format_RGB32);
  out.fill(Qt::white);
  QPainter painter(&out);
  painter.setPen(QColor(20, 20, 20));
  painter.drawText(QRectF(left, 0, plotW, top), Qt::AlignLeft | Qt::AlignVCenter,
                   QString("shape context F(D): %1 d x %2 alpha x %3 beta")
                       .arg(p.binsD)
                       .arg(p.binsAlpha)
                       .arg(p.binsBeta));
  float vmax = 1e-12f;
  for (int i = 0; i < n; ++i) vmax = std::max({vmax, fresh[static_cast<size_t>(i)], stored[i]});
  const double slot = static_cast<double>(plotW) / n;
  for (int d = 0; d < p.binsD; ++d) {
    const QRectF band(left + d * perD * slot, top, perD * slot, plotH);
    if (d % 2 == 1) painter.fillRect(band, QColor(238, 238, 238));
    painter.setPen(QColor(60, 60, 60));
    painter.drawText(QRectF(band.left(), top + plotH, band.width(), bottom), Qt::AlignCenter,
                     QString("d%1").arg(d));
  }
  const auto heightOf = [&](float v) { return plotH * static_cast<double>(std::max(0.0f, v) / vmax); };
  for (int i = 0; i < n; ++i) {
    const double x = left + i * slot, h = heightOf(fresh[static_cast<size_t>(i)]);
    painter.fillRect(QRectF(x, top + plotH - h, slot, h), kBar);
    painter.fillRect(QRectF(x, top + plotH - heightOf(stored[i]) - 1, slot, 2), Qt::black);
  }
  painter.fillRect(QRectF(left, top + plotH, plotW, 1), QColor(60, 60, 60));  // baseline
  return out;
}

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
  const std::string hash = object->mesh.contentHash();
  if (map->meta.objectHash != hash) {
    error_ = QString("the map of %1 was built from the mesh with hash %2, but %3 has hash %4: not the map's source")
                 .arg(QString::fromStdString(map->meta.objectName), QString::fromStdString(map->meta.objectHash),
                      QString::fromStdString(object->info.name), QString::fromStdString(hash));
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
  feature_ = featureChart(f, map_->feature(i), map_->meta.feature);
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
  return true;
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
  painter.drawImage(QRectF(room.topLeft(), fit), feature_);
}

}  // namespace semgrasp::widgets
