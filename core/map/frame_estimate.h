#pragma once
// Step 2 from a sensor's depth frame (depth_frame.h) instead of a rendered view: the object's
// points are cut out of the frame, turned into the map's view frame and described by the shape
// context of points, then matched against the map as a rendered view would be.
//
// The points are used directly, not reprojected into the map's camera. The feature needs only
// 3-D points in a camera frame, and only the rotation differs between the sensor's frame and the
// map's convention (z toward the object's centre, x along the latitude line): a rotation about
// the sensor's own optical centre is exact, needs no resampling, and makes no holes. The sensor's
// distance and field of view are left as they are: d, alpha and beta are normalised per view.
#include <limits>
#include <optional>

#include "core/map/view_estimate.h"
#include "core/render/depth_frame.h"

namespace semgrasp {

struct FrameCut {
  double nearM = 0.0;  // depth range kept (camera z, metres)
  double farM = std::numeric_limits<double>::infinity();
  std::optional<Eigen::AlignedBox3d> box;  // kept points lie in this box (table frame), when given
  double tableClearanceM = 0.005;          // points less than this above the table plane z = 0 are the table's
  std::vector<uint8_t> mask;               // when not empty: one per pixel (row-major), 0 for a pixel not the object's
};

struct FrameView {
  std::vector<Eigen::Vector3d> points;  // the object's points in the map's view frame (camera at the origin)
  ViewDirection direction;              // world: from the points' centre toward the camera
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // world: the centre of the points' bounding box
  Eigen::AlignedBox3d bounds;                         // world: the points' bounding box
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();      // world: the sensor's optical centre
  size_t readings = 0;                  // pixels with a depth
  std::vector<uint8_t> kept;            // one per pixel of the frame (row-major): 1 where its point is one of `points`
};

// Throws InvalidArgument naming the cut when it keeps no point.
FrameView cutOutObject(const DepthFrame& frame, const FrameCut& cut);

// The points as the map's camera would see them: moved along the view axis from the sensor's
// distance to the one the map's views are taken from (the camera backed off until the points' box
// fits its field of view, as viewCamera places it). The feature's d, alpha and beta are each
// normalised per view, but their joint histogram still carries the perspective: a sensor a metre
// away sees a nearly parallel projection, the map's camera at a quarter of a metre does not.
// Within a factor of 1.5 of the map's distance the points are returned as seen.
std::vector<Eigen::Vector3d> atMapDistance(const FrameView& view, const CameraParams& mapCamera);

// The estimate from one frame's view (its points at the map's distance); the gravity prior takes
// the view's elevation. A method's extra views need hand motions a single frame does not have:
// they are refused.
ApproachEstimate estimateFromFrame(const AffordanceMap& map, const FrameView& view, const ApproachMethod& method);

// How far the object is turned about +z (degrees): the longitude the sensor saw it from (table
// frame) less the estimate's (the map's object frame).
double frameHeadingDeg(const FrameView& view, const ApproachEstimate& estimate);

}  // namespace semgrasp
