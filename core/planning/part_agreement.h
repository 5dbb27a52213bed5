#pragma once
// How well parts placed on a target (by the part prior, part_prior.h) agree with the target's own,
// judged where a task check reads them: on its surface. Per part, the target's surface samples
// inside its own box and inside the placed box are compared as sets; a box's empty space (an
// opening's above the rim) counts for nothing.
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/object_model.h"

namespace semgrasp {

struct PartAgreement {
  std::string name;
  double iou = 0.0;           // |own and placed| / |own or placed| over the surface samples
  double centreErrorM = 0.0;  // between the two boxes' centres
  int ownSamples = 0;         // samples in the target's own box
  Eigen::AlignedBox3d own, placed;
};

constexpr int kAgreementSamples = 20000;  // surface samples a target is judged on
constexpr std::uint64_t kAgreementSeed = 7;

// One entry per part in both lists (matched by name), in `own`'s order. All boxes in the frame of
// `target`'s mesh.
std::vector<PartAgreement> partAgreement(const TriangleMesh& target, const std::vector<PartRegion>& own,
                                         const std::vector<PartRegion>& placed, int samples = kAgreementSamples, std::uint64_t seed = kAgreementSeed);
// The same on the target's surface samples, drawn once for every placement compared on it.
std::vector<PartAgreement> partAgreement(const std::vector<Eigen::Vector3d>& surface, const std::vector<PartRegion>& own,
                                         const std::vector<PartRegion>& placed);

}  // namespace semgrasp
