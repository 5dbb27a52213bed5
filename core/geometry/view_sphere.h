#pragma once
// The view sphere of SPEC step 1: approach directions sampled every `stepDeg` in latitude and
// longitude around the object's bounding-box centre. Latitude 0 is the horizon (the table plane),
// 90 the zenith; longitude is measured from +x toward +y. Direction (unit, object frame) from
// the centre to the camera: (cos lat cos lon, cos lat sin lon, sin lat).
#include <Eigen/Geometry>
#include <vector>

#include "core/geometry/camera.h"

namespace semgrasp {

struct ViewSphereParams {
  double stepDeg = 2.0;
  double latMinDeg = 0.0;
  double latMaxDeg = 88.0;
  double lonMinDeg = 0.0;
  double lonMaxDeg = 358.0;
};

struct ViewDirection {
  double latDeg = 0;
  double lonDeg = 0;
  Eigen::Vector3d unit() const;  // centre -> camera
};

// Latitude-major: all longitudes of the lowest ring first. Throws InvalidArgument on a bad range.
std::vector<ViewDirection> sampleViewSphere(const ViewSphereParams& p);

// Longitude folded into [0, 360).
double wrapLongitudeDeg(double lonDeg);

// Angle between two directions, degrees.
double angleBetweenDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

struct CameraParams {
  int width = 128;
  int height = 128;
  double fovXDeg = 48.0;  // the original code used about 47.5 x 39.6 degrees
  double fovYDeg = 40.0;
};

// The frame of a view at `dir`: z along the radius toward the centre, x along the latitude line
// (toward increasing longitude), y = z × x; at the pole x is +y. `rollRad` turns it about z
// (positive: x toward y). Cameras and the hand's palm frame both use it.
Eigen::Matrix3d viewRotation(const ViewDirection& dir, double rollRad = 0.0);

// Camera on the sphere at `dir`, depth axis along the radius at the centre, x axis along the
// latitude line (toward increasing longitude), y = z × x, and backed off along the radius until
// every corner of `bounds` lies inside the field of view. At the pole (lat = 90) the x axis is +y.
// `rollRad` turns the camera about its depth axis (positive: x toward y).
Camera viewCamera(const Eigen::AlignedBox3d& bounds, const ViewDirection& dir, const CameraParams& params,
                  double rollRad = 0.0);

}  // namespace semgrasp
