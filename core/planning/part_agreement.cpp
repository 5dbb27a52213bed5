#include "core/planning/part_agreement.h"

#include "core/mesh/surface_samples.h"

namespace semgrasp {

std::vector<PartAgreement> partAgreement(const TriangleMesh& target, const std::vector<PartRegion>& own,
                                         const std::vector<PartRegion>& placed, int samples, std::uint64_t seed) {
  return partAgreement(surfaceSamples(target, samples, seed), own, placed);
}

std::vector<PartAgreement> partAgreement(const std::vector<Eigen::Vector3d>& points, const std::vector<PartRegion>& own,
                                         const std::vector<PartRegion>& placed) {
  std::vector<PartAgreement> out;
  for (const PartRegion& o : own) {
    const PartRegion* p = nullptr;
    for (const PartRegion& c : placed)
      if (c.name == o.name) p = &c;
    if (!p) continue;
    PartAgreement a;
    a.name = o.name;
    a.own = o.box;
    a.placed = p->box;
    a.centreErrorM = (o.box.center() - p->box.center()).norm();
    int both = 0, either = 0;
    for (const auto& x : points) {
      const bool inOwn = o.box.contains(x), inPlaced = p->box.contains(x);
      a.ownSamples += inOwn;
      both += inOwn && inPlaced;
      either += inOwn || inPlaced;
    }
    a.iou = either > 0 ? static_cast<double>(both) / either : 0.0;
    out.push_back(a);
  }
  return out;
}

}  // namespace semgrasp
