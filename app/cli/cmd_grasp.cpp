// semgrasp grasp: place the Barrett hand, close it on an object, and report joints, contacts,
// the 96 tactile readings, epsilon and volume.
#include <cstdio>
#include <filesystem>

#include "app/cli/commands.h"
#include "app/cli/grasp_io.h"
#include "app/cli/output.h"
#include "app/cli/robustness_io.h"
#include "core/common/error.h"
#include "core/common/figures.h"
#include "core/grasp/task_constraints.h"
#include "core/planning/plan_report.h"

namespace semgrasp::cli {
namespace {

int run(const Args& args) {
  const ObjectModel object = loadObject(args.required("object"), modelsDirFrom(args));
  const auto hand = HandModel::load(args.str("hand", HandModel::defaultPath()));
  const GraspWorld world(hand, object.mesh, worldOptions(args));
  const GraspEvalParams params = graspEvalParams(args);
  const Pregrasp pre = pregraspFromArgs(args, *hand, object);
  const GraspOutcome g = runGrasp(world, pre, params);
  std::printf("%s, %s (%s)\n", object.info.name.c_str(), pre.description.c_str(),
              world.options().table ? "on the table" : "no table");
  printGrasp(world, g);
  nlohmann::json j = graspJson(world, object, g, params);
  if (args.has("task")) {
    const ConstraintCheck c = checkTaskConstraint(args.str("task"), object, *hand, g.grasp.state, g.grasp.contacts);
    std::printf("task %s: %s (%s)\n", args.str("task").c_str(), c.ok ? "constraint holds" : "constraint FAILS", c.detail.c_str());
    j["task"] = args.str("task");
    j["constraint_ok"] = c.ok;
    j["constraint"] = c.detail;
  }
  const RobustnessParams rp = robustnessParams(args, 0);
  if (rp.tries > 0) {
    // Re-executed from the pre-grasp's posture; with --task, held means stable and fitting.
    FitTest fits;
    if (args.has("task"))
      fits = [&](const HandState& s, const std::vector<Contact>& c) {
        return checkTaskConstraint(args.str("task"), object, *hand, s, c).ok;
      };
    RobustnessTry picture;
    if (args.has("robustness-images")) {
      const std::string dir = args.str("robustness-images");
      std::filesystem::create_directories(dir);
      picture = [&](int i, const GraspResult& tried, double eps, bool held) {
        GraspOutcome o;
        o.grasp = tried;
        o.quality.epsilon = eps;
        char name[64];
        std::snprintf(name, sizeof name, "/try_%02d_%s.png", i, held ? "held" : "failed");
        saveGraspImage(world, o, dir + name);
        std::string why = eps > 0.0 ? "stable" : "not stable";
        if (args.has("task")) why += "; " + checkTaskConstraint(args.str("task"), object, *hand, tried.state, tried.contacts).detail;
        std::printf("  try %2d: %s, epsilon %s (%s) -> %s%s\n", i, held ? "held" : "failed", fixedFigure(eps, 4).c_str(), why.c_str(),
                    dir.c_str(), name);
      };
    }
    const Robustness r = measureRobustness(world, g.grasp.state, hand->dofsOf(pre.state), params, rp, fits, picture);
    std::printf("robustness %s: %d of %d re-executions held (%s), %d stable, mean epsilon %s; %s\n",
                fixedFigure(r.fraction(), 2).c_str(), r.held, r.tries, args.has("task") ? "stable and fitting the task" : "stable",
                r.stable, fixedFigure(r.meanEpsilon, 4).c_str(),
                describeRobustness(rp).c_str());
    j["robustness"] = {{"fraction", r.fraction()}, {"held", r.held}, {"stable", r.stable}, {"tries", r.tries},
                       {"mean_epsilon", r.meanEpsilon}, {"model", nlohmann::json::parse(robustnessModelJson(rp))}};
  }
  if (args.has("json")) {
    writeJson(args.str("json"), j);
    std::printf("grasp -> %s\n", args.str("json").c_str());
  }
  if (args.has("image")) {
    int w = 900, h = 700;
    if (args.has("size") && (std::sscanf(args.str("size").c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16))
      throw UsageError("--size takes WIDTHxHEIGHT, e.g. 900x700");
    saveGraspImage(world, g, args.str("image"), w, h);
    std::printf("picture -> %s\n", args.str("image").c_str());
  }
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{
    "grasp", "close the Barrett hand on an object: joints, contacts, 96 tactile readings, epsilon, volume",
    {{Options{{"object", "OBJECT", "", "the object to grasp", true}} + pregraspOptions() +
      Options{{"task", "LABEL", "", "also check the task's constraint"}} + robustnessOptions(0) +
      Options{Option("robustness-images", "DIR", "", "a picture of every re-execution, named try_NN_held|failed.png").under("robustness"),
              {"json", "FILE", "", "write the grasp document"},
              {"image", "PNG", "", "picture of the grasp"},
              Option("size", "WxH", "900x700", "its size in pixels").under("image"),
              modelsOption(),
              handOption()}}},
    "--approach: palm on the view sphere (degrees; lat 0 = horizon), approach axis at the object's centre,\n"
    "moved in along it until the hand touches; --pose: wrist (hand root link) pose in the object frame, used as is.\n"
    "--task: also check a task's constraint (pour-water, answer-call, pull-push, push-sideways, hold-and-drill).\n"
    "--robustness N: re-execute the grasp N times with the wrist moved by a seeded error (--pose-error), backed off,\n"
    "moved in to contact and closed; the fraction that stays stable (and, with --task, fits) is its robustness.",
    run});

}  // namespace
}  // namespace semgrasp::cli
