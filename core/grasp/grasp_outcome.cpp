#include "core/grasp/grasp_outcome.h"

#include <chrono>

namespace semgrasp {

namespace {
double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

GraspQuality contactQuality(const GraspWorld& world, const std::vector<Contact>& contacts,
                            const GraspEvalParams& params) {
  std::vector<WrenchContact> wc;
  wc.reserve(contacts.size());
  for (const Contact& c : contacts) wc.push_back({c.position, c.normal, params.friction});
  return evaluateGraspQuality(wc, world.centerOfMass(), world.maxRadius(), params.quality);
}

namespace {

// The tactile readings and the quality of o.grasp (its state and contacts); a hand that collides
// at the start gets epsilon 0 and `collisionReason`, whatever its contacts say.
void judge(const GraspWorld& world, const GraspEvalParams& params, const std::string& collisionReason, GraspOutcome& o) {
  auto t = std::chrono::steady_clock::now();
  o.tactile = readTactile(world, o.grasp.state);
  o.tactileContacts = tactileContacts(world.hand(), o.grasp.state, o.tactile);
  o.tactileSeconds = since(t);
  t = std::chrono::steady_clock::now();
  o.quality = contactQuality(world, o.grasp.contacts, params);
  o.qualitySeconds = since(t);
  if (!o.grasp.startCollisions.empty()) {
    o.quality.epsilon = 0.0;
    o.quality.forceClosure = false;
    o.quality.reason = collisionReason;
  }
}

}  // namespace

GraspOutcome closeAndEvaluate(const GraspWorld& world, const HandState& pregrasp, const GraspEvalParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  GraspOutcome o;
  o.grasp = autoGrasp(world, pregrasp, params.autoGrasp);
  o.graspSeconds = o.grasp.seconds;
  judge(world, params,
        o.grasp.startCollisions.empty() ? std::string()
                                        : "the hand collides with the " + o.grasp.startObstacles.front() + " at the start pose (" +
                                              o.grasp.startCollisions.front() + ")",
        o);
  o.seconds = since(t0);
  return o;
}

GraspOutcome evaluateState(const GraspWorld& world, const HandState& state, const GraspEvalParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  GraspOutcome o;
  o.grasp.state = state;
  o.grasp.startCollisions = world.collidingLinks(state);
  o.grasp.contacts = findContacts(world, state, params.autoGrasp, &o.grasp.tableContacts);
  o.grasp.seconds = since(t0);
  o.graspSeconds = o.grasp.seconds;
  judge(world, params,
        o.grasp.startCollisions.empty() ? std::string()
                                        : "the hand penetrates the object or the table (" + o.grasp.startCollisions.front() + ")",
        o);
  o.seconds = since(t0);
  return o;
}

}  // namespace semgrasp
