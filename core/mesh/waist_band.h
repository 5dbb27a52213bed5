#pragma once
// Where an upright object narrows between two wider parts: a drill's grip between its battery
// and its motor housing. The surface is cut into horizontal slabs and each slab's width along one
// horizontal axis measured. The waist is the run of slabs around the narrowest one (in a given
// height range) narrower than half-way between it and its shoulders (the widest slab below and
// the widest above, whichever is narrower); its ends are interpolated between slab centres. It is
// read from the mesh alone, so it is found the same way on a source and on an unlabelled target,
// whatever their proportions.
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/mesh/surface_extent.h"
#include "core/mesh/triangle_mesh.h"

namespace semgrasp {

// A waist is at most this share of its shoulders wide: a mug's slight taper is not one.
constexpr double kWaistShare = 0.7;

struct SectionProfile {
  double bottom = 0.0, slab = 0.0;  // the first slab's bottom and every slab's height, metres
  std::vector<double> widths;       // per slab: the surface's extent along the axis (0: none there)
  double centre(size_t i) const { return bottom + (static_cast<double>(i) + 0.5) * slab; }
};

// The width along `axis` (0 x, 1 y) of the surface (each vertex taken as `frame * v`) in `slabs`
// equal slabs from its lowest to its highest point.
SectionProfile sectionProfile(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, int axis, int slabs);

// The waist whose narrowest slab lies in [lo, hi] (heights in `frame`), as a height range; none
// when the narrowest slab there is wider than kWaistShare of its shoulders, or the run reaches
// the object's bottom or top (then nothing wider bounds it).
std::optional<Extent> waistBand(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, int axis, double lo, double hi);

}  // namespace semgrasp
