#include "core/geometry/solid_centroid.h"

namespace semgrasp {

std::optional<Eigen::Vector3d> solidCentroidIn(const MeshQuery& mesh, const Eigen::Isometry3d& worldFromBox,
                                               const Eigen::AlignedBox3d& box, int cells) {
  if (box.isEmpty() || cells < 1) return std::nullopt;
  const Eigen::Vector3d step = box.sizes() / cells;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  long n = 0;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k) {
        const Eigen::Vector3d p = box.min() + step.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
        if (!mesh.contains(worldFromBox * p)) continue;
        sum += p;
        ++n;
      }
  if (n == 0) return std::nullopt;
  return sum / static_cast<double>(n);
}

}  // namespace semgrasp
