#pragma once
// Builds the perception half of a semantic affordance map: renders every sampled view of the
// source object and computes its feature, on several threads, with progress and cancellation.
#include <functional>

#include "core/common/progress.h"
#include "core/map/affordance_map.h"
#include "core/mesh/object_model.h"
#include "core/render/depth_renderer.h"

namespace semgrasp {

struct MapBuildParams {
  ViewSphereParams sphere;
  CameraParams camera;
  ShapeContextParams feature;
  RendererKind renderer = RendererKind::Embree;
  int threads = 0;  // 0: all hardware threads
};

// progress(done, total): return false to cancel (buildMap then throws Cancelled).

AffordanceMap buildMap(const ObjectModel& object, const MapBuildParams& params, const Progress& progress = {});

}  // namespace semgrasp
