#pragma once
// The source's parts carried onto a target by registering the two surfaces, instead of by rules
// (part_prior.h): the alternative issue 23 asked to measure against them (docs/method.md, Rank).
//  1. Both stand in one parts frame: upright on the table, the target turned back by its heading.
//  2. Start from the bounding boxes' per-axis scale (the proportions), and from one scale for all
//     axes anchored at the boxes' ends or centres, then refine a per-axis scale and offset by
//     trimmed, two-way ICP, keeping the start that fits closest: each source sample is paired with its closest
//     point on the target, each target sample with its closest point on the mapped source, the
//     worst pairs are dropped (a bar's second post has no match on a lever), and the map is the
//     least-squares fit point to plane (with a little point to point). The table stays the
//     table: z has a scale and no offset.
//  3. Each target sample takes the labels of the source point it was matched to (the parts whose
//     box holds that point), and a part's box is the bounding box of its labelled samples, grown
//     by the empty margin the source's box had round its surface (a mug's opening rises above its
//     rim).
// Deterministic: the samples are seeded.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/mesh/object_model.h"

namespace semgrasp {

// q = scale .* p + offset, from the source's frame to the target's.
struct AxisScaleMap {
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return scale.cwiseProduct(p) + offset; }
  Eigen::Vector3d unapply(const Eigen::Vector3d& q) const { return (q - offset).cwiseQuotient(scale); }
};

struct RegistrationParams {
  int samples = 1500;       // per surface, for the ICP
  int labelSamples = 6000;  // on the target, for carrying the labels
  int iterations = 40;      // at most; it stops when the map moves less than 1e-6 m
  double keep = 0.9;        // the share of pairs kept, the closest (trimmed ICP)
  std::uint64_t seed = 1;
};

struct SurfaceRegistration {
  AxisScaleMap map;
  int iterations = 0;
  double rmsM = 0.0;  // of the kept pairs, metres
};

// `target` is in the same frame as `source` up to per-axis scale and offset (its heading undone).
SurfaceRegistration registerSurfaces(const TriangleMesh& source, const TriangleMesh& target, const RegistrationParams& p = {});

struct CarriedParts {
  std::vector<PartRegion> parts;  // in the target's frame, one per source part
  std::vector<bool> labelled;     // per part: some target samples took its label (else its box is mapped)
};

// The source's parts on `target` by the labels its samples took (3. above). A part no sample
// took is its box mapped by the registration.
CarriedParts carryPartsByLabels(const TriangleMesh& source, const std::vector<PartRegion>& parts, const TriangleMesh& target,
                                const SurfaceRegistration& reg, const RegistrationParams& p = {});

}  // namespace semgrasp
