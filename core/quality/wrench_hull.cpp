// The full hulls of wrench_hull.h: the reference nearest-facet distance and the volume, each from
// one qhull run over every point. The lazy search is in lazy_hull.cpp; qhull is run through
// qhull_session.h.
#include "core/quality/wrench_hull.h"

#include "core/quality/hull_planes.h"
#include "core/quality/qhull_session.h"

namespace semgrasp::hull {
namespace {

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

}  // namespace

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
