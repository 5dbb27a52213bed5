#include "app/session/plan_session.h"

#include <QDir>
#include <QFileInfo>
#include <QMetaObject>
#include <tuple>

#include "app/session/object_loading.h"
#include "app/session/wait_for_signal.h"
#include "core/database/grasp_database.h"
#include "core/map/approach_methods.h"
#include "core/map/view_estimate.h"
#include "core/planning/search_report.h"

namespace semgrasp::app {
namespace {

// Step 2's views again, as the planner takes them (planAndReport poses the target at `yawDeg` and
// estimateFromView renders it from the initial direction and each orbit motion with the map's
// camera, each view's sensor noise drawing stream v): the same renderer, camera and noise give the
// same features, bit for bit.
std::optional<PlanSession::ApproachView> approachViewOf(const AffordanceMap& map, const ObjectModel& target, double yawDeg,
                                                        const PlannerParams& p, const ApproachEstimate& estimate) {
  if (estimate.chosen >= estimate.neighbours.size() || estimate.entry >= map.size()) return std::nullopt;
  PlanSession::ApproachView a;
  a.entry = estimate.entry;
  a.estimateDistance = estimate.neighbours[estimate.chosen].distance;
  const TriangleMesh posed = yawedMesh(target.mesh, yawDeg);
  auto renderer = makeDepthRenderer(p.estimator.renderer, posed);
  const std::vector<ViewDirection> dirs = viewsOfTrial(p.initial, p.estimator.extraViews, map.meta.sphere.stepDeg);
  for (size_t v = 0; v < dirs.size(); ++v) {
    PlanSession::EstimateView view;
    view.from = dirs[v];
    if (v > 0) std::tie(view.dLatSteps, view.dLonSteps) = p.estimator.extraViews[v - 1];
    view.live = withSensorNoise(renderView(*renderer, posed, dirs[v], map.meta.camera), p.estimator.noise, v);
    view.liveFeature = shapeContext(view.live, map.meta.feature);
    const long j = map.shiftedIndex(estimate.entry, view.dLatSteps, view.dLonSteps);
    if (j < 0) return std::nullopt;  // the estimator never chooses an entry whose motions leave the grid
    view.entry = static_cast<size_t>(j);
    view.chi2 = chi2Distance(view.liveFeature.data(), map.feature(view.entry), map.featureSize());
    a.views.push_back(std::move(view));
  }
  return a;
}

// `object` as it stands turned `yawDeg` about +z: itself at yaw 0.
std::shared_ptr<const ObjectModel> turned(const std::shared_ptr<const ObjectModel>& object, double yawDeg) {
  if (!object || yawDeg == 0.0) return object;
  return std::make_shared<const ObjectModel>(yawedObject(*object, yawDeg));
}

}  // namespace

PlanSession::PlanSession(std::shared_ptr<const HandModel> hand, QObject* parent) : QObject(parent), hand_(std::move(hand)) {}

PlanSession::~PlanSession() { job_.reset(); }  // cancels and joins; its queued wake-ups die with this object

bool PlanSession::openTarget(const QString& key, const AffordanceMap* map, QString* error) {
  if (target_ && key == targetKey_) return true;
  QString note;
  std::optional<ObjectModel> o;
  try {
    o = loadAnyObject(key.toStdString());
  } catch (const std::exception& e) {
    // A scan is often in millimetres: opened in the first unit that fits, as File > Open does.
    std::optional<ScaledMesh> scaled = loadInOtherUnits(key);
    if (!scaled) {
      *error = QString::fromStdString(e.what());
      return false;
    }
    o = std::move(scaled->object);
    note = QString("%1 is too large to be in metres: opened as %2 (scale %3)").arg(key, scaled->unit).arg(scaled->scale);
  }
  try {
    if (map) adoptMapClass(*o, *map);  // refuses a target of another class than the map's
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  target_ = std::make_shared<const ObjectModel>(std::move(*o));
  posedTarget_ = turned(target_, yawDeg_);
  targetKey_ = key;
  targetNote_ = note;
  return true;
}

void PlanSession::setTargetYawDeg(double yawDeg) {
  if (yawDeg == yawDeg_) return;
  yawDeg_ = yawDeg;
  posedTarget_ = turned(target_, yawDeg_);
}

bool PlanSession::startPlan(std::shared_ptr<const AffordanceMap> map, const QString& mapPath, const QString& task, QString* error,
                            const std::optional<FrameStep>& frame) {
  if (!map) {
    *error = "open a map first (File > Open map)";
    return false;
  }
  if (!target_) {
    *error = "choose a target first";
    return false;
  }
  std::shared_ptr<const ObjectModel> object;
  PlannerParams p = plannerParams_;
  const std::string method = frame ? frame->method : kDefaultPlanMethod;
  try {
    findExemplars(*map, task.toStdString());  // a task the map has no exemplar of is refused here, not on the worker
    ObjectModel o = *target_;
    adoptMapClass(o, *map);  // the map may have changed since the target was opened
    object = std::make_shared<const ObjectModel>(std::move(o));
    p.estimator = approachMethod(method, map->meta.sphere.stepDeg);
    if (frame) {  // as plan --depth: the frame's view direction is where the hand starts
      p.initial = frame->view.direction;
      p.givenEstimate = estimateFromFrame(*map, frame->view, p.estimator);
    }
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  // As Table 1 is measured: the source's part regions carried over to the target; as plan --yaw:
  // the target turned, the grasps reported on it turned and stored on it unturned.
  auto work = [map, object, p, method, yaw = yawDeg_, hand = hand_, path = mapPath.toStdString(),
               taskName = task.toStdString()](const Progress& progress) {
    const PriorChoice prior = partPriorFor(*map, *object, yaw, "source", defaultModelsDir());
    JobResult out{.report = planAndReport(*map, path, hand, *object, taskName, yaw, p, method, progress, {}, prior), .approach = std::nullopt};
    if (!p.givenEstimate) out.approach = approachViewOf(*map, *object, yaw, p, out.report.result.estimate);
    return out;
  };
  if (!begin(object, work, error)) return false;
  jobMap_ = std::move(map);
  jobFrame_ = frame ? frame->frameName : QString();
  return true;
}

bool PlanSession::startSearch(const QString& task, const SweepParams& params, QString* error) {
  if (!target_) {
    *error = "choose a target first";
    return false;
  }
  auto work = [object = target_, hand = hand_, params, yaw = yawDeg_, taskName = task.toStdString()](const Progress& progress) {
    // The sweep is of the unturned target, as `semgrasp search` makes it; the table turns with
    // the target, so its grasps turned with it (inTargetFrame's inverse) stand as they closed.
    JobResult out{.report = searchAndReport(hand, *object, taskName, params, progress), .approach = std::nullopt};
    for (PlannedGrasp& g : out.report.result.grasps) g.outcome = inTargetFrame(g.outcome, -yaw);
    return out;
  };
  return begin(target_, work, error);  // a search has no exemplar to show beside its grasps: no map
}

bool PlanSession::begin(std::shared_ptr<const ObjectModel> object, std::function<JobResult(const Progress&)> work, QString* error) {
  if (job_) {
    *error = "a plan or search is running";
    return false;
  }
  jobYaw_ = yawDeg_;
  jobPosed_ = object == target_ ? posedTarget_ : turned(object, jobYaw_);
  jobTarget_ = std::move(object);
  jobMap_ = nullptr;
  jobFrame_.clear();
  // Both wake-ups are queued to this object's thread, so the results are taken where they are shown.
  job_ = std::make_unique<WorkerJob<JobResult>>(
      std::move(work), [this] { QMetaObject::invokeMethod(this, [this] { jobFinished(); }, Qt::QueuedConnection); },
      [this] { QMetaObject::invokeMethod(this, [this] { jobProgressed(); }, Qt::QueuedConnection); });
  return true;
}

void PlanSession::cancel() {
  if (job_) job_->cancel();
}

double PlanSession::progress() const { return job_ ? job_->fraction() : 0.0; }

bool PlanSession::waitForJob(int timeoutMs) {
  if (!job_) return true;
  waitForSignal(this, &PlanSession::finished, timeoutMs);
  return job_ == nullptr;
}

void PlanSession::jobProgressed() {
  if (job_ && !job_->finished()) emit progressed(job_->fraction());
}

void PlanSession::jobFinished() {
  if (!job_ || !job_->finished()) return;  // a wake-up of a job already taken
  std::unique_ptr<WorkerJob<JobResult>> job = std::move(job_);
  if (job->result()) {
    report_ = std::make_unique<PlanReport>(std::move(job->result()->report));
    approach_ = std::move(job->result()->approach);
    resultTarget_ = std::move(jobTarget_);
    resultPosed_ = std::move(jobPosed_);
    resultYaw_ = jobYaw_;
    resultMap_ = std::move(jobMap_);
    resultFrame_ = std::move(jobFrame_);
    status_ = planSummary(*report_, approach_ ? approach_->views.size() : 1, resultYaw_);
    if (!resultFrame_.isEmpty() && !report_->result.grasps.empty()) status_ += QString("; step 2 from the frame %1").arg(resultFrame_);
  } else {
    report_.reset();
    approach_.reset();
    resultTarget_ = nullptr;
    resultPosed_ = nullptr;
    resultYaw_ = 0.0;
    resultMap_ = nullptr;
    resultFrame_.clear();
    status_ = job->cancelled() ? QString("cancelled") : "planning failed: " + QString::fromStdString(job->error());
  }
  shown_ = -1;
  emit finished();
}

bool PlanSession::isTurnedResult(const ObjectModel* object) const { return resultYaw_ != 0.0 && sameObject(object, resultPosed_.get()); }

int PlanSession::resultCount() const { return report_ ? static_cast<int>(report_->result.grasps.size()) : 0; }

bool PlanSession::show(int rank) {
  if (rank < 0 || rank >= resultCount()) return false;
  shown_ = rank;
  return true;
}

std::optional<PlanSession::Exemplar> PlanSession::exemplarOf(int rank) const {
  if (!resultMap_ || rank < 0 || rank >= resultCount()) return std::nullopt;
  const PlannedGrasp& pg = report_->result.grasps[static_cast<size_t>(rank)];
  const ExemplarUse& ex = report_->result.exemplars.at(pg.exemplar);
  const MapEntry& entry = resultMap_->entries.at(ex.entry);
  return Exemplar{entry.grasps.at(ex.index), entry.direction};
}

bool PlanSession::accept(int rank, const QString& dbPath, QString* error) {
  if (!report_ || rank < 0 || rank >= static_cast<int>(report_->rows.size())) {
    *error = "no planned grasp to accept";
    return false;
  }
  try {
    QDir().mkpath(QFileInfo(dbPath).absolutePath());
    GraspDatabase db(dbPath.toStdString());
    db.insertPlan({report_->rows[static_cast<size_t>(rank)]});
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

const QStringList& PlanSession::targetsOfClass(const std::string& objectClass) {
  if (targetsClass_ != objectClass) {  // loading every object: once per class
    targets_ = listTargetsOfClass(objectClass);
    targetsClass_ = objectClass;
  }
  return targets_;
}

std::shared_ptr<const ObjectModel> PlanSession::heldObject(const std::string& name, const std::string& contentHash) const {
  for (const auto& o : {resultTarget_, target_})
    if (o && o->info.name == name && o->contentHash() == contentHash) return o;
  return nullptr;
}

QString turnedWords(double yawDeg) { return yawDeg == 0.0 ? QString() : QString(" turned %1°").arg(yawDeg, 0, 'f', 1); }

QString planSummary(const PlanReport& report, size_t estimateViews, double yawDeg) {
  const PlanResult& r = report.result;
  if (r.grasps.empty()) return QString::fromStdString(r.reason);
  const QString turned = yawDeg == 0.0 ? QString() : " on the target" + turnedWords(yawDeg);
  if (report.search)
    return QString("search: %1 pre-grasps closed, %2 stable, %3 fitting in %4 s; the best %5 shown%6")
        .arg(report.closed)
        .arg(report.stable)
        .arg(report.fitting)
        .arg(r.seconds, 0, 'f', 1)
        .arg(r.grasps.size())
        .arg(turned);
  return QString("%1 grasps%2 in %3 s; heading %4° estimated from %5 view%6; %7 samples and %8 annealing states, "
                 "%9 closed, %10 stable, %11 predicted to fit by the source's parts")
      .arg(r.grasps.size())
      .arg(turned)
      .arg(r.seconds, 0, 'f', 1)
      .arg(r.headingDeg, 0, 'f', 0)
      .arg(estimateViews)
      .arg(estimateViews == 1 ? "" : "s")
      .arg(r.stats.samples)
      .arg(r.stats.states)
      .arg(r.stats.closed)
      .arg(r.stats.stable)
      .arg(r.stats.predictedFit);
}

}  // namespace semgrasp::app
