#pragma once
// One interface, two backends that must agree pixel for pixel within a stated tolerance:
// an exact CPU ray caster on Embree and an OSMesa rasterizer (no X server needed).
#include <memory>
#include <string>

#include "core/mesh/triangle_mesh.h"
#include "core/render/depth_image.h"

namespace semgrasp {

enum class RendererKind { Embree, OSMesa };

RendererKind parseRendererKind(const std::string& name);  // "embree" | "osmesa"; throws InvalidArgument
std::string rendererName(RendererKind kind);

// Renders depth images of one mesh (given in the object frame) from any camera.
// An instance is used by one thread at a time; make one per worker thread.
class DepthRenderer {
 public:
  virtual ~DepthRenderer() = default;
  virtual DepthImage render(const Camera& camera) = 0;
  virtual RendererKind kind() const = 0;
};

// Throws Error if the backend cannot start (e.g. libOSMesa missing), naming what is missing.
std::unique_ptr<DepthRenderer> makeDepthRenderer(RendererKind kind, const TriangleMesh& mesh);
std::unique_ptr<DepthRenderer> makeEmbreeRenderer(const TriangleMesh& mesh);
std::unique_ptr<DepthRenderer> makeOSMesaRenderer(const TriangleMesh& mesh);

}  // namespace semgrasp
