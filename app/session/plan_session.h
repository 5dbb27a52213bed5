#pragma once
// Planning on a target, without a window: the target object itself (loaded once from whatever the
// person gave: a bundled name, a saved object, an object folder, an object.json or a bare mesh),
// one plan or search at a time on a worker thread, its report, the result being shown and its
// exemplar, and Accept into a grasp database. The main window shows it; tests drive it alone.
//
// The object a result is shown on is the one that was planned on (resultTarget()), never reloaded
// by its name: a folder or a bare mesh has no name to be found by. A plan or search poses it turned
// by the target yaw about +z, as `semgrasp plan --yaw` does, and its grasps are shown on it turned
// (resultPosedTarget()); the database keeps them on the unturned object, as plan --yaw --db does.
#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

#include "app/session/frame_session.h"
#include "app/session/worker_job.h"
#include "core/grasp/grasp_record.h"
#include "core/hand/hand_model.h"
#include "core/map/affordance_map.h"
#include "core/mesh/object_model.h"
#include "core/planning/grasp_sweep.h"
#include "core/planning/plan_report.h"
#include "core/planning/search_report.h"
#include "core/render/depth_image.h"

namespace semgrasp::app {

class PlanSession : public QObject {
  Q_OBJECT

 public:
  explicit PlanSession(std::shared_ptr<const HandModel> hand, QObject* parent = nullptr);
  ~PlanSession() override;  // cancels a running job and waits for it

  // The target. `key` is what the person gave (name or path); the object is loaded once and kept.
  // A target without a class takes `map`'s (a bare scan). False with `error` set when it cannot
  // be loaded; the target is then as it was.
  // A bare mesh too large to be in metres is opened in the first unit that fits (loadInOtherUnits),
  // and targetNote() says which.
  bool openTarget(const QString& key, const AffordanceMap* map, QString* error);
  const QString& targetNote() const { return targetNote_; }  // empty unless the target was rescaled
  const std::shared_ptr<const ObjectModel>& target() const { return target_; }
  const QString& targetKey() const { return targetKey_; }

  // One job at a time, on target(): false with `error` when one runs, there is no target, or the
  // map has no such task. A plan works on `map` as it is now (the person may keep editing theirs).
  // With `frame`, step 2 is the frame's estimate on `map` (as plan --depth: the hand starts from
  // the frame's view direction, the frame's one-view method) instead of rendered views.
  bool startPlan(std::shared_ptr<const AffordanceMap> map, const QString& mapPath, const QString& task, QString* error,
                 const std::optional<FrameStep>& frame = std::nullopt);
  bool startSearch(const QString& task, const SweepParams& params, QString* error);
  bool startSearch(const QString& task, QString* error) { return startSearch(task, searchParams_, error); }
  // The search's grid: eval-plan's ceiling on the target's own frame (tableCeilingSweep) by default.
  void setSearchParams(const SweepParams& p) { searchParams_ = p; }
  // The planner's budget and ranking (defaults: as Table 1 is planned); step 2's estimator is
  // kDefaultPlanMethod at the map's step, or a frame's own method.
  void setPlannerParams(const PlannerParams& p) { plannerParams_ = p; }
  // How far the next plan or search turns the target (and its table) about +z, in degrees as
  // `plan --yaw` takes it; 0 by default. A plan poses it so (planAndReport) and estimates its
  // heading; a search sweeps it unturned, as `semgrasp search` does, and turns its grasps with it.
  void setTargetYawDeg(double yawDeg);
  double targetYawDeg() const { return yawDeg_; }
  const std::shared_ptr<const ObjectModel>& posedTarget() const { return posedTarget_; }  // target() turned so (yawedObject)
  void cancel();
  bool running() const { return job_ != nullptr; }
  double progress() const;          // 0..1 of the running job, 0 when none
  bool waitForJob(int timeoutMs);   // runs the event loop until the job is done; false on timeout

  // The last finished job: its report (null after a cancel or a failure: status() says why), the
  // object its grasps are on and, for a plan, the map copy its exemplars refer to.
  const PlanReport* report() const { return report_.get(); }
  const std::shared_ptr<const ObjectModel>& resultTarget() const { return resultTarget_; }
  const std::shared_ptr<const AffordanceMap>& resultMap() const { return resultMap_; }
  const QString& status() const { return status_; }  // "cancelled", "planning failed: …" or the summary
  const QString& resultFrame() const { return resultFrame_; }  // the frame step 2 came from; empty: rendered views
  int resultCount() const;
  // What the last job's grasps stand on: resultTarget() turned by resultYawDeg() (yawedObject;
  // resultTarget() itself at yaw 0). report()->result.grasps are on it, as plan --yaw reports
  // them; report()->rows and checks are on resultTarget(), in its own frame.
  const std::shared_ptr<const ObjectModel>& resultPosedTarget() const { return resultPosed_; }
  double resultYawDeg() const { return resultYaw_; }
  // `object` is the last job's target turned: what is shown, not an object to set up or save.
  bool isTurnedResult(const ObjectModel* object) const;

  // The result being shown (-1: none). A search's grasps have no exemplar.
  bool show(int rank);
  int shown() const { return shown_; }
  struct Exemplar {
    GraspRecord grasp;
    ViewDirection direction;  // of its map entry
  };
  std::optional<Exemplar> exemplarOf(int rank) const;

  // Step 2 of the last plan as a person checks it: each view the estimator took of the target (the
  // hand's camera from the initial pose, then from each of the method's orbit motions) and its
  // feature, beside the map entry that view is matched to when the estimate is the chosen entry
  // (that entry moved on the map's grid as the hand was), with the chi-square between the two.
  // Their sum is the estimator's score of the chosen entry. Rendered on the worker, by the
  // estimator's renderer, after the plan. None after a search or a plan from a frame (the frame
  // is its one view: FrameSession shows it).
  struct EstimateView {
    ViewDirection from;                // where the camera looked from (world)
    int dLatSteps = 0, dLonSteps = 0;  // the hand motion that took it, in map steps (0, 0: the initial pose)
    DepthImage live;                   // what the camera saw from there
    Feature liveFeature;
    size_t entry = 0;                  // the entry of resultMap() it is matched to
    double chi2 = 0.0;                 // chi2Distance(liveFeature, that entry's feature)
  };
  struct ApproachView {
    std::vector<EstimateView> views;  // in the estimator's order: the initial pose's first
    size_t entry = 0;                 // the chosen entry (views[0].entry)
    double estimateDistance = 0.0;    // the estimator's own score of it
  };
  const std::optional<ApproachView>& approachView() const { return approach_; }

  // Stores result `rank` in the grasp database at `dbPath` (created with its folder if need be), on
  // the unturned target (report()->rows), as plan --yaw --db stores it.
  bool accept(int rank, const QString& dbPath, QString* error);
  bool accept(int rank, QString* error) { return accept(rank, databasePath_, error); }
  void setDatabasePath(const QString& path) { databasePath_ = path; }
  const QString& databasePath() const { return databasePath_; }  // where Accept stores

  // The targets a person is offered for a map of `objectClass` (listTargetsOfClass), listed once
  // per class; forgetTargets() after an object is saved, so the next call lists it too.
  const QStringList& targetsOfClass(const std::string& objectClass);
  void forgetTargets() { targetsClass_.reset(); }
  // The object a stored grasp names, if this session holds it (the last result's target or the
  // open target) with that content: a folder or a bare mesh cannot be found again by its name.
  std::shared_ptr<const ObjectModel> heldObject(const std::string& name, const std::string& contentHash) const;

 signals:
  void progressed(double fraction);  // while a job runs
  void finished();                   // a job ended: report() is new, or status() says why there is none

 private:
  struct JobResult {
    PlanReport report;
    std::optional<ApproachView> approach;
  };
  bool begin(std::shared_ptr<const ObjectModel> object, std::function<JobResult(const Progress&)> work, QString* error);
  void jobFinished();
  void jobProgressed();

  std::shared_ptr<const HandModel> hand_;
  PlannerParams plannerParams_;
  SweepParams searchParams_ = tableCeilingSweep();
  double yawDeg_ = 0.0;
  QString databasePath_;
  std::optional<std::string> targetsClass_;  // the class targets_ lists
  QStringList targets_;
  std::shared_ptr<const ObjectModel> target_, posedTarget_;
  QString targetKey_;
  QString targetNote_;
  std::unique_ptr<WorkerJob<JobResult>> job_;
  std::shared_ptr<const ObjectModel> jobTarget_, jobPosed_;
  double jobYaw_ = 0.0;
  std::shared_ptr<const AffordanceMap> jobMap_;
  QString jobFrame_;
  std::unique_ptr<PlanReport> report_;
  std::optional<ApproachView> approach_;
  std::shared_ptr<const ObjectModel> resultTarget_, resultPosed_;
  double resultYaw_ = 0.0;
  std::shared_ptr<const AffordanceMap> resultMap_;
  QString resultFrame_;
  QString status_;
  int shown_ = -1;
};

// " turned 94.0°" for a target turned so about +z, nothing at yaw 0: for captions and summaries.
QString turnedWords(double yawDeg);

// The panel's summary line of a finished report, on a target turned `yawDeg`.
QString planSummary(const PlanReport& report, size_t estimateViews, double yawDeg = 0.0);  // views: how many step 2 took

}  // namespace semgrasp::app
