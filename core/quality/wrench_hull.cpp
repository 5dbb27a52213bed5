// qhull (reentrant C library) behind wrench_hull.h. qhull reports errors by longjmp to a setjmp
// in runGuarded, so the code qhull may jump across (the *Body functions) holds only plain data:
// every buffer is owned by the caller, outside the jump.
//
// Why the C library and not orgQhull::Qhull: libqhullcpp 2020.2's headers do not compile as
// C++20 (template-id constructors, e.g. QhullLinkedList<T>(...)), and the C interface lets the
// lazy search drive qh_addpoint itself.
#include "core/quality/wrench_hull.h"

#include <Eigen/Dense>
#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <memory>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace semgrasp::hull {
namespace {

constexpr int kDim = 6;

// One qhull instance with its messages captured in memory (never printed).
class Session {
 public:
  Session() : qh_(std::make_unique<qhT>()) {
    err_ = open_memstream(&text_, &size_);
    if (err_ == nullptr) err_ = std::fopen("/dev/null", "w");
    qh_zero(qh(), err_);  // also qh_meminit
    qh_initqhull_start(qh(), nullptr, nullptr, err_);
  }
  ~Session() {
    qh_freeqhull(qh(), !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh(), &curlong, &totlong);
    if (err_ != nullptr) std::fclose(err_);
    std::free(text_);
  }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  qhT* qh() { return qh_.get(); }
  std::string firstMessageLine() {
    std::fflush(err_);
    if (text_ == nullptr || size_ == 0) return "unknown error";
    const std::string all(text_, size_);
    return all.substr(0, all.find('\n'));
  }

 private:
  std::unique_ptr<qhT> qh_;
  FILE* err_ = nullptr;
  char* text_ = nullptr;
  size_t size_ = 0;
};

using Body = void (*)(qhT*, void*);

// Returns qhull's exit code (0: no error).
int runGuarded(qhT* qh, Body body, void* context) {
  const int code = setjmp(qh->errexit);
  if (code == 0) {
    qh->NOerrexit = False;
    body(qh, context);
  }
  qh->NOerrexit = True;
  return code;
}

// The facet whose plane is nearest the origin on its inner side (largest offset: qhull's planes
// are n.x + offset = 0 with n outward, so the origin's signed distance inside is -offset).
facetT* nearestFacet(qhT* qh) {
  facetT* best = nullptr;
  for (facetT* f = qh->facet_list; f != nullptr && f->next != nullptr; f = f->next) {
    if (best == nullptr || f->offset > best->offset) best = f;
  }
  return best;
}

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

struct FullContext {
  char* command;
  double* points;
  int count;
  bool wantVolume;
  bool checkSupport;  // for 'Q0'
  double* scratch;    // 6 * count doubles, when checkSupport
  bool valid;
  double distance;
  double volume;
};

void fullBody(qhT* qh, void* context) {
  auto* c = static_cast<FullContext*>(context);
  qh_initflags(qh, c->command);
  qh_init_B(qh, c->points, c->count, kDim, False);
  qh_qhull(qh);
  c->valid = !c->checkSupport ||
             planesSupport(qh, c->scratch, gatherCoordinateMajor(c->points, nullptr, c->count, c->scratch), supportTolerance(qh));
  const facetT* f = nearestFacet(qh);
  c->distance = f != nullptr ? -f->offset : 0.0;
  if (c->wantVolume) {
    qh_getarea(qh, qh->facet_list);
    c->volume = qh->totvol;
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

FacetDistance nearestFacetDistanceFullHull(const std::vector<double>& points) {
  const int count = static_cast<int>(points.size() / kDim);
  if (count <= kDim) return {false, 0.0, 0, 0, false, 0.0, "fewer than 7 points"};
  std::string command = "qhull";
  std::vector<double> coords = points;
  FullContext c{command.data(), coords.data(), count, false, false, nullptr, true, 0.0, 0.0};
  Session session;
  if (runGuarded(session.qh(), fullBody, &c) != 0) return {false, 0.0, count, 0, false, 0.0, session.firstMessageLine()};
  return {true, c.distance, count, 0, false, 0.0, ""};
}

Volume hullVolume(const std::vector<double>& points) {
  const int count = static_cast<int>(points.size() / kDim);
  if (count <= kDim) return {false, 0.0, "fewer than 7 points"};
  std::vector<double> coords = points, scratch(points.size());
  std::string error;
  // Dense contact sets (20+ contacts, 8 edges each) can hit qhull's dupridge topology error
  // (QH6271) under merging: 'Q12' accepts the wide merge. (Not joggling: 'QJ' would give a flat
  // set a volume.)
  for (const char* options : {"qhull Q0", "qhull", "qhull Q12"}) {
    std::string command = options;
    const bool q0 = command.find("Q0") != std::string::npos;
    FullContext c{command.data(), coords.data(), count, true, q0, scratch.data(), true, 0.0, 0.0};
    Session session;
    const int code = runGuarded(session.qh(), fullBody, &c);
    if (code == 0 && c.valid) return {true, c.volume, ""};
    error = code != 0 ? session.firstMessageLine() : "a facet plane does not support the points";
  }
  return {false, 0.0, error};
}

}  // namespace semgrasp::hull
