#pragma once
// Where an object narrows between two wider parts: a drill's grip between its battery and its
// motor housing, a handset's grip between earpiece and mouthpiece. The surface is cut into slabs
// along one axis and each slab's section measured. The waist is the run of slabs around the narrowest one (in a given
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

// How a section is cut and measured: slabs along `along` (0 x, 1 y, 2 z), each measured by its
// extent along `across`, or with kSectionArea by the area of its bounding rectangle across the
// other two axes (a lying handset's grip is both lower and narrower than its ends).
constexpr int kSectionArea = -1;
struct SectionCut {
  int along = 2;
  int across = 0;
};

struct SectionProfile {
  double start = 0.0, slab = 0.0;  // where the first slab begins along `along`, and every slab's length, metres
  std::vector<double> widths;       // per slab: the section's measure (0: no surface there)
  double centre(size_t i) const { return start + (static_cast<double>(i) + 0.5) * slab; }
};

// The section of the surface (each vertex taken as `frame * v`) in `slabs` equal slabs from its
// lowest to its highest point along `cut.along`.
SectionProfile sectionProfile(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, SectionCut cut, int slabs);

// The waist whose narrowest slab lies in [lo, hi] (along `cut.along`, in `frame`), as a range;
// none when the narrowest slab there is more than kWaistShare of its shoulders, or the run
// reaches the object's end (then nothing wider bounds it).
std::optional<Extent> waistBand(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, SectionCut cut, double lo, double hi);

}  // namespace semgrasp
