#include "app/cli/demo_report.h"

#include <cstdio>

namespace semgrasp::cli {
namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string shortest(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string picture(const nlohmann::json& j) {
  if (!j.contains("image")) return "";
  return "<img src=\"" + j.at("image").get<std::string>() + "\" width=\"220\">";
}

}  // namespace

std::string demoReportMarkdown(const nlohmann::json& exemplars, const nlohmann::json& approach, const nlohmann::json& plan,
                               const nlohmann::json& summary) {
  std::string md = "# SemGrasp demo report\n\n";
  for (const auto& line : summary) md += "- " + line.get<std::string>() + "\n";
  md += "\n## Exemplar grasps (authored from each source's exemplars.txt)\n\n| source | task | ε | grasp | picture |\n|---|---|---|---|---|\n";
  for (const auto& e : exemplars)
    md += "| " + e.at("source").get<std::string>() + " | " + e.at("task").get<std::string>() + " | " +
          (e.at("ok").get<bool>() ? fixed(e.at("epsilon").get<double>(), 4) : "not authored") + " | " +
          e.at("comment").get<std::string>() + " | " + picture(e) + " |\n";
  if (!approach.empty()) {
    md += "\n## Approach-direction accuracy\n\n% of trials with an error under 10° and 20°, and ms per query. A target "
          "that looks the same after a turn about the vertical has as many correct directions; the last two columns "
          "judge each estimate against the nearest of them (the same as the plain figures for a target with none).\n\n"
          "| source | target | method | yaw | < 10° | < 20° | ms | symmetry | < 10°, up to it | < 20°, up to it |\n"
          "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : approach) {
      const auto& sym = r.at("up_to_symmetry");
      const int order = r.at("symmetry_order").get<int>();
      md += "| " + r.at("source").get<std::string>() + " | " + r.at("target").get<std::string>() + " | " +
            r.at("method").get<std::string>() + " | " + shortest(r.at("yaw_deg").get<double>()) + " | " +
            fixed(100 * r.at("within_10_deg").get<double>(), 1) + " | " + fixed(100 * r.at("within_20_deg").get<double>(), 1) +
            " | " + fixed(r.at("ms_per_query").get<double>(), 2) + " | " + (order > 1 ? std::to_string(order) + " turns" : "none") +
            " | " + fixed(100 * sym.at("within_10_deg").get<double>(), 1) + " | " + fixed(100 * sym.at("within_20_deg").get<double>(), 1) +
            " |\n";
    }
  }
  if (!plan.empty()) {
    md += "\n## Planned semantic grasps (the paper's Table 1)\n\nEach grasp: ε / eq. 1 distance (m) / whether the task "
          "constraint holds, checked from the target's part regions.\n\n"
          "| target | task | yaw | #1 | #2 | s | pictures |\n|---|---|---|---|---|---|---|\n";
    for (const auto& r : plan) {
      std::string cells[2] = {"none", "none"}, pics;
      const auto& gs = r.at("grasps");
      for (size_t i = 0; i < gs.size() && i < 2; ++i) {
        const auto& g = gs[i];
        cells[i] = fixed(g.at("epsilon").get<double>(), 4) + " / " + fixed(g.at("distance").get<double>(), 3) + " / " +
                   (g.at("constraint_ok").get<bool>() ? "ok" : "**FAIL**");
        pics += picture(g);
      }
      if (gs.empty() && r.contains("reason")) cells[0] = r.at("reason").get<std::string>();
      md += "| " + r.at("target").get<std::string>() + " | " + r.at("task").get<std::string>() + " | " +
            shortest(r.at("yaw_deg").get<double>()) + " | " + cells[0] + " | " + cells[1] + " | " +
            fixed(r.at("seconds").get<double>(), 1) + " | " + pics + " |\n";
    }
  }
  return md;
}

}  // namespace semgrasp::cli
