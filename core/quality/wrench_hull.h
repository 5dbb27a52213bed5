#pragma once
// 6-D convex hulls of wrench sets with qhull (its reentrant C library, libqhull_r), kept behind
// this header. Points are `count` rows of 6 doubles, row-major; callers check the rank first.
#include <string>
#include <vector>

namespace semgrasp::hull {

struct FacetDistance {
  bool ok = false;        // false: qhull failed, see error
  // Signed distance from the origin to the nearest facet plane, > 0 inside. When <= 0 (origin not
  // inside) the lazy search stops at the first separating facet: only the sign is meaningful.
  double distance = 0.0;
  int pointsUsed = 0;     // points that went into the hull that decided it
  int fallbacks = 0;      // 0: lazy without merging ('Q0'); 1: lazy with merging; 2: full hull
  bool volumeOk = false;  // withVolume: the hull's volume was computed
  double volume = 0.0;
  std::string error;      // qhull's first message line when !ok
};

// Lazily: starts from the hull of a few extreme points and adds, one at a time, the point
// farthest beyond the facet nearest the origin, until no point lies beyond it. The subset's hull
// lies inside the full one, so epsilon >= that facet's distance d; its plane supports every
// point, so epsilon <= d: d is exact (to qhull's roundoff), yet the subset is typically a
// quarter to a half of the points. withVolume: then completes that hull with the remaining
// points for its volume (the distance is the same either way).
FacetDistance nearestFacetDistance(const std::vector<double>& points, bool withVolume = false);

// The same from the full hull (qhull's default options): the reference the lazy one must match.
FacetDistance nearestFacetDistanceFullHull(const std::vector<double>& points);

// The volume alone, from the full hull ('Q0' with every plane checked to support every point,
// else qhull's default options).
struct Volume {
  bool ok = false;
  double volume = 0.0;
  std::string error;
};
Volume hullVolume(const std::vector<double>& points);

}  // namespace semgrasp::hull
