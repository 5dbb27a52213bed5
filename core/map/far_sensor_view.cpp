// A trial view from a far sensor (far_sensor_view.h).
#include "core/map/far_sensor_view.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"

namespace semgrasp {

Camera farSensorCamera(const Eigen::AlignedBox3d& bounds, const ViewDirection& dir, const FarSensor& sensor) {
  if (!(sensor.pixelsPerRad > 0) || !std::isfinite(sensor.pixelsPerRad))
    throw InvalidArgument("a far sensor's focal length must be a positive number of pixels");
  const Eigen::Vector3d centre = bounds.center();
  const double radius = 0.5 * bounds.diagonal().norm();
  if (!(sensor.distanceM > 1.05 * radius) || !std::isfinite(sensor.distanceM))
    throw InvalidArgument("a far sensor at " + std::to_string(sensor.distanceM) + " m would stand inside the object's box (radius " +
                          std::to_string(radius) + " m)");
  Camera cam;
  cam.pose.linear() = viewRotation(dir);
  cam.pose.translation() = centre + sensor.distanceM * dir.unit();
  // The window about the principal point that holds every corner of the box, plus a pixel.
  double halfX = 0, halfY = 0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c = cam.pose.inverse() * bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    halfX = std::max(halfX, std::abs(c.x() / c.z()));
    halfY = std::max(halfY, std::abs(c.y() / c.z()));
  }
  cam.width = 2 * (static_cast<int>(std::ceil(halfX * sensor.pixelsPerRad)) + 1);
  cam.height = 2 * (static_cast<int>(std::ceil(halfY * sensor.pixelsPerRad)) + 1);
  cam.fovXRad = 2.0 * std::atan(0.5 * cam.width / sensor.pixelsPerRad);  // so that fx = fy = pixelsPerRad
  cam.fovYRad = 2.0 * std::atan(0.5 * cam.height / sensor.pixelsPerRad);
  cam.nearM = std::max(1e-4, sensor.distanceM - 1.01 * radius);
  cam.farM = sensor.distanceM + 1.01 * radius;
  return cam;
}

FrameView farSensorView(DepthRenderer& renderer, const TriangleMesh& posedMesh, const ViewDirection& dir, const FarSensor& sensor,
                        const SensorNoise& noise, uint64_t stream) {
  SensorNoise atSensor = noise;
  atSensor.distanceM = sensor.distanceM;  // the rendering is at the sensor's distance: its noise is read there
  const DepthImage img = withSensorNoise(renderer.render(farSensorCamera(posedMesh.bounds(), dir, sensor)), atSensor, stream);
  return cutOutObject(frameOfView(img), FrameCut{});
}

}  // namespace semgrasp
