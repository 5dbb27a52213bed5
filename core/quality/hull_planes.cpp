// The facet planes of a qhull hull (hull_planes.h): the nearest to the origin, and the check that
// every plane supports the points.
#include "core/quality/hull_planes.h"

namespace semgrasp::hull {

// The facet whose plane is nearest the origin on its inner side (largest offset: qhull's planes
// are n.x + offset = 0 with n outward, so the origin's signed distance inside is -offset).
facetT* nearestFacet(qhT* qh) {
  facetT* best = nullptr;
  for (facetT* f = qh->facet_list; f != nullptr && f->next != nullptr; f = f->next) {
    if (best == nullptr || f->offset > best->offset) best = f;
  }
  return best;
}

// Every facet plane has all the given points on its inner side, within tol. This is what epsilon
// and the volume rely on: with it, the facets tile the boundary of the hull even if qhull
// without merging ('Q0') left a roundoff-level concavity; without it (e.g. a flipped facet,
// which 'Q0' does not stop for) the caller falls back to merging. Points are m columns of a
// 6 x m column-major block (coordinate-major), so the inner loop vectorises.
bool planesSupport(qhT* qh, const double* soa, int m, double tol) {
  for (facetT* f = qh->facet_list; f != nullptr && f->next != nullptr; f = f->next) {
    const double* n = f->normal;
    const double off = f->offset;
    int above = 0;
    for (int j = 0; j < m; ++j) {
      const double v = off + n[0] * soa[j] + n[1] * soa[m + j] + n[2] * soa[2 * m + j] + n[3] * soa[3 * m + j] +
                       n[4] * soa[4 * m + j] + n[5] * soa[5 * m + j];
      above |= v > tol ? 1 : 0;
    }
    if (above != 0) return false;
  }
  return true;
}

// Points i with used[i] (all if used is null) into `soa` as planesSupport wants; returns m.
int gatherCoordinateMajor(const double* points, const unsigned char* used, int count, double* soa) {
  int m = 0;
  for (int i = 0; i < count; ++i) m += used == nullptr || used[i] != 0 ? 1 : 0;
  int j = 0;
  for (int i = 0; i < count; ++i) {
    if (used != nullptr && used[i] == 0) continue;
    for (int d = 0; d < kDim; ++d) soa[d * m + j] = points[kDim * i + d];
    ++j;
  }
  return m;
}

// Looser than the roundoff qhull tolerates inside a facet, far below any epsilon of interest.
double supportTolerance(qhT* qh) { return 1000 * qh->DISTround; }

}  // namespace semgrasp::hull
