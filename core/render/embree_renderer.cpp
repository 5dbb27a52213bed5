// Depth by exact ray casting on Embree: one ray through each pixel centre. The ray direction is
// R * (x/z, y/z, 1), so the hit distance t is directly the camera-frame depth z.
#include <embree3/rtcore.h>

#include <algorithm>
#include <limits>
#include <mutex>

#include "core/common/error.h"
#include "core/geometry/embree_device.h"
#include "core/render/depth_renderer.h"

namespace semgrasp {
namespace {

class EmbreeRenderer final : public DepthRenderer {
 public:
  explicit EmbreeRenderer(const TriangleMesh& mesh) {
    if (mesh.empty()) throw InvalidArgument("cannot render an empty mesh");
    scene_ = embreeTriangleScene(mesh, false);
    bounds_ = mesh.bounds();
  }
  ~EmbreeRenderer() override { rtcReleaseScene(scene_); }
  EmbreeRenderer(const EmbreeRenderer&) = delete;
  EmbreeRenderer& operator=(const EmbreeRenderer&) = delete;

  RendererKind kind() const override { return RendererKind::Embree; }

  DepthImage render(const Camera& camera) override {
    DepthImage img;
    img.camera = camera;
    img.depth.assign(static_cast<size_t>(camera.width) * camera.height, 0.0f);
    const Eigen::Matrix3f r = camera.pose.linear().cast<float>();
    const Eigen::Vector3f o = camera.pose.translation().cast<float>();
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    // Packets of 16 rays over 4 x 4 pixel tiles: primary rays are coherent, and packet
    // traversal is several times faster than single rays on this kind of CPU.
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    // Clip to the camera's depth range, as the rasterizer does, so both backends agree for any Camera.
    const float tnear = static_cast<float>(camera.nearM), tfar = static_cast<float>(camera.farM);
    int u0, v0, u1, v1;
    pixelWindow(camera, u0, v0, u1, v1);
    for (int ty = v0; ty < v1; ty += 4) {
      for (int tx = u0; tx < u1; tx += 4) {
        for (int k = 0; k < 16; ++k) {
          const int u = tx + (k & 3), v = ty + (k >> 2);
          valid[k] = (u < u1 && v < v1) ? -1 : 0;
          const Eigen::Vector3f d = r * camera.pixelRay(std::min(u, camera.width - 1), std::min(v, camera.height - 1)).cast<float>();
          rh.ray.org_x[k] = o.x();
          rh.ray.org_y[k] = o.y();
          rh.ray.org_z[k] = o.z();
          rh.ray.dir_x[k] = d.x();
          rh.ray.dir_y[k] = d.y();
          rh.ray.dir_z[k] = d.z();
          rh.ray.tnear[k] = tnear;
          rh.ray.tfar[k] = tfar;
          rh.ray.mask[k] = 0xFFFFFFFFU;
          rh.ray.flags[k] = 0;
          rh.ray.time[k] = 0.0f;
          rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene_, &ctx, &rh);
        for (int k = 0; k < 16; ++k) {
          if (valid[k] == 0 || rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
          const int u = tx + (k & 3), v = ty + (k >> 2);
          img.depth[static_cast<size_t>(v) * camera.width + u] = rh.ray.tfar[k];
        }
      }
    }
    return img;
  }

 private:
  // The pixel rectangle the mesh's bounding box projects to; rays outside it cannot hit.
  void pixelWindow(const Camera& cam, int& u0, int& v0, int& u1, int& v1) const {
    u0 = 0, v0 = 0, u1 = cam.width, v1 = cam.height;
    double ulo = 1e300, uhi = -1e300, vlo = 1e300, vhi = -1e300;
    const Eigen::Isometry3d toCam = cam.pose.inverse();
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d c = toCam * bounds_.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
      if (c.z() <= 1e-9) return;  // the camera is inside or beside the box: trace everything
      ulo = std::min(ulo, cam.fx() * c.x() / c.z() + cam.cx());
      uhi = std::max(uhi, cam.fx() * c.x() / c.z() + cam.cx());
      vlo = std::min(vlo, cam.fy() * c.y() / c.z() + cam.cy());
      vhi = std::max(vhi, cam.fy() * c.y() / c.z() + cam.cy());
    }
    // Pixel u's ray passes through u + 0.5; keep one pixel of margin for rounding.
    u0 = std::clamp(static_cast<int>(std::floor(ulo)) - 1, 0, cam.width);
    u1 = std::clamp(static_cast<int>(std::ceil(uhi)) + 1, 0, cam.width);
    v0 = std::clamp(static_cast<int>(std::floor(vlo)) - 1, 0, cam.height);
    v1 = std::clamp(static_cast<int>(std::ceil(vhi)) + 1, 0, cam.height);
  }

  RTCScene scene_ = nullptr;
  Eigen::AlignedBox3d bounds_;
};

}  // namespace

std::unique_ptr<DepthRenderer> makeEmbreeRenderer(const TriangleMesh& mesh) {
  return std::make_unique<EmbreeRenderer>(mesh);
}

}  // namespace semgrasp
