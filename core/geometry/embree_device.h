#pragma once
// The process's one Embree device and triangle scenes on it (internal: include from .cpp files
// only). Devices are heavy and thread-safe; scenes are per mesh. Throws Error if Embree cannot start.
#include <embree3/rtcore.h>

#include "core/mesh/triangle_mesh.h"

namespace semgrasp {

RTCDevice embreeDevice();

// A committed scene of one triangle geometry (single-precision copy of the mesh), high build
// quality; `robust` trades speed for watertight hits (queries), off for rendering. The caller
// releases it with rtcReleaseScene.
RTCScene embreeTriangleScene(const TriangleMesh& mesh, bool robust);

}  // namespace semgrasp
