#include "app/cli/output.h"

#include <unistd.h>

#include <cstdio>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/map/map_io.h"

namespace semgrasp::cli {
using nlohmann::json;

ProgressBar::ProgressBar(std::string label) : label_(std::move(label)), tty_(::isatty(STDERR_FILENO) != 0) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::fputc('\n', stderr);
}

bool ProgressBar::update(size_t done, size_t total) {
  if (!tty_ || total == 0) return true;
  const int pct = static_cast<int>(100 * done / total);
  if (pct == lastPercent_) return true;
  lastPercent_ = pct;
  constexpr int kWidth = 30;
  const int fill = pct * kWidth / 100;
  std::fprintf(stderr, "\r%s [%s%s] %3d%% %zu/%zu", label_.c_str(), std::string(static_cast<size_t>(fill), '#').c_str(),
               std::string(static_cast<size_t>(kWidth - fill), ' ').c_str(), pct, done, total);
  std::fflush(stderr);
  drawn_ = true;
  return true;
}

Progress ProgressBar::callback() {
  return [this](size_t d, size_t t) { return update(d, t); };
}

void writeJson(const std::string& path, const json& j) { writeFileAtomically(path, j.dump(2) + "\n"); }

json toJson(const MapMetadata& meta) { return json::parse(mapMetadataJson(meta)); }

json toJson(const ApproachEvalResult& r, bool withTrials) {
  json j{{"trials", r.trials.size()},      {"within_10_deg", r.within10}, {"within_20_deg", r.within20},
         {"mean_error_deg", r.meanErrorDeg}, {"histogram", r.histogram},   {"histogram_bracket_deg", 10},
         {"ms_per_query", r.msPerQuery},   {"ms_per_render", r.msPerRender}, {"seconds", r.seconds}};
  j["symmetry_order"] = r.symmetryOrder;
  j["up_to_symmetry"] = {{"within_10_deg", r.upToSymmetry.within10},
                         {"within_20_deg", r.upToSymmetry.within20},
                         {"mean_error_deg", r.upToSymmetry.meanErrorDeg},
                         {"histogram", r.upToSymmetry.histogram}};
  if (withTrials) {
    json t = json::array();
    for (const auto& tr : r.trials) {
      t.push_back({{"truth", {tr.truth.latDeg, tr.truth.lonDeg}},
                   {"estimate", {tr.estimate.latDeg, tr.estimate.lonDeg}},
                   {"error_deg", tr.errorDeg},
                   {"error_up_to_symmetry_deg", tr.errorUpToSymmetryDeg}});
    }
    j["per_trial"] = t;
  }
  return j;
}

Option threadsOption() { return {"threads", "N", "0", "worker threads; 0: all cores"}; }

Option rendererOption() { return {"renderer", "embree|osmesa", "embree", "the depth renderer"}; }

Options mapBuildOptions() {
  const MapBuildParams p;
  return {{"step-deg", "DEG", numberText(p.sphere.stepDeg), "step of the view sphere's latitudes and longitudes"},
          {"lat-min", "DEG", numberText(p.sphere.latMinDeg), "lowest latitude of a view (0: the horizon)"},
          {"lat-max", "DEG", numberText(p.sphere.latMaxDeg), "highest latitude of a view"},
          {"lon-min", "DEG", numberText(p.sphere.lonMinDeg), "first longitude of a view"},
          {"lon-max", "DEG", "360 minus the step", "last longitude of a view"},
          {"resolution", "PX", std::to_string(p.camera.width), "width and height of a depth view"},
          {"fov-x", "DEG", numberText(p.camera.fovXDeg), "horizontal field of view"},
          {"fov-y", "DEG", numberText(p.camera.fovYDeg), "vertical field of view"},
          rendererOption(),
          threadsOption()};
}

MapBuildParams mapBuildParams(const Args& a) {
  MapBuildParams p;
  p.sphere.stepDeg = a.number("step-deg", p.sphere.stepDeg);
  p.sphere.latMinDeg = a.number("lat-min", p.sphere.latMinDeg);
  p.sphere.latMaxDeg = a.number("lat-max", p.sphere.latMaxDeg);
  p.sphere.lonMinDeg = a.number("lon-min", p.sphere.lonMinDeg);
  // The default longitude range ends one step short of 360 whatever the step.
  p.sphere.lonMaxDeg = a.number("lon-max", 360.0 - p.sphere.stepDeg);
  p.camera.width = p.camera.height = a.integer("resolution", p.camera.width);
  p.camera.fovXDeg = a.number("fov-x", p.camera.fovXDeg);
  p.camera.fovYDeg = a.number("fov-y", p.camera.fovYDeg);
  p.renderer = parseRendererKind(a.str("renderer", "embree"));
  p.threads = a.integer("threads", 0);
  if (p.threads < 0) throw InvalidArgument("--threads must be 0 (all) or positive");
  sampleViewSphere(p.sphere);  // validates the range now, before any work
  return p;
}

Options noiseOptions();

Options approachOptions() {
  std::string methods;
  for (const auto& n : approachMethodNames()) methods += (methods.empty() ? "" : ", ") + n;
  return Options{{"method", "NAME", "paper", "the estimator's preset: " + methods + "; the options below refine it"},
          {"k", "N", "the method's", "nearest map entries that vote"},
          {"vote", "paper|weighted", "the method's", "how the neighbours vote"},
          {"extra-views", "AXIS:DEG,...", "the method's",
           "more views after known hand motions: AXIS lon orbits about the vertical, lat tilts; items joined by ';' "
           "(degrees, multiples of the map's step)"},
          {"gravity-prior", "TOL_DEG", "the method's", "keep neighbours within this many degrees of the known latitude"},
          rendererOption()} +
         noiseOptions();
}

Options noiseOptions() {
  const SensorNoise d;
  return {{"noise", "none|kinect", "none",
           "a sensor's faults on every rendered view: kinect = Nguyen et al. 2012's depth noise, lost edges, holes"},
          Option("noise-distance", "M", numberText(d.distanceM), "the sensor's distance, where its noise is read").under("noise"),
          Option("noise-holes", "FRACTION", numberText(d.holeFraction), "pixels lost at random").under("noise"),
          Option("noise-edge", "PX", std::to_string(d.edgeBandPx), "pixels lost this near a silhouette or a step").under("noise"),
          Option("noise-seed", "N", std::to_string(d.seed), "seed of the faults").under("noise")};
}

SensorNoise noiseParams(const Args& a) {
  SensorNoise n;
  const std::string kind = a.str("noise", "none");
  if (kind != "none" && kind != "kinect") throw InvalidArgument("--noise must be none or kinect, not '" + kind + "'");
  n.on = kind == "kinect";
  n.distanceM = a.number("noise-distance", n.distanceM);
  n.holeFraction = a.number("noise-holes", n.holeFraction);
  n.edgeBandPx = a.integer("noise-edge", n.edgeBandPx);
  const int seed = a.integer("noise-seed", static_cast<int>(n.seed));
  if (seed < 0) throw InvalidArgument("--noise-seed must not be negative");
  n.seed = static_cast<uint64_t>(seed);
  validateSensorNoise(n);
  return n;
}

ApproachEvalParams approachParams(const Args& a, const AffordanceMap& map) {
  // --method names a preset; the single options below refine it.
  ApproachEvalParams p = approachMethod(a.str("method", "paper"), map.meta.sphere.stepDeg);
  p.estimator.k = a.integer("k", p.estimator.k);
  if (p.estimator.k < 1 || p.estimator.k > 1000) throw InvalidArgument("--k must be between 1 and 1000");
  const std::string vote = a.str("vote", p.estimator.weightedVote ? "weighted" : "paper");
  if (vote != "paper" && vote != "weighted") throw InvalidArgument("--vote must be paper or weighted");
  p.estimator.weightedVote = vote == "weighted";
  if (a.has("extra-views")) p.extraViews = parseExtraViews(a.str("extra-views"), map.meta.sphere.stepDeg);
  if (a.has("gravity-prior")) {
    p.estimator.gravityPrior = true;
    p.estimator.latToleranceDeg = a.number("gravity-prior", 4.0);
    if (!(p.estimator.latToleranceDeg >= 0)) throw InvalidArgument("--gravity-prior takes a tolerance in degrees >= 0");
  }
  p.renderer = parseRendererKind(a.str("renderer", "embree"));
  p.noise = noiseParams(a);
  return p;
}

std::string describeMethod(const ApproachEvalParams& p, double stepDeg) {
  std::ostringstream os;
  if (p.extraViews.empty()) {
    os << "single view";
  } else {
    os << p.extraViews.size() + 1 << " views (extra at";
    for (const auto& [la, lo] : p.extraViews) {
      if (la != 0) os << " dlat " << la * stepDeg;
      if (lo != 0) os << " dlon " << lo * stepDeg;
    }
    os << " deg)";
  }
  os << ", k = " << p.estimator.k << ", " << (p.estimator.weightedVote ? "weighted" : "paper") << " vote";
  if (p.estimator.gravityPrior) os << ", gravity prior +-" << p.estimator.latToleranceDeg << " deg";
  if (p.estimator.gravityPrior && p.estimator.knownElevation) os << ", the elevation known";
  if (p.estimator.joint == JointScore::Relative && !p.extraViews.empty()) os << ", each view's chi-squared relative to its best";
  if (p.noise.on) os << ", sensor noise " << describeSensorNoise(p.noise);
  return os.str();
}

std::string modelsDirFrom(const Args& args) { return args.str("models", defaultModelsDir()); }

Option modelsOption() { return {"models", "DIR", defaultModelsDir(), "the models directory: bundled objects by name"}; }

Option handOption() { return {"hand", "SIDECAR.json", "the bundled Barrett BH8-282", "the hand model's sidecar file"}; }

}  // namespace semgrasp::cli
