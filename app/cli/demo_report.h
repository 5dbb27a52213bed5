#pragma once
// The demo's report: a Markdown page (report.md in the output folder) with the exemplars, the
// approach-direction table and the planning table, each planned row with pictures of its top two
// grasps. Image paths in the JSON are relative to the report.
#include <nlohmann/json.hpp>
#include <string>

namespace semgrasp::cli {

// `exemplars`: [{source, task, ok, epsilon, comment, image}]; `approach`: the approach rows
// (may be empty); `plan`: the plan-table rows (may be empty); `summary`: free lines at the top.
std::string demoReportMarkdown(const nlohmann::json& exemplars, const nlohmann::json& approach, const nlohmann::json& plan,
                               const nlohmann::json& summary);

}  // namespace semgrasp::cli
