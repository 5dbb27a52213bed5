#include "app/session/grasp_session.h"

#include <QMetaObject>

#include "core/common/figures.h"
#include "core/contact/pregrasp_spec.h"

namespace semgrasp::app {

GraspSession::GraspSession(std::shared_ptr<const HandModel> hand, QObject* parent) : QObject(parent), hand_(std::move(hand)) {
  state_ = hand_->stateFromDofs(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(static_cast<Eigen::Index>(hand_->dofs().size())));
  beforeClose_ = state_;
}

GraspSession::~GraspSession() {
  wanted_.reset();
  volumeJob_.reset();  // joins
}

std::shared_ptr<const GraspWorld> makeSessionWorld(std::shared_ptr<const HandModel> hand, const TriangleMesh& mesh) {
  return std::make_shared<const GraspWorld>(std::move(hand), mesh, WorldOptions{true, 0.0});
}

void GraspSession::setObject(ObjectModel object) {
  auto world = makeSessionWorld(hand_, object.mesh);
  setObject(std::make_shared<const ObjectModel>(std::move(object)), std::move(world));
}

void GraspSession::setObject(std::shared_ptr<const ObjectModel> object, std::shared_ptr<const GraspWorld> world) {
  if (!world) world = makeSessionWorld(hand_, object->mesh);
  object_ = std::move(object);
  world_ = std::move(world);
  placeOn({20.0, 180.0});  // palm toward the object, fingers open, in contact
  emit objectChanged();
}

void GraspSession::setParts(const std::vector<PartRegion>& parts) {
  if (!object_) return;
  auto changed = std::make_shared<ObjectModel>(*object_);  // whoever shares the old one keeps it
  changed->info.parts = parts;
  object_ = std::move(changed);
}

void GraspSession::setState(const HandState& state) {
  state_ = state;
  closed_ = false;
  graspShown_ = false;
  judge();
}

void GraspSession::setPregrasp(const HandState& state) {
  beforeClose_ = state;
  setState(state);
}

void GraspSession::showGrasp(const HandState& state) {
  beforeClose_ = state_ = state;
  closed_ = false;
  graspShown_ = true;  // before judge(): whoever answers changed() sees a grasp shown
  judge();
}

void GraspSession::placeOn(const ViewDirection& dir) {
  if (!object_) return;
  const Eigen::AlignedBox3d box = object_->mesh.bounds();
  // Aimed at the box centre, rolled a quarter-turn, open, in to contact: the app's start pose.
  setPregrasp(PregraspSpec::onViewSphere(*hand_, dir, box.center(), M_PI / 2, approachStartDistance(box, box.center()), {})
                  .moveIn(*world_));
}

bool GraspSession::close() {
  if (!world_) return false;
  beforeClose_ = state_;
  outcome_ = closeAndEvaluate(*world_, state_, params_);
  state_ = outcome_.grasp.state;
  ++generation_;  // the close computed the volume itself
  wanted_.reset();
  volumePending_ = false;
  closed_ = true;
  emit changed();
  emit volumeReady();
  return true;
}

QString GraspSession::closedSummary() const {
  if (!closed_) return {};
  return QString("closed: %1 contacts, epsilon %2")
      .arg(outcome_.grasp.contacts.size())
      .arg(QString::fromStdString(fixedFigure(outcome_.quality.epsilon, 4)));
}

void GraspSession::open() { setState(beforeClose_); }

void GraspSession::judge() {
  if (world_) {
    GraspEvalParams live = params_;
    live.quality.computeVolume = false;  // epsilon now; the volume follows (scheduleVolume)
    outcome_ = evaluateState(*world_, state_, live);
  }
  emit changed();
  scheduleVolume();
}

void GraspSession::scheduleVolume() {
  ++generation_;
  wanted_.reset();
  volumePending_ = world_ && outcome_.quality.epsilon > 0.0;
  if (volumePending_) wanted_ = std::make_unique<VolumeRequest>(VolumeRequest{world_, outcome_.grasp.contacts, generation_});
  startWantedVolume();
}

void GraspSession::startWantedVolume() {
  if (volumeJob_ || !wanted_) return;  // one at a time: the next starts when this one finishes
  std::shared_ptr<const VolumeRequest> request = std::move(wanted_);
  volumeGeneration_ = request->generation;
  // The job calls back on its own thread; the result is taken on this object's thread.
  volumeJob_ = std::make_unique<WorkerJob<GraspQuality>>(
      [request, params = params_](const Progress&) { return contactQuality(*request->world, request->contacts, params); },
      [this] { QMetaObject::invokeMethod(this, [this] { volumeFinished(); }, Qt::QueuedConnection); });
}

void GraspSession::volumeFinished() {
  if (!volumeJob_ || !volumeJob_->finished()) return;
  std::unique_ptr<WorkerJob<GraspQuality>> job = std::move(volumeJob_);
  if (job->result() && volumeGeneration_ == generation_) {
    outcome_.quality.volume = job->result()->volume;
    volumePending_ = false;
    emit volumeReady();
  }
  startWantedVolume();  // the hand moved on meanwhile: its newest state's volume next
}

}  // namespace semgrasp::app
