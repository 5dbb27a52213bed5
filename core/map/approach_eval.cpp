#include "core/map/approach_eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/common/error.h"
#include "core/common/thread_pool.h"

namespace semgrasp {
namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
}  // namespace

DepthImage renderView(DepthRenderer& renderer, const TriangleMesh& mesh, const ViewDirection& dir, const CameraParams& cam) {
  return renderer.render(viewCamera(mesh.bounds(), dir, cam));
}

TriangleMesh yawedMesh(const TriangleMesh& mesh, double yawDeg) {
  TriangleMesh m = mesh;
  if (yawDeg != 0.0) {
    Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
    r.linear() = Eigen::AngleAxisd(yawDeg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    m.transform(r);
  }
  return m;
}

ApproachEstimate estimateFromView(const AffordanceMap& map, DepthRenderer& renderer, const TriangleMesh& posedTarget,
                                  const ViewDirection& worldDir, const ApproachEvalParams& params, double* queryMs,
                                  double* renderMs) {
  const double step = map.meta.sphere.stepDeg;
  std::vector<DepthImage> images;
  auto t0 = Clock::now();
  images.push_back(renderView(renderer, posedTarget, worldDir, map.meta.camera));
  for (const auto& [dLat, dLon] : params.extraViews) {
    ViewDirection d{worldDir.latDeg + dLat * step, worldDir.lonDeg + dLon * step};
    d.latDeg = std::clamp(d.latDeg, -90.0, 90.0);
    images.push_back(renderView(renderer, posedTarget, d, map.meta.camera));
  }
  if (renderMs != nullptr) *renderMs = msSince(t0) / static_cast<double>(images.size());
  t0 = Clock::now();
  std::vector<ViewObservation> views;
  for (size_t v = 0; v < images.size(); ++v) {
    ViewObservation o;
    o.feature = shapeContext(images[v], map.meta.feature);
    if (v > 0) {
      o.dLatSteps = params.extraViews[v - 1].first;
      o.dLonSteps = params.extraViews[v - 1].second;
    }
    views.push_back(std::move(o));
  }
  EstimatorParams ep = params.estimator;
  ep.knownLatDeg = worldDir.latDeg;  // turning the object about +z leaves the elevation unchanged
  ApproachEstimate est = estimateApproach(map, views, ep);
  if (queryMs != nullptr) *queryMs = msSince(t0);
  return est;
}

ApproachEvalResult evaluateApproach(const AffordanceMap& map, const ObjectModel& target, const ApproachEvalParams& params,
                                    const Progress& progress) {
  const auto start = Clock::now();
  std::vector<ViewDirection> dirs = sampleViewSphere(map.meta.sphere);
  if (params.maxTrials > 0 && params.maxTrials < dirs.size()) {
    std::vector<ViewDirection> subset;
    const double stride = static_cast<double>(dirs.size()) / static_cast<double>(params.maxTrials);
    for (size_t i = 0; i < params.maxTrials; ++i) subset.push_back(dirs[static_cast<size_t>(std::floor(static_cast<double>(i) * stride))]);
    dirs.swap(subset);
  }
  const TriangleMesh posed = yawedMesh(target.mesh, params.yawDeg);
  const int threads = std::min(resolveThreadCount(params.threads), static_cast<int>(std::max<size_t>(1, dirs.size())));
  std::vector<std::unique_ptr<DepthRenderer>> renderers(static_cast<size_t>(threads));
  for (auto& r : renderers) r = makeDepthRenderer(params.renderer, posed);

  ApproachEvalResult res;
  res.trials.resize(dirs.size());
  std::vector<double> qms(dirs.size()), rms(dirs.size());
  parallelFor(
      dirs.size(), threads,
      [&](size_t i, int worker) {
        const ApproachEstimate est =
            estimateFromView(map, *renderers[static_cast<size_t>(worker)], posed, dirs[i], params, &qms[i], &rms[i]);
        ApproachTrial& t = res.trials[i];
        t.truth = {dirs[i].latDeg, wrapLongitudeDeg(dirs[i].lonDeg - params.yawDeg)};  // the world view in the target's frame
        t.estimate = est.direction;
        t.errorDeg = angleBetweenDeg(t.truth.unit(), t.estimate.unit());
      },
      progress);
  res.histogram.assign(18, 0);
  size_t n10 = 0, n20 = 0;
  double qsum = 0, rsum = 0, esum = 0;
  for (size_t i = 0; i < res.trials.size(); ++i) {
    const double e = res.trials[i].errorDeg;
    res.histogram[static_cast<size_t>(std::min(17, static_cast<int>(e / 10.0)))]++;
    n10 += e < 10.0 ? 1 : 0;
    n20 += e < 20.0 ? 1 : 0;
    esum += e;
    qsum += qms[i];
    rsum += rms[i];
  }
  const double n = static_cast<double>(std::max<size_t>(1, res.trials.size()));
  res.within10 = static_cast<double>(n10) / n;
  res.within20 = static_cast<double>(n20) / n;
  res.meanErrorDeg = esum / n;
  res.msPerQuery = qsum / n;
  res.msPerRender = rsum / n;
  res.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return res;
}

}  // namespace semgrasp

namespace semgrasp {

std::vector<std::string> approachMethodNames() {
  return {"paper", "weighted", "multiview", "gravity", "multiview+gravity", "orbit"};
}

ApproachEvalParams approachMethod(const std::string& name, double mapStepDeg) {
  ApproachEvalParams p;
  if (name == "paper") return p;
  if (name == "weighted") {
    p.estimator.weightedVote = true;
    return p;
  }
  const bool multi = name == "multiview" || name == "multiview+gravity";
  const bool gravity = name == "gravity" || name == "multiview+gravity";
  if (multi || gravity) {
    if (multi) p.extraViews = parseExtraViews(kMultiViewMotions, mapStepDeg);
    p.estimator.gravityPrior = gravity;
    return p;
  }
  if (name == "orbit") {
    p.extraViews = parseExtraViews(kOrbitMotions, mapStepDeg);
    p.estimator.gravityPrior = true;
    p.estimator.latToleranceDeg = 8.0;
    return p;
  }
  std::string known;
  for (const auto& n : approachMethodNames()) known += (known.empty() ? "" : ", ") + n;
  throw InvalidArgument("unknown approach method \"" + name + "\" (known: " + known + ")");
}

}  // namespace semgrasp
