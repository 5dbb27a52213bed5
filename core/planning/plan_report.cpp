#include "core/planning/plan_report.h"

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/grasp/grasp_picture.h"
#include "core/grasp/internal/grasp_document.h"
#include "core/map/map_source.h"
#include "core/mesh/triangle_mesh.h"

namespace semgrasp {

namespace {
nlohmann::json dirJson(const ViewDirection& d) { return {{"lat_deg", d.latDeg}, {"lon_deg", d.lonDeg}}; }

nlohmann::json exemplarsJson(const PlanResult& r) {
  nlohmann::json a = nlohmann::json::array();
  for (const ExemplarUse& e : r.exemplars) a.push_back({{"entry", e.entry}, {"index", e.index}, {"adjusted", dirJson(e.adjusted)}});
  return a;
}
}  // namespace

DbGrasp graspRow(const GraspWorld& world, const ObjectModel& target, const std::string& task, const GraspOutcome& g,
                 const GraspEvalParams& params, double distance, bool constraintOk, double robustness) {
  DbGrasp row;
  row.robustness = robustness;
  row.object = target.info.name;
  row.objectHash = target.contentHash();
  row.label = task;
  row.epsilon = g.quality.epsilon;
  row.volume = g.quality.volume;
  row.distance = distance;
  nlohmann::json doc = json_io::graspDocument(world, target, g, params);
  doc["constraint_ok"] = constraintOk;
  doc["robustness"] = robustness >= 0.0 ? nlohmann::json(robustness) : nlohmann::json();
  row.grasp = doc.dump();
  return row;
}

std::string robustnessModelJson(const RobustnessParams& r) {
  return nlohmann::json{{"tries", r.tries},
                        {"sigma_m", r.error.sigmaM},
                        {"sigma_deg", r.error.sigmaRad * 180.0 / M_PI},
                        {"back_off_m", r.backOffM},
                        {"seed", r.seed},
                        {"model", "palm shifted by N(0, sigma_m^2) per world axis and turned about a uniform axis by N(0, sigma_deg^2); "
                                  "backed off, moved in to contact, closed; held = stable and fitting"}}
      .dump();
}

GraspOutcome inTargetFrame(const GraspOutcome& posed, double yawDeg) {
  const Eigen::Isometry3d unyaw(Eigen::AngleAxisd(-yawDeg * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  GraspOutcome own = posed;
  own.grasp.state.wrist = unyaw * own.grasp.state.wrist;
  for (auto* list : {&own.grasp.contacts, &own.grasp.tableContacts})
    for (auto& c : *list) {
      c.position = unyaw * c.position;
      c.normal = unyaw.linear() * c.normal;
      c.handPoint = unyaw * c.handPoint;
    }
  return own;
}

void adoptMapClass(ObjectModel& target, const AffordanceMap& map) {
  if (target.info.objectClass.empty()) {
    target.info.objectClass = map.meta.objectClass;
    return;
  }
  if (target.info.objectClass != map.meta.objectClass)
    throw InvalidArgument("the map is of class '" + map.meta.objectClass + "' (" + map.meta.objectName + ") but " +
                          target.info.name + " is a '" + target.info.objectClass + "'");
}

PriorChoice partPriorFor(const AffordanceMap& map, const ObjectModel& target, double yawDeg, const std::string& mode,
                         const std::string& modelsDir) {
  PriorChoice c;
  c.mode = mode;
  if (mode == "none") {
    c.note = "no part prior: ranked by eq. 1 alone";
  } else if (mode == "target") {
    if (target.info.parts.empty()) throw InvalidArgument("--target-parts: " + target.info.name + " has no part regions");
    c.prior.parts = target.info.parts;
    c.prior.bounds = target.mesh.bounds();
    c.prior.onTarget = true;
    c.prior.frame = Eigen::Isometry3d(Eigen::AngleAxisd(yawDeg * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
    c.note = "the target's own " + std::to_string(target.info.parts.size()) + " part regions";
  } else if (mode == "source" || mode == "registered") {
    try {
      const ObjectModel source = loadObject(map.meta.objectName, modelsDir);
      if (const std::string why = notBuiltOn(map.meta, source); !why.empty()) {
        c.note = "the map " + why + ": no part prior";
      } else {
        const bool registered = mode == "registered";
        c.prior = registered ? registeredPartPrior(source) : sourcePartPrior(source);
        c.note = std::to_string(source.info.parts.size()) + " part regions of " + source.info.name +
                 (registered ? ", carried over by registering its surface to the target's (per-axis scale, trimmed ICP, labels)"
                             : ", carried over by proportions and the target's geometry (symmetry, ends, section, waist, opening)");
      }
    } catch (const Error& e) {
      c.note = std::string("the source object could not be loaded (") + e.what() + "): no part prior";
    }
  } else {
    throw InvalidArgument("part prior '" + mode + "': use source, registered, target or none");
  }
  return c;
}

PlanReport planAndReport(const AffordanceMap& map, const std::string& mapPath, std::shared_ptr<const HandModel> hand,
                         const ObjectModel& target, const std::string& task, double yawDeg, const PlannerParams& p,
                         const std::string& method, const Progress& progress, const std::vector<std::string>& imagePaths,
                         const PriorChoice& prior) {
  PlanReport rep;
  const TriangleMesh posed = yawedMesh(target.mesh, yawDeg);
  rep.result = planSemanticGrasp(map, hand, posed, task, p, progress, prior.prior);
  rep.checkable = taskCheckable(task, target);
  const PlanResult& r = rep.result;
  // Constraint checks and stored grasps are in the target's own frame: undo the yaw.
  const Eigen::Isometry3d unyaw(Eigen::AngleAxisd(-yawDeg * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  const GraspWorld world(hand, posed, WorldOptions{p.table, 0.0});
  RobustnessParams rp = seededRobustness(p.robustness, p.seed);
  rp.threads = p.threads;
  const RobustnessParams rc = checkingRobustness(rp);  // fresh errors for the independent figure
  nlohmann::json grasps = nlohmann::json::array();
  for (size_t i = 0; i < r.grasps.size(); ++i) {
    const PlannedGrasp& g = r.grasps[i];
    const GraspOutcome own = inTargetFrame(g.outcome, yawDeg);
    ConstraintCheck c;
    double checkedRobustness = -1.0;
    if (rep.checkable) {
      c = checkTaskConstraint(task, target, *hand, own.grasp.state, own.grasp.contacts);
      // The independent figure: the same re-executions, judged by the target's own parts.
      const FitTest fits = [&](const HandState& s, const std::vector<Contact>& cs) {
        return checkTaskConstraintIn(task, target, *hand, unyaw, s, cs).ok;
      };
      if (rp.tries > 0 && g.openDofs.size() == static_cast<Eigen::Index>(hand->dofs().size()))
        checkedRobustness = measureRobustness(world, g.outcome.grasp.state, g.openDofs, p.grasp, rc, fits).fraction();
    } else {
      c.detail = target.info.name + " has no part regions for " + task;
    }
    rep.checkedRobustness.push_back(checkedRobustness);
    nlohmann::json j = json_io::graspDocument(world, target, g.outcome, p.grasp);
    j["distance"] = g.distance;
    j["exemplar"] = {{"entry", r.exemplars[g.exemplar].entry}, {"index", r.exemplars[g.exemplar].index}};
    j["constraint_ok"] = c.ok;
    j["constraint"] = c.detail;
    j["checkable"] = rep.checkable;
    j["predicted_fit"] = g.predictable ? nlohmann::json(g.predictedFit) : nlohmann::json();
    j["predicted"] = g.predicted;
    j["part_offset"] = g.partOffset;
    j["score"] = g.score;
    j["found_by"] = g.chain == -2 ? "refinement" : g.chain < 0 ? "sample" : "annealing";
    j["margin"] = g.margin;
    nlohmann::json open = nlohmann::json::object();  // the posture it closed from, per DOF (radians)
    for (size_t d = 0; d < hand->dofs().size() && static_cast<Eigen::Index>(d) < g.openDofs.size(); ++d)
      open[hand->dofs()[d].name] = g.openDofs[static_cast<Eigen::Index>(d)];
    j["pregrasp_dofs"] = open;
    j["robustness"] = g.robustness >= 0.0 ? nlohmann::json(g.robustness) : nlohmann::json();
    j["robustness_tries"] = g.robustnessTries;
    j["robustness_checked"] = checkedRobustness >= 0.0 ? nlohmann::json(checkedRobustness) : nlohmann::json();
    j["pose"] = j["wrist"];
    grasps.push_back(j);
    rep.rows.push_back(graspRow(world, target, task, own, p.grasp, g.distance, c.ok,
                                rep.checkable ? checkedRobustness : g.robustness));
    rep.checks.push_back(c);
    if (i < imagePaths.size() && !imagePaths[i].empty()) saveGraspImage(world, g.outcome, imagePaths[i]);
  }
  nlohmann::json doc = {{"target", target.info.name},
              {"task", task},
              {"yaw_deg", yawDeg},
              {"seed", p.seed},
              {"map", mapPath},
              {"exemplar", {{"entry", r.exemplarEntry}, {"index", r.exemplarIndex}, {"direction", dirJson(r.exemplar.placement->direction)}}},
              {"exemplars", exemplarsJson(r)},
              {"estimate",
               {{"method", method}, {"initial", dirJson(p.initial)}, {"estimated", dirJson(r.estimate.direction)},
                {"heading_deg", r.headingDeg}, {"adjusted", dirJson(r.adjusted)}}},
              {"stats",
               {{"states", r.stats.states}, {"collisions", r.stats.collisions}, {"backed_off", r.stats.backedOff},
                {"samples", r.stats.samples}, {"closed", r.stats.closed}, {"with_contacts", r.stats.withContacts},
                {"stable", r.stats.stable}, {"predicted_fit", r.stats.predictedFit}, {"refined", r.stats.refined},
                {"reexecuted", r.stats.reexecuted}, {"restarts", r.stats.restarts},
                {"collision_work", r.stats.collisionWork}}},
              {"robustness_model", nlohmann::json::parse(robustnessModelJson(rp))},
              {"robustness_checked_seed", rc.seed},
              {"part_prior", {{"mode", prior.mode.empty() ? "none" : prior.mode}, {"note", prior.note}}},
              {"checkable", rep.checkable},
              {"grasps", grasps},
              {"seconds", r.seconds}};
  if (r.grasps.empty()) doc["reason"] = r.reason;
  nlohmann::json placed = nlohmann::json::array();  // where the planner thought the parts are (its parts frame)
  for (size_t i = 0; i < r.parts.parts.size(); ++i) {
    const PartRegion& part = r.parts.parts[i];
    placed.push_back({{"name", part.name},
                      {"min", {part.box.min().x(), part.box.min().y(), part.box.min().z()}},
                      {"max", {part.box.max().x(), part.box.max().y(), part.box.max().z()}},
                      {"ends_measured", i < r.parts.measured.size() && r.parts.measured[i]}});
  }
  doc["part_prior"]["parts"] = placed;
  doc["part_prior"]["centred"] = {r.parts.centred[0], r.parts.centred[1]};
  const nlohmann::json params{{"seed", p.seed}, {"iterations", p.iterations}, {"chains", p.chains}, {"alpha", p.alpha},
                              {"offset_weight", p.offsetWeight}, {"max_exemplars", p.maxExemplars},
                              {"samples", p.samples}, {"part_weight", p.partWeight}, {"fit_first", p.fitFirst},
                              {"part_prior", prior.mode.empty() ? "none" : prior.mode},
                              {"method", method}, {"yaw_deg", yawDeg}, {"table", p.table},
                              {"initial", dirJson(p.initial)}, {"friction", p.grasp.friction},
                              {"refine_rounds", p.refineRounds}, {"refine_size", p.refineSize},
                              {"robust_candidates", p.robustCandidates}, {"similarity_weight", p.similarityWeight},
                              {"confirm_tries", p.confirmTries}, {"max_confirmations", p.maxConfirmations},
                              {"centre_on_margin", p.centreOnMargin},
                              {"robustness", nlohmann::json::parse(robustnessModelJson(rp))}};
  for (size_t i = 0; i < rep.rows.size(); ++i) {
    const ExemplarUse& e = r.exemplars[r.grasps[i].exemplar];
    const nlohmann::json source{{"map", mapPath}, {"source_object", map.meta.objectName}, {"source_hash", map.meta.objectHash},
                                {"exemplar_entry", e.entry}, {"exemplar_index", e.index}};
    rep.rows[i].source = source.dump();
    rep.rows[i].params = params.dump();
  }
  rep.json = doc.dump();
  return rep;
}

}  // namespace semgrasp
