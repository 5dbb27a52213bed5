#pragma once
// Internal to core/quality (not a public header): the facet planes of a 6-D qhull hull, read and
// checked. qhull's planes are n.x + offset = 0 with n outward, so a point's signed distance
// inside a facet is -(n.x + offset). Points are rows of kDim doubles.
#include "core/quality/qhull_session.h"

namespace semgrasp::hull {

constexpr int kDim = 6;

// The facet whose plane is nearest the origin on its inner side.
facetT* nearestFacet(qhT* qh);

// Every facet plane has all the given points on its inner side, within tol (see hull_planes.cpp
// for why it matters). Points are m columns of a 6 x m column-major block (coordinate-major).
bool planesSupport(qhT* qh, const double* soa, int m, double tol);

// Points i with used[i] (all if used is null) into `soa` as planesSupport wants; returns m.
int gatherCoordinateMajor(const double* points, const unsigned char* used, int count, double* soa);

// The tolerance planesSupport is checked with.
double supportTolerance(qhT* qh);

}  // namespace semgrasp::hull
