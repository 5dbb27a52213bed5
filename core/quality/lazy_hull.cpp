// The lazy nearest-facet search of wrench_hull.h (nearestFacetDistance): the hull grown from a
// few seeds, one farthest point at a time, until the facet nearest the origin supports every
// point; 'Q0' first, then qhull's merging, then the full hull.
#include "core/quality/wrench_hull.h"

#include <Eigen/Dense>
#include <algorithm>

#include "core/quality/hull_planes.h"
#include "core/quality/qhull_session.h"

namespace semgrasp::hull {
namespace {

// max_i p_i . n over all points, and its (first) argmax.
double support(const double* points, int count, const double* n, int* argmax) {
  double best = -REALmax;
  for (int i = 0; i < count; ++i) {
    const double* p = points + kDim * i;
    const double v = p[0] * n[0] + p[1] * n[1] + p[2] * n[2] + p[3] * n[3] + p[4] * n[4] + p[5] * n[5];
    if (v > best) {
      best = v;
      *argmax = i;
    }
  }
  return best;
}

struct LazyContext {
  char* command;
  double* seeds;
  int seedCount;
  double* points;  // all points; the ones added are referenced by qhull, so they stay put
  int count;
  unsigned char* used;  // seeds and added points
  double* scratch;      // 6 * count doubles for planesSupport
  bool wantVolume;      // then go on to the full hull once epsilon is certified
  bool certified;
  double distance;
  int added;
  bool volumeOk;
  double volume;
};

// Hands every point still outside to qhull, in the outside set of the facet it is farthest
// beyond (as qh_partitionall would), lets qh_buildhull add them in its own furthest-first order,
// then takes the volume if all planes support all points.
void completeHull(qhT* qh, LazyContext* c, double tol) {
  for (int i = 0; i < c->count; ++i) {
    if (c->used[i] != 0) continue;
    double* p = c->points + kDim * i;
    facetT* best = nullptr;
    double bestDist = tol;
    for (facetT* f = qh->facet_list; f != nullptr && f->next != nullptr; f = f->next) {
      const double* n = f->normal;
      const double d = f->offset + p[0] * n[0] + p[1] * n[1] + p[2] * n[2] + p[3] * n[3] + p[4] * n[4] + p[5] * n[5];
      if (d > bestDist) {
        bestDist = d;
        best = f;
      }
    }
    if (best == nullptr) continue;  // inside: stays inside as the hull grows
    if (qh_setsize(qh, best->outsideset) == 0 || bestDist > best->furthestdist) {
      qh_setappend(qh, &best->outsideset, p);  // the furthest point goes last
      best->furthestdist = bestDist;
    } else {
      qh_setappend2ndlast(qh, &best->outsideset, p);
    }
    ++qh->num_outside;
    c->used[i] = 1;
  }
  qh_buildhull(qh);
  const int m = gatherCoordinateMajor(c->points, nullptr, c->count, c->scratch);
  if (!planesSupport(qh, c->scratch, m, supportTolerance(qh))) return;
  qh_getarea(qh, qh->facet_list);
  c->volume = qh->totvol;
  c->volumeOk = true;
}

void lazyBody(qhT* qh, void* context) {
  auto* c = static_cast<LazyContext*>(context);
  qh_initflags(qh, c->command);
  qh_init_B(qh, c->seeds, c->seedCount, kDim, False);
  qh_initbuild(qh);
  qh_buildhull(qh);
  // A point this far beyond a plane is surely outside for qhull too (qh_addpoint needs that).
  const double tol = std::max({qh->MINvisible, qh->MINoutside, 2 * qh->DISTround});
  for (int iter = 0; iter <= c->count; ++iter) {
    facetT* f = nearestFacet(qh);
    if (f == nullptr) return;
    int far = 0;
    const double h = support(c->points, c->count, f->normal, &far);
    if (h + f->offset <= tol) {  // no point beyond: the plane supports the whole set
      const int m = gatherCoordinateMajor(c->points, c->used, c->count, c->scratch);
      c->certified = planesSupport(qh, c->scratch, m, supportTolerance(qh));
      c->distance = -f->offset;
      if (c->certified && c->wantVolume) completeHull(qh, c, tol);
      return;
    }
    if (c->used[far] != 0) return;  // qhull kept it out (merged as coplanar): caller falls back
    c->used[far] = 1;
    ++c->added;
    qh_addpoint(qh, c->points + kDim * far, f, False);
  }
}

// The extreme points of each coordinate (qhull's precision constants come from the bounding
// box, which these span exactly), plus points added greedily until the seeds span 6-D.
std::vector<int> chooseSeeds(const std::vector<double>& pts, int count) {
  std::vector<int> seeds;
  auto add = [&](int i) {
    if (std::find(seeds.begin(), seeds.end(), i) == seeds.end()) seeds.push_back(i);
  };
  for (int d = 0; d < kDim; ++d) {
    int lo = 0, hi = 0;
    for (int i = 1; i < count; ++i) {
      if (pts[kDim * i + d] < pts[kDim * lo + d]) lo = i;
      if (pts[kDim * i + d] > pts[kDim * hi + d]) hi = i;
    }
    add(lo);
    add(hi);
  }
  using Vec6 = Eigen::Matrix<double, kDim, 1>;
  auto row = [&](int i) { return Eigen::Map<const Vec6>(pts.data() + kDim * i); };
  Eigen::Matrix<double, kDim, kDim> basis = Eigen::Matrix<double, kDim, kDim>::Zero();
  int rank = 0;
  auto residual = [&](int i) {
    Vec6 r = row(i) - row(seeds[0]);
    for (int k = 0; k < rank; ++k) r -= basis.col(k).dot(r) * basis.col(k);
    return r;
  };
  for (size_t s = 1; s < seeds.size() && rank < kDim; ++s) {
    const Vec6 r = residual(seeds[s]);
    if (r.norm() > 1e-9 * (row(seeds[s]).norm() + 1)) basis.col(rank++) = r.normalized();
  }
  while (rank < kDim) {
    int best = -1;
    double bestNorm = 0;
    for (int i = 0; i < count; ++i) {
      const double n = residual(i).norm();
      if (n > bestNorm) {
        bestNorm = n;
        best = i;
      }
    }
    if (best < 0 || bestNorm <= 1e-12) break;  // flat: qhull will say so
    basis.col(rank++) = residual(best).normalized();
    add(best);
  }
  return seeds;
}

}  // namespace

FacetDistance nearestFacetDistance(const std::vector<double>& points, bool withVolume) {
  const int count = static_cast<int>(points.size() / kDim);
  if (count <= kDim) return {false, 0.0, 0, 0, false, 0.0, "fewer than 7 points"};
  const std::vector<int> seeds = chooseSeeds(points, count);
  std::vector<double> seedCoords;
  for (int s : seeds) seedCoords.insert(seedCoords.end(), points.begin() + kDim * s, points.begin() + kDim * (s + 1));
  std::vector<double> coords = points, scratch(points.size());
  std::string error;
  // 'Q0' (no merging) first: several times cheaper. Where roundoff defeats it (qhull stops, or
  // a plane fails planesSupport) the default merging options ('Qx' in 6-D) take over.
  FacetDistance out;
  for (const char* options : {"qhull Q0", "qhull"}) {
    std::string command = options;
    std::vector<unsigned char> used(static_cast<size_t>(count), 0);
    for (int s : seeds) used[static_cast<size_t>(s)] = 1;
    LazyContext c{command.data(), seedCoords.data(), static_cast<int>(seeds.size()), coords.data(), count, used.data(),
                  scratch.data(), withVolume, false, 0.0, 0, false, 0.0};
    Session session;
    const int code = runGuarded(session.qh(), lazyBody, &c);  // may stop while completing the hull
    if (c.certified) {
      out = {true, c.distance, static_cast<int>(seeds.size()) + c.added, out.fallbacks, code == 0 && c.volumeOk, c.volume, ""};
      break;
    }
    error = code != 0 ? session.firstMessageLine() : "the lazy hull did not converge";
    ++out.fallbacks;
  }
  if (!out.ok) {
    const int fallbacks = out.fallbacks;
    out = nearestFacetDistanceFullHull(points);
    out.fallbacks = fallbacks;
    if (!out.ok) out.error += " (lazy: " + error + ")";
  }
  if (out.ok && withVolume && !out.volumeOk) {
    const Volume v = hullVolume(points);
    out.volumeOk = v.ok;
    out.volume = v.volume;
    if (!v.ok) out.error = v.error;  // epsilon stands; say why the volume does not
  }
  return out;
}

}  // namespace semgrasp::hull
