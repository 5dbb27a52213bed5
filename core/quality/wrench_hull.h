#pragma once
// 6-D convex hulls of wrench sets with qhull (its reentrant C library, libqhull_r), kept behind
// this header. Points are `count` rows of 6 doubles, row-major; callers check the rank first.
#include <string>
#include <vector>

namespace semgrasp::hull {

struct FacetDistance {
  bool ok = false;        // false: qhull failed, see error
  double distance = 0.0;  // signed distance from the origin to the nearest facet plane, > 0 inside
  int pointsUsed = 0;     // points that went into the hull that decided it
  int fallbacks = 0;      // 0: lazy without merging ('Q0'); 1: lazy with merging; 2: full hull
  std::string error;      // qhull's first message line when !ok
};

// Lazily: starts from the hull of a few extreme points and adds, one at a time, the point
// farthest beyond the facet nearest the origin, until no point lies beyond it. That facet's
// plane then supports the whole set, so its distance is exact (to qhull's roundoff), while
// the hull of the points added is usually a fraction of the full one.
FacetDistance nearestFacetDistance(const std::vector<double>& points);

// The same from the full hull (qhull's default options): the reference the lazy one must match.
FacetDistance nearestFacetDistanceFullHull(const std::vector<double>& points);

struct Volume {
  bool ok = false;
  double volume = 0.0;
  std::string error;
};
Volume hullVolume(const std::vector<double>& points);

}  // namespace semgrasp::hull
