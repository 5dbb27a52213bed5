#include "core/geometry/view_sphere.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"

namespace semgrasp {
namespace {
constexpr double kDeg = M_PI / 180.0;
}

Eigen::Vector3d ViewDirection::unit() const {
  const double la = latDeg * kDeg, lo = lonDeg * kDeg;
  return {std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la)};
}

std::vector<ViewDirection> sampleViewSphere(const ViewSphereParams& p) {
  if (!(p.stepDeg > 0) || p.stepDeg > 90) throw InvalidArgument("view sphere step must be in (0, 90] degrees");
  if (p.latMinDeg < -90 || p.latMaxDeg > 90 || p.latMinDeg > p.latMaxDeg) {
    throw InvalidArgument("view sphere latitude range must lie in [-90, 90] with min <= max");
  }
  if (p.lonMinDeg > p.lonMaxDeg || p.lonMaxDeg - p.lonMinDeg >= 360.0) {
    throw InvalidArgument("view sphere longitude range must have min <= max and span under 360 degrees");
  }
  // Count by rounding so that 0..88 in steps of 2 gives exactly 45 rings despite float error.
  const int nLat = static_cast<int>(std::floor((p.latMaxDeg - p.latMinDeg) / p.stepDeg + 1e-9)) + 1;
  const int nLon = static_cast<int>(std::floor((p.lonMaxDeg - p.lonMinDeg) / p.stepDeg + 1e-9)) + 1;
  std::vector<ViewDirection> out;
  out.reserve(static_cast<size_t>(nLat) * nLon);
  for (int i = 0; i < nLat; ++i) {
    for (int j = 0; j < nLon; ++j) out.push_back({p.latMinDeg + i * p.stepDeg, p.lonMinDeg + j * p.stepDeg});
  }
  return out;
}

double wrapLongitudeDeg(double lonDeg) {
  const double w = std::fmod(lonDeg, 360.0);
  return w < 0 ? w + 360.0 : w;
}

double angleBetweenDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  // atan2 of cross and dot stays accurate for tiny and near-opposite angles.
  return std::atan2(a.cross(b).norm(), a.dot(b)) / kDeg;
}

Eigen::Matrix3d viewRotation(const ViewDirection& dir, double rollRad) {
  const Eigen::Vector3d u = dir.unit();
  const Eigen::Vector3d z = -u;
  const double lo = dir.lonDeg * kDeg;
  Eigen::Vector3d x(-std::sin(lo), std::cos(lo), 0.0);  // east, along the latitude line
  if (std::abs(u.z()) > 1.0 - 1e-12) x = Eigen::Vector3d::UnitY();
  x = (x - x.dot(z) * z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = z;
  if (rollRad != 0.0) r = r * Eigen::AngleAxisd(rollRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return r;
}

Camera viewCamera(const Eigen::AlignedBox3d& bounds, const ViewDirection& dir, const CameraParams& params,
                  double rollRad) {
  if (params.width < 2 || params.height < 2 || params.width > 8192 || params.height > 8192) {
    throw InvalidArgument("camera resolution must be between 2 and 8192 pixels per side");
  }
  if (!(params.fovXDeg > 1 && params.fovXDeg < 170 && params.fovYDeg > 1 && params.fovYDeg < 170)) {
    throw InvalidArgument("camera field of view must be between 1 and 170 degrees");
  }
  const Eigen::Vector3d u = dir.unit();
  const Eigen::Matrix3d r = viewRotation(dir, rollRad);

  Camera cam;
  cam.width = params.width;
  cam.height = params.height;
  cam.fovXRad = params.fovXDeg * kDeg;
  cam.fovYRad = params.fovYDeg * kDeg;
  // Closed form back-off: a corner c (relative to the centre) at camera distance s has camera
  // coordinates (c.x, c.y, s + c.z); it is inside when |c.x| <= tan(fx/2) (s + c.z), same for y.
  const double tx = std::tan(0.5 * cam.fovXRad), ty = std::tan(0.5 * cam.fovYRad);
  const Eigen::Vector3d centre = bounds.center();
  double s = 0, radius = 0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c = r.transpose() * (bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)) - centre);
    s = std::max({s, std::abs(c.x()) / tx - c.z(), std::abs(c.y()) / ty - c.z()});
    radius = std::max(radius, c.norm());
  }
  s = std::max(s, radius * 1.05);  // keep the camera outside the box whatever the field of view
  cam.pose.linear() = r;
  cam.pose.translation() = centre + s * u;
  cam.nearM = std::max(1e-4, s - radius * 1.01);
  cam.farM = s + radius * 1.01;
  return cam;
}

}  // namespace semgrasp
