#include "app/session/frame_session.h"

#include <QFileInfo>

#include "core/map/approach_methods.h"
#include "core/planning/plan_report.h"
#include "core/render/frame_picture.h"

namespace semgrasp::app {

const std::vector<std::string>& FrameSession::methods() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out{kFramePlanMethod};
    // At a 1-degree step every method's motions are whole steps, so each one parses.
    for (const std::string& n : approachMethodNames())
      if (n != kFramePlanMethod && approachMethod(n, 1.0).extraViews.empty()) out.push_back(n);
    return out;
  }();
  return names;
}

bool FrameSession::estimate(const FrameSource& source, std::shared_ptr<const AffordanceMap> map, const std::string& method,
                            QString* error) {
  if (!map) {
    *error = "open a map first (File > Open map): the estimate matches the frame against its views";
    return false;
  }
  if (source.depthPng.empty() || source.cameraJson.empty()) {
    *error = source.depthPng.empty() ? QString("choose a depth frame: a 16-bit grey PNG of depth units")
                                     : QString("choose the camera file of %1 (its intrinsics and pose, a .json)").arg(QString::fromStdString(source.depthPng));
    return false;
  }
  try {
    SourcedFrame frame = loadFrameView(source);
    const ApproachEstimate estimate = estimateFromFrame(*map, frame.view, approachMethod(method, map->meta.sphere.stepDeg));
    result_ = Result{.source = source, .method = method, .frame = std::move(frame), .estimate = estimate, .map = std::move(map)};
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

RgbImage FrameSession::picture() const { return framePicture(frame(), view().kept); }

QString FrameSession::summary() const {
  const FrameView& v = view();
  const ApproachEstimate& e = approach();
  return QString("%1, %2 x %3: %4 pixels with a depth, %5 kept; seen from lat %6°, lon %7° (table frame).\n"
                 "Estimate (%8, map of %9): lat %10°, lon %11° in the map's object frame, entry %12; the object is turned %13° about +z.")
      .arg(frameName())
      .arg(frame().camera.width)
      .arg(frame().camera.height)
      .arg(v.readings)
      .arg(v.points.size())
      .arg(v.direction.latDeg, 0, 'f', 1)
      .arg(v.direction.lonDeg, 0, 'f', 1)
      .arg(QString::fromStdString(method()), QString::fromStdString(map()->meta.objectName))
      .arg(e.direction.latDeg, 0, 'f', 1)
      .arg(e.direction.lonDeg, 0, 'f', 1)
      .arg(e.entry)
      .arg(headingDeg(), 0, 'f', 1);
}

QString FrameSession::frameName() const { return QFileInfo(QString::fromStdString(source().depthPng)).fileName(); }

FrameStep FrameSession::planStep() const { return FrameStep{.view = view(), .method = method(), .frameName = frameName()}; }

}  // namespace semgrasp::app
