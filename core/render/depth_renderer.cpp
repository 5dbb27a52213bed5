#include "core/render/depth_renderer.h"

#include "core/common/error.h"

namespace semgrasp {

RendererKind parseRendererKind(const std::string& name) {
  if (name == "embree") return RendererKind::Embree;
  if (name == "osmesa") return RendererKind::OSMesa;
  throw InvalidArgument("unknown renderer \"" + name + "\" (known: embree, osmesa)");
}

std::string rendererName(RendererKind kind) { return kind == RendererKind::Embree ? "embree" : "osmesa"; }

std::unique_ptr<DepthRenderer> makeDepthRenderer(RendererKind kind, const TriangleMesh& mesh) {
  return kind == RendererKind::Embree ? makeEmbreeRenderer(mesh) : makeOSMesaRenderer(mesh);
}

}  // namespace semgrasp
