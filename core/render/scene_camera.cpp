// Bounds and camera framing for scene_renderer.h.
#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "core/render/scene_renderer.h"

namespace semgrasp {

Eigen::AlignedBox3d sceneBounds(const Scene& scene) {
  Eigen::AlignedBox3d box;  // empty
  for (const SceneMesh& m : scene.meshes) {
    if (m.mesh == nullptr) throw InvalidArgument("scene mesh is null");
    for (const Eigen::Vector3d& v : m.mesh->vertices) box.extend(m.pose * v);
  }
  const auto ball = [&](const Eigen::Vector3d& c, double r) {
    box.extend(c - Eigen::Vector3d::Constant(r));
    box.extend(c + Eigen::Vector3d::Constant(r));
  };
  for (const SceneSphere& s : scene.spheres) ball(s.centre, s.radius);
  for (const SceneSegment& s : scene.segments) {
    ball(s.a, s.radius);
    ball(s.b, s.radius);
  }
  return box;
}

Camera frameScene(const Scene& scene, const Eigen::Vector3d& viewDir, int width, int height,
                  double fovYRad) {
  if (width < 2 || height < 2 || width > 8192 || height > 8192) {
    throw InvalidArgument("scene image size must be between 2 and 8192 pixels per side");
  }
  if (!(fovYRad > 1e-3 && fovYRad < 3.0)) {
    throw InvalidArgument("vertical field of view must be between 0.001 and 3 rad");
  }
  if (!(viewDir.norm() > 1e-12) || !viewDir.allFinite()) {
    throw InvalidArgument("view direction must be a non-zero vector");
  }
  const Eigen::AlignedBox3d bounds = sceneBounds(scene);
  if (bounds.isEmpty()) throw InvalidArgument("cannot frame an empty scene");

  // Camera z toward the centre; y (down the image) as close to world -z as it gets, so world
  // +z is up in the image; straight down or up, world +y is up instead.
  const Eigen::Vector3d u = viewDir.normalized();
  const Eigen::Vector3d z = -u;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if ((up - up.dot(z) * z).norm() < 1e-6) up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d y = -(up - up.dot(z) * z).normalized();
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = z;

  Camera cam;
  cam.width = width;
  cam.height = height;
  cam.fovYRad = fovYRad;
  // Square pixels: fx == fy.
  cam.fovXRad = 2.0 * std::atan(std::tan(0.5 * fovYRad) * width / height);
  // Back-off as in viewCamera: corner c (relative to the centre, camera axes) at distance s is
  // inside when |c.x| <= tx (s + c.z), same for y; tx, ty shrunk by the margin.
  constexpr double kFill = 0.9;
  const double tx = kFill * std::tan(0.5 * cam.fovXRad), ty = kFill * std::tan(0.5 * fovYRad);
  const Eigen::Vector3d centre = bounds.center();
  const double radius = std::max(0.5 * bounds.diagonal().norm(), 1e-4);
  double s = 0;
  for (int k = 0; k < 8; ++k) {
    const auto corner = static_cast<Eigen::AlignedBox3d::CornerType>(k);
    const Eigen::Vector3d c = r.transpose() * (bounds.corner(corner) - centre);
    s = std::max({s, std::abs(c.x()) / tx - c.z(), std::abs(c.y()) / ty - c.z()});
  }
  s = std::max(s, radius * 1.05);  // keep the eye outside the box
  cam.pose.linear() = r;
  cam.pose.translation() = centre + s * u;
  // The ground grid's corners lie within 3.2 radii of the centre (a 1.5-radius square, at most
  // a radius below it); 24 depth bits have precision to spare for the wider range.
  cam.nearM = std::max(1e-4, 0.5 * (s - radius));
  cam.farM = s + 3.5 * radius;
  return cam;
}

}  // namespace semgrasp
