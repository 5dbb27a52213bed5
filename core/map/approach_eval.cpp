#include "core/map/approach_eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <tuple>

#include "core/common/error.h"
#include "core/common/thread_pool.h"
#include "core/mesh/turn_symmetry.h"

namespace semgrasp {
namespace {
using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
}  // namespace

ApproachAccuracy accuracyOf(const std::vector<double>& errorsDeg) {
  ApproachAccuracy a;
  a.histogram.assign(18, 0);
  size_t n10 = 0, n20 = 0;
  double sum = 0;
  for (const double e : errorsDeg) {
    a.histogram[static_cast<size_t>(std::clamp(static_cast<int>(e / 10.0), 0, 17))]++;
    n10 += e < 10.0 ? 1 : 0;
    n20 += e < 20.0 ? 1 : 0;
    sum += e;
  }
  const double n = static_cast<double>(std::max<size_t>(1, errorsDeg.size()));
  a.within10 = static_cast<double>(n10) / n;
  a.within20 = static_cast<double>(n20) / n;
  a.meanErrorDeg = sum / n;
  return a;
}

double angleUpToTurnsDeg(const Eigen::Vector3d& estimate, const Eigen::Vector3d& truth, int order) {
  if (order < 1) throw InvalidArgument("approach error: a symmetry's order must be at least 1");
  double best = 180.0;
  for (int k = 0; k < order; ++k)
    best = std::min(best, angleBetweenDeg(estimate, Eigen::AngleAxisd(2.0 * kPi * k / order, Eigen::Vector3d::UnitZ()) * truth));
  return best;
}

std::vector<ViewDirection> trialSubset(const std::vector<ViewDirection>& dirs, size_t wanted) {
  size_t nLon = 0;
  while (nLon < dirs.size() && dirs[nLon].latDeg == dirs.front().latDeg) ++nLon;
  const size_t nLat = dirs.size() / nLon;
  std::vector<ViewDirection> subset;
  if (wanted >= nLon && nLat * nLon == dirs.size()) {
    // Whole latitude rings, spread evenly: every longitude of a ring stays, so the orbit views of
    // one trial are the first views of others and are rendered once.
    const size_t rings = std::clamp<size_t>((wanted + nLon / 2) / nLon, 1, nLat);
    for (size_t k = 0; k < rings; ++k) {
      const size_t ring = k * nLat / rings;
      subset.insert(subset.end(), dirs.begin() + static_cast<std::ptrdiff_t>(ring * nLon),
                    dirs.begin() + static_cast<std::ptrdiff_t>((ring + 1) * nLon));
    }
    return subset;
  }
  const double stride = static_cast<double>(dirs.size()) / static_cast<double>(wanted);
  for (size_t i = 0; i < wanted; ++i) subset.push_back(dirs[static_cast<size_t>(std::floor(static_cast<double>(i) * stride))]);
  return subset;
}

ApproachEvalResult evaluateApproach(const AffordanceMap& map, const ObjectModel& target, const ApproachEvalParams& params,
                                    const Progress& progress) {
  const auto start = Clock::now();
  std::vector<ViewDirection> dirs = sampleViewSphere(map.meta.sphere);
  if (params.maxTrials > 0 && params.maxTrials < dirs.size()) dirs = trialSubset(dirs, params.maxTrials);
  // Every view any trial needs is rendered and encoded once: on the full sphere a trial's extra
  // views are other trials' first views, which saves most of the multi-view methods' work.
  const double step = map.meta.sphere.stepDeg;
  std::map<std::pair<long long, long long>, size_t> viewIndex;
  std::vector<ViewDirection> views;
  std::vector<std::vector<size_t>> trialViews(dirs.size());
  for (size_t t = 0; t < dirs.size(); ++t) {
    for (const ViewDirection& d : viewsOfTrial(dirs[t], params.extraViews, step)) {
      const auto key = std::make_pair(std::llround(d.latDeg * 1e6), std::llround(wrapLongitudeDeg(d.lonDeg) * 1e6));
      const auto [it, added] = viewIndex.emplace(key, views.size());
      if (added) views.push_back(d);
      trialViews[t].push_back(it->second);
    }
  }
  const TriangleMesh posed = yawedMesh(target.mesh, params.yawDeg);
  const int threads = std::min(resolveThreadCount(params.threads), static_cast<int>(std::max<size_t>(1, views.size())));
  std::vector<std::unique_ptr<DepthRenderer>> renderers(static_cast<size_t>(threads));
  for (auto& r : renderers) r = makeDepthRenderer(params.renderer, posed);
  const size_t total = views.size() + dirs.size();
  auto phase = [&](size_t offset) -> Progress {
    if (!progress) return {};
    return [&progress, offset, total](size_t done, size_t) { return progress(offset + done, total); };
  };

  std::vector<Feature> features(views.size());
  std::vector<double> renderMs(views.size()), featureMs(views.size());
  // A far sensor's elevation is the one its frame gives (toward the points' centre), as estimate --depth reads it.
  const bool far = params.farSensor.distanceM > 0;
  std::vector<double> viewLatDeg(views.size());
  for (size_t v = 0; v < views.size(); ++v) viewLatDeg[v] = views[v].latDeg;
  parallelFor(
      views.size(), threads,
      [&](size_t v, int worker) {
        auto t0 = Clock::now();
        // The noise of view v draws stream v: the same views, the same faults, whatever the threads.
        DepthRenderer& renderer = *renderers[static_cast<size_t>(worker)];
        if (far) {
          const FrameView fv = farSensorView(renderer, posed, views[v], params.farSensor, params.noise, v);
          renderMs[v] = msSince(t0);
          t0 = Clock::now();
          features[v] = shapeContextOfPoints(atMapDistance(fv, map.meta.camera), map.meta.feature);
          viewLatDeg[v] = fv.direction.latDeg;
        } else {
          const DepthImage img = withSensorNoise(renderView(renderer, posed, views[v], map.meta.camera), params.noise, v);
          renderMs[v] = msSince(t0);
          t0 = Clock::now();
          features[v] = shapeContext(img, map.meta.feature);
        }
        featureMs[v] = msSince(t0);
      },
      phase(0));

  ApproachEvalResult res;
  res.symmetryOrder = turnSymmetryOrder(target.mesh);  // in the target's own frame, where the truth is
  res.trials.resize(dirs.size());
  std::vector<double> qms(dirs.size());
  parallelFor(
      dirs.size(), threads,
      [&](size_t i, int) {
        std::vector<ViewObservation> obs;
        double ms = 0;
        for (size_t v = 0; v < trialViews[i].size(); ++v) {
          const size_t id = trialViews[i][v];
          obs.push_back(observation(features[id], v, params));
          ms += featureMs[id];  // a real query encodes each of its views
        }
        EstimatorParams ep = params.estimator;
        ep.knownLatDeg = viewLatDeg[trialViews[i][0]];  // turning the object about +z leaves the elevation unchanged
        const auto t0 = Clock::now();
        const ApproachEstimate est = estimateApproach(map, obs, ep);
        qms[i] = ms + msSince(t0);
        ApproachTrial& t = res.trials[i];
        t.truth = {dirs[i].latDeg, wrapLongitudeDeg(dirs[i].lonDeg - params.yawDeg)};  // the world view in the target's frame
        t.estimate = est.direction;
        t.errorDeg = angleBetweenDeg(t.truth.unit(), t.estimate.unit());
        t.errorUpToSymmetryDeg = angleUpToTurnsDeg(t.estimate.unit(), t.truth.unit(), res.symmetryOrder);
      },
      phase(views.size()));

  std::vector<double> plain, upToSymmetry;
  for (const auto& t : res.trials) {
    plain.push_back(t.errorDeg);
    upToSymmetry.push_back(t.errorUpToSymmetryDeg);
  }
  static_cast<ApproachAccuracy&>(res) = accuracyOf(plain);
  res.upToSymmetry = accuracyOf(upToSymmetry);
  const double n = static_cast<double>(std::max<size_t>(1, res.trials.size()));
  double qsum = 0, rsum = 0;
  for (const double q : qms) qsum += q;
  for (const double r : renderMs) rsum += r;
  res.msPerQuery = qsum / n;
  res.msPerRender = rsum / static_cast<double>(std::max<size_t>(1, views.size()));
  res.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return res;
}

}  // namespace semgrasp
