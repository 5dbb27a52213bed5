// semgrasp eval-parts: how well the part prior carries a source's parts onto targets, by rules
// and by registration, against each target's own parts (core/planning/part_agreement.h). The
// heading is the true one, so this measures the carrying alone, not step 2.
#include <chrono>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/cli/plan_table.h"
#include "core/common/error.h"
#include "core/mesh/surface_samples.h"
#include "core/planning/part_agreement.h"
#include "core/planning/part_prior.h"

namespace semgrasp::cli {
namespace {

struct Method {
  const char* name;
  PartPrior prior;
  double iouSum = 0.0, msSum = 0.0;
  int parts = 0, runs = 0;
};

nlohmann::json boxJson(const Eigen::AlignedBox3d& b) {
  return {{"min", {b.min().x(), b.min().y(), b.min().z()}}, {"max", {b.max().x(), b.max().y(), b.max().z()}}};
}

int run(const Args& args) {
  const std::string models = modelsDirFrom(args);
  const ObjectModel source = loadObject(args.required("source"), models);
  if (source.info.parts.empty()) throw InvalidArgument(source.info.name + " has no part regions to carry over");
  std::vector<std::string> names = args.positionals();
  if (names.empty())
    for (const auto& n : listObjects(models)) {
      const ObjectModel o = loadObject(n, models);
      if (o.info.role == "target" && o.info.objectClass == source.info.objectClass) names.push_back(n);
    }
  const std::vector<double> yaws = parseYawList(args.str("yaws", "0"));
  std::vector<Method> methods{{"rules", sourcePartPrior(source)}, {"registered", registeredPartPrior(source)}};
  nlohmann::json rows = nlohmann::json::array();
  int worse = 0, compared = 0;
  std::printf("%-24s %5s %-12s %6s | %-20s | %-20s\n", "target", "yaw", "part", "own", "rules: IoU, centre", "registered: IoU, centre");
  for (const auto& name : names) {
    const ObjectModel target = loadObject(name, models);
    // A bare mesh has neither parts nor class: say the first, which is what it lacks here.
    if (target.info.parts.empty())
      throw InvalidArgument(target.info.name + " has no part regions to compare with (a bare mesh has none: give an object folder)");
    if (target.info.objectClass != source.info.objectClass)
      throw InvalidArgument(target.info.name + " is a '" + target.info.objectClass + "', " + source.info.name + " a '" +
                            source.info.objectClass + "'");
    const std::vector<Eigen::Vector3d> surface = surfaceSamples(target.mesh, kAgreementSamples, kAgreementSeed);  // once for every yaw and method
    for (double yaw : yaws) {
      const TriangleMesh posed = yawedMesh(target.mesh, yaw);
      std::vector<std::vector<PartAgreement>> found;
      for (Method& m : methods) {
        const auto t0 = std::chrono::steady_clock::now();
        const PlacedParts placed = placeParts(m.prior, posed, yaw);
        m.msSum += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        ++m.runs;
        found.push_back(partAgreement(surface, target.info.parts, placed.parts));
      }
      for (size_t i = 0; i < found[0].size() && i < found[1].size(); ++i) {
        const PartAgreement &a = found[0][i], &b = found[1][i];
        std::printf("%-24s %5.0f %-12s %6d | %5.2f %8.1f mm     | %5.2f %8.1f mm\n", target.info.name.c_str(), yaw, a.name.c_str(),
                    a.ownSamples, a.iou, 1e3 * a.centreErrorM, b.iou, 1e3 * b.centreErrorM);
        methods[0].iouSum += a.iou;
        methods[1].iouSum += b.iou;
        ++methods[0].parts;
        ++methods[1].parts;
        ++compared;
        worse += b.iou < a.iou - 0.05;
        rows.push_back({{"target", target.info.name}, {"yaw_deg", yaw}, {"part", a.name}, {"own_samples", a.ownSamples},
                        {"own", boxJson(a.own)},
                        {"rules", {{"iou", a.iou}, {"centre_error_m", a.centreErrorM}, {"box", boxJson(a.placed)}}},
                        {"registered", {{"iou", b.iou}, {"centre_error_m", b.centreErrorM}, {"box", boxJson(b.placed)}}}});
      }
    }
  }
  nlohmann::json summary;
  for (const Method& m : methods) {
    const double mean = m.parts ? m.iouSum / m.parts : 0.0, ms = m.runs ? m.msSum / m.runs : 0.0;
    std::printf("%-10s mean IoU %.3f over %d parts, %.1f ms per placement\n", m.name, mean, m.parts, ms);
    summary[m.name] = {{"mean_iou", mean}, {"parts", m.parts}, {"ms_per_placement", ms}};
  }
  std::printf("registered is worse than rules by more than 0.05 IoU on %d of %d parts\n", worse, compared);
  summary["registered_worse"] = worse;
  if (args.has("json"))
    writeJson(args.str("json"), {{"format", "semgrasp-eval-parts"}, {"version", 1}, {"source", source.info.name},
                                 {"rows", rows}, {"summary", summary}});
  return 0;
}

SEMGRASP_COMMAND(CommandInfo{
    "eval-parts", "measure how well the source's parts are carried onto targets: by rules and by registration",
    {{Options{Option("source", "OBJECT", "", "the object whose parts are carried over (a map's source)", true),
              {"yaws", "DEG,...", "0", "the targets' headings, known exactly"},
              {"json", "FILE", "", "write the rows as JSON"},
              modelsOption()},
      "[TARGET...]"}},
    "Each TARGET (default: the bundled targets of the source's class) must have its own part regions. Per part,\n"
    "IoU is over the target's surface samples inside its own box and inside the placed one; centre is the distance\n"
    "between the two boxes' centres. The heading is the true one, so step 2 plays no part.",
    run});

}  // namespace
}  // namespace semgrasp::cli
