// Step 2 from a sensor's depth frame (frame_estimate.h).
#include "core/map/frame_estimate.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "core/features/shape_context.h"

namespace semgrasp {

namespace {
constexpr double kMoveRatio = 1.5;  // a sensor this many times nearer or further than the map's camera is moved
}  // namespace

FrameView cutOutObject(const DepthFrame& frame, const FrameCut& cut) {
  const SensorCamera& cam = frame.camera;
  if (frame.depthM.size() != static_cast<size_t>(cam.width) * static_cast<size_t>(cam.height))
    throw InvalidArgument("a depth frame needs width x height depths");
  if (!cut.mask.empty() && cut.mask.size() != frame.depthM.size())
    throw InvalidArgument("the mask must have one value per pixel of the frame");
  FrameView v;
  v.kept.assign(frame.depthM.size(), 0);
  std::vector<Eigen::Vector3d> world;
  Eigen::AlignedBox3d bounds;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const double z = static_cast<double>(frame.at(x, y));
      if (!(z > 0.0) || !std::isfinite(z)) continue;
      ++v.readings;
      if (z < cut.nearM || z > cut.farM) continue;
      if (!cut.mask.empty() && cut.mask[static_cast<size_t>(y) * static_cast<size_t>(cam.width) + static_cast<size_t>(x)] == 0) continue;
      const Eigen::Vector3d p = cam.worldFromCamera * frame.point(x, y);
      if (p.z() < cut.tableClearanceM) continue;
      if (cut.box && !cut.box->contains(p)) continue;
      world.push_back(p);
      bounds.extend(p);
      v.kept[static_cast<size_t>(y) * static_cast<size_t>(cam.width) + static_cast<size_t>(x)] = 1;
    }
  if (world.empty())
    throw InvalidArgument("the cut keeps no point of the frame (" + std::to_string(v.readings) + " pixels with a depth; depth range " +
                          std::to_string(cut.nearM) + ".." + std::to_string(cut.farM) + " m, " +
                          (cut.box ? "inside the box, " : "") + (cut.mask.empty() ? "" : "inside the mask, ") + "at least " + std::to_string(cut.tableClearanceM) +
                          " m above the table)");
  v.centre = bounds.center();
  v.bounds = bounds;
  const Eigen::Vector3d eye = cam.worldFromCamera.translation();
  v.eye = eye;
  const Eigen::Vector3d toCamera = (eye - v.centre).normalized();
  v.direction = {std::asin(std::clamp(toCamera.z(), -1.0, 1.0)) * 180.0 / M_PI,
                 wrapLongitudeDeg(std::atan2(toCamera.y(), toCamera.x()) * 180.0 / M_PI)};
  const Eigen::Matrix3d viewFromWorld = viewRotation(v.direction).transpose();
  v.points.reserve(world.size());
  for (const auto& p : world) v.points.push_back(viewFromWorld * (p - eye));
  return v;
}

std::vector<Eigen::Vector3d> atMapDistance(const FrameView& view, const CameraParams& mapCamera) {
  const Camera map = viewCamera(view.bounds, view.direction, mapCamera);
  // Near the map's own distance the points stay as seen: the visible points' box is smaller than
  // the object's, so the distance fitted to it is a little short, and moving by that error would
  // change a view the map's camera took (a frame written by render --depth-raw) for no gain.
  const double seen = (view.eye - view.centre).norm(), fitted = (map.pose.translation() - view.centre).norm();
  if (seen < kMoveRatio * fitted && fitted < kMoveRatio * seen) return view.points;
  // The points are in the view frame at the eye; the same frame at the map's camera is shifted by
  // the eye's position relative to that camera (both frames share viewRotation(direction)).
  const Eigen::Vector3d shift = map.pose.linear().transpose() * (view.eye - map.pose.translation());
  std::vector<Eigen::Vector3d> out;
  out.reserve(view.points.size());
  for (const auto& p : view.points) out.push_back(p + shift);
  return out;
}

ApproachEstimate estimateFromFrame(const AffordanceMap& map, const FrameView& view, const ApproachMethod& method) {
  if (!method.extraViews.empty())
    throw InvalidArgument("one depth frame gives one view: the method's extra views (after hand motions) cannot be taken from it");
  std::vector<ViewObservation> views{observation(shapeContextOfPoints(atMapDistance(view, map.meta.camera), map.meta.feature), 0, method)};
  EstimatorParams ep = method.estimator;
  ep.knownLatDeg = view.direction.latDeg;  // the sensor's elevation above the table, from its pose
  return estimateApproach(map, views, ep);
}

double frameHeadingDeg(const FrameView& view, const ApproachEstimate& estimate) {
  return wrapLongitudeDeg(view.direction.lonDeg - estimate.direction.lonDeg);
}

}  // namespace semgrasp
