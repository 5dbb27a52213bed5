#pragma once
// A trial view as a depth sensor standing further away than the map's camera would take it, for
// the approach experiment (approach_eval.h). The map's views are rendered from about 0.25 m with
// the object filling 128 x 128 pixels; a Kinect at 1 m sees it on far fewer pixels, nearly in
// parallel projection, and with the noise of that distance. So the view is rendered by a camera
// at `distanceM` from the object's centre along the view direction, aimed at the centre like the
// map's, with the sensor's angular resolution (a Kinect v1: 640 pixels across 57 degrees). Only
// the pixels around the object are rendered: a pinhole image cropped about its principal point is
// the same image, so the window is the object's box at that distance plus a pixel's margin.
// Then the view is read as estimate --depth reads a frame (frame_estimate.h): the object cut out
// (the table's 5 mm included), its points turned toward their centre and moved to the map's
// distance (atMapDistance), and described by the shape context of points. The gravity prior takes
// the elevation the frame gives, as estimate --depth does.
#include "core/map/frame_estimate.h"
#include "core/render/depth_renderer.h"
#include "core/render/sensor_noise.h"

namespace semgrasp {

constexpr double kKinectPixelsPerRad = 589.3666835307065;  // 640 px across 57 deg: 320 / tan(28.5 deg)

struct FarSensor {
  double distanceM = 0;  // 0: off (the map's own camera); else the sensor's distance to the object's centre
  double pixelsPerRad = kKinectPixelsPerRad;  // the sensor's focal length, in pixels
};

// The camera of such a sensor looking at `bounds` (the posed mesh's box) from `dir`. Throws
// InvalidArgument for a distance that leaves the sensor inside the box, or a focal length that is
// not positive.
Camera farSensorCamera(const Eigen::AlignedBox3d& bounds, const ViewDirection& dir, const FarSensor& sensor);

// The view from `dir` as that sensor reads it (its noise, when on, read at the sensor's distance),
// cut out and turned into the map's view frame at the map's distance. Throws InvalidArgument when
// the cut keeps no point (the object too small to hit a pixel).
FrameView farSensorView(DepthRenderer& renderer, const TriangleMesh& posedMesh, const ViewDirection& dir, const FarSensor& sensor,
                        const SensorNoise& noise, uint64_t stream);

}  // namespace semgrasp
