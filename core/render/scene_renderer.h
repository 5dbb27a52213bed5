#pragma once
// A headless colour renderer for looking at grasps: meshes (a hand on an object), spheres
// (contact points) and segments (normals, friction-cone edges) drawn to an image with OSMesa
// (software GL, no X server). For tests, debugging and the pictures of the README and docs/, not
// for the method itself.
//
// Shading: Lambert + ambient from a directional light just above and left of the camera, two
// sided, with smooth normals except across creases sharper than 40 degrees. Depth-tested,
// 2x2 supersampled (for images up to 4 Mpixel). Colours are linear RGB in 0..1; the output is
// sRGB encoded (so pure red, white and black come out as 255/0 values). Deterministic: the same
// scene and camera give the same pixels.
//
// Threads: every call creates, binds and destroys its own OSMesa context, so it may be called
// from any thread, concurrently. Caveat: OSMesa shares libglapi with Mesa's GLX, so a call
// leaves the calling thread with NO current GL context; a Qt/VTK context current on this thread
// is unbound. Call from a worker thread, or make the window's context current again afterwards.
// Throws semgrasp::Error if libOSMesa cannot be loaded (install libosmesa6).
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/common/image_png.h"
#include "core/mesh/triangle_mesh.h"
#include "core/geometry/camera.h"

namespace semgrasp {

struct SceneMesh {
  const TriangleMesh* mesh = nullptr;                      // not owned
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // world-from-mesh
  Eigen::Vector3f colour{0.7f, 0.7f, 0.7f};                // linear 0..1 RGB
  std::vector<Eigen::Vector3f> triangleColours;            // per triangle, overrides; or empty
  float opacity = 1.0f;  // < 1: blended over what lies behind it (e.g. so the hand shows through)
};

struct SceneSphere {  // e.g. a contact point
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.003;
  Eigen::Vector3f colour{1.0f, 0.0f, 0.0f};
};

struct SceneSegment {  // e.g. a contact normal: a cylinder of `radius`, or a 1.5 px line if 0
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
  Eigen::Vector3f colour{0.0f, 0.0f, 1.0f};
};

struct Scene {
  std::vector<SceneMesh> meshes;
  std::vector<SceneSphere> spheres;
  std::vector<SceneSegment> segments;
  Eigen::Vector3f background{1.0f, 1.0f, 1.0f};
  // The table plane z = 0, a little darker than the background, with grid lines, around the
  // scene's footprint. It hides whatever lies below it when seen from above.
  bool drawGroundGrid = false;
};

// The rendered pixels: width * height RGB triples, sRGB, top row first.
struct SceneImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;

  const uint8_t* at(int u, int v) const { return &rgb[(static_cast<size_t>(v) * width + u) * 3]; }
  RgbImage toRgbImage() const;
};

// Renders `scene` as seen by `camera` (its pose is world-from-camera, OpenCV frame; anything
// outside camera.nearM..farM is clipped). Throws InvalidArgument on a null mesh, a size
// mismatch of triangleColours or a bad camera size.
SceneImage renderScenePixels(const Scene& scene, const Camera& camera);
RgbImage renderScene(const Scene& scene, const Camera& camera);  // the same, as an RgbImage

// The bounding box of everything in the scene (meshes, spheres, segments; not the ground grid).
Eigen::AlignedBox3d sceneBounds(const Scene& scene);

// A camera looking at the centre of the scene's bounding box from direction `viewDir` (world,
// from the centre toward the eye; need not be unit), world +z up in the image (+y when looking
// straight down or up), square pixels with the vertical field of view `fovYRad`, backed off
// until the whole bounding box fits with a 10 % margin. near/far cover the box and the ground
// grid. Throws InvalidArgument on an empty scene, a zero viewDir or a bad size/field of view.
Camera frameScene(const Scene& scene, const Eigen::Vector3d& viewDir, int width, int height,
                  double fovYRad = 40.0 * M_PI / 180.0);

}  // namespace semgrasp
