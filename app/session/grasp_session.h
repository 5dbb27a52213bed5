#pragma once
// The session a person works in, without a window: the object, the hand, their world, the hand's
// state and its outcome (contacts, tactile readings, epsilon at once and the volume a moment later,
// off the caller's thread). The main window shows it; tests drive it alone.
#include <QObject>
#include <QString>
#include <memory>

#include "app/session/worker_job.h"
#include "core/geometry/view_sphere.h"
#include "core/grasp/grasp_outcome.h"
#include "core/mesh/object_model.h"

namespace semgrasp::app {

// The world the session judges grasps in (self-collision on, no clearance): one definition, so a
// map document's world of its source and the session's own agree.
std::shared_ptr<const GraspWorld> makeSessionWorld(std::shared_ptr<const HandModel> hand, const TriangleMesh& mesh);

class GraspSession : public QObject {
  Q_OBJECT

 public:
  explicit GraspSession(std::shared_ptr<const HandModel> hand, QObject* parent = nullptr);
  ~GraspSession() override;  // waits for a volume still being computed

  const std::shared_ptr<const HandModel>& hand() const { return hand_; }
  const ObjectModel* object() const { return object_.get(); }
  const std::shared_ptr<const ObjectModel>& sharedObject() const { return object_; }  // null without one
  // Shared, so a volume job or a picture may outlive the next setObject.
  const std::shared_ptr<const GraspWorld>& world() const { return world_; }
  const HandState& state() const { return state_; }
  const HandState& beforeClose() const { return beforeClose_; }  // the pre-grasp the last close started from
  const GraspOutcome& outcome() const { return outcome_; }
  const GraspEvalParams& params() const { return params_; }
  bool closed() const { return closed_; }  // outcome() is a closed grasp: closed, not moved since
  // A grasp is what the person looks at: one just closed, or one put back by showGrasp (a plan
  // result, an authored or a stored grasp), the hand not moved since. A hand that merely touches
  // the object is not one.
  bool showsGrasp() const { return closed_ || graspShown_; }
  QString closedSummary() const;  // "closed: 3 contacts, epsilon 0.1234"; empty unless closed()
  bool volumePending() const { return volumePending_; }  // the current state's volume is not in outcome() yet

  // The object the hand works on, its hand placed as `semgrasp grasp --approach 20,180 --roll 90`.
  void setObject(ObjectModel object);
  // The same with an object and its world already built (a map document's source): shared, not copied.
  void setObject(std::shared_ptr<const ObjectModel> object, std::shared_ptr<const GraspWorld> world = nullptr);
  // The object's part regions (not its mesh: the world and the content hash stay).
  void setParts(const std::vector<PartRegion>& parts);
  void setState(const HandState& state);     // moves the hand and judges it as it stands
  void setPregrasp(const HandState& state);  // as setState, and the state open() returns to
  void showGrasp(const HandState& state);    // as setPregrasp, and showsGrasp() until the hand moves
  void placeOn(const ViewDirection& dir);    // fingers open, palm from `dir`, moved in to contact
  bool close();                              // auto-grasp from the current state; false without an object
  void open();                               // back to beforeClose()

 signals:
  void objectChanged();  // another object (setObject), its hand already placed: changed() came first
  void changed();      // state, contacts, tactile and epsilon are new
  void volumeReady();  // outcome().quality.volume is now that of the current contacts

 private:
  void judge();
  void scheduleVolume();
  void startWantedVolume();
  void volumeFinished();

  std::shared_ptr<const HandModel> hand_;
  std::shared_ptr<const ObjectModel> object_;  // shared with a map document when it is its source
  std::shared_ptr<const GraspWorld> world_;
  HandState state_, beforeClose_;
  GraspOutcome outcome_;
  GraspEvalParams params_;
  bool closed_ = false;
  bool graspShown_ = false;  // by showGrasp, until the next move
  // One volume at a time, and only the newest request waits: the hand moves faster than qhull.
  struct VolumeRequest {
    std::shared_ptr<const GraspWorld> world;
    std::vector<Contact> contacts;
    unsigned generation = 0;
  };
  std::unique_ptr<WorkerJob<GraspQuality>> volumeJob_;
  unsigned volumeGeneration_ = 0;  // of the running job
  std::unique_ptr<VolumeRequest> wanted_;
  unsigned generation_ = 0;  // a volume is shown only for the state it was asked for
  bool volumePending_ = false;
};

}  // namespace semgrasp::app
