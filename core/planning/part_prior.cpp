#include "core/planning/part_prior.h"

#include <cmath>

namespace semgrasp {

PartPrior sourcePartPrior(const ObjectModel& source) {
  PartPrior p;
  p.parts = source.info.parts;
  p.bounds = source.mesh.bounds();
  return p;
}

Eigen::Vector3d mapByProportions(const Eigen::Vector3d& p, const Eigen::AlignedBox3d& from, const Eigen::AlignedBox3d& to) {
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    const double size = from.sizes()[i];
    const double t = size > 1e-9 ? (p[i] - from.min()[i]) / size : 0.5;
    out[i] = to.min()[i] + t * to.sizes()[i];
  }
  return out;
}

PlacedParts placeParts(const PartPrior& prior, const TriangleMesh& posedTarget, double headingDeg) {
  PlacedParts out;
  out.frame = prior.onTarget ? prior.frame
                             : Eigen::Isometry3d(Eigen::AngleAxisd(headingDeg * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  const Eigen::Isometry3d back = out.frame.inverse();
  Eigen::AlignedBox3d& target = out.bounds;
  for (const auto& v : posedTarget.vertices) target.extend(back * v);
  if (prior.onTarget) {
    out.parts = prior.parts;
    return out;
  }
  for (const PartRegion& r : prior.parts) {
    PartRegion m{r.name, Eigen::AlignedBox3d()};
    m.box.extend(mapByProportions(r.box.min(), prior.bounds, target));
    m.box.extend(mapByProportions(r.box.max(), prior.bounds, target));
    out.parts.push_back(m);
  }
  return out;
}

}  // namespace semgrasp
