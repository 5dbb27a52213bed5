#pragma once
// Points spread over a triangle closely enough that every grid cell it crosses holds one: the
// triangle is divided into n steps along two edges, n = ceil(2 * longest edge / cell), so samples
// lie under half a cell apart. Used to mark a surface's cells on a grid (2-D or 3-D points).
#include <algorithm>
#include <cmath>

namespace semgrasp {

template <class Point, class Visit>
void forEachTriangleSample(const Point& a, const Point& b, const Point& c, double cell, Visit&& visit) {
  const double longest = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
  const int n = std::max(1, static_cast<int>(std::ceil(2.0 * longest / cell)));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) visit(a + (b - a) * (static_cast<double>(i) / n) + (c - a) * (static_cast<double>(j) / n));
}

}  // namespace semgrasp
