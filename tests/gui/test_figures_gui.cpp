// One rounding for the figures a person reads (core/common/figures.h): the database panel and
// `semgrasp db list` show the same ε and robustness for the same stored grasps, ties included.
// A robustness of 10 of 16 tries is 0.625: 0.63 in both (printf alone says 0.62, Qt 0.63).
#include <gtest/gtest.h>

#include <QTableWidget>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/database/grasp_database.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_support.h"
#include "widgets/database_panel.h"
#include "widgets/planning_panel.h"

namespace semgrasp {
namespace {

// The word after `key` in `line` ("epsilon 0.0313  robustness 0.63" -> "0.63" for "robustness").
std::string wordAfter(const std::string& line, const std::string& key) {
  const size_t at = line.find(" " + key + " ");
  if (at == std::string::npos) return {};
  std::istringstream in(line.substr(at + key.size() + 2));
  std::string word;
  in >> word;
  return word;
}

TEST(FiguresGui, TheDatabasePanelAndDbListPrintTheSameDigitsOnTies) {
  const std::string path = test::tempDir("gui-figures") + "/grasps.db";
  // Ties at two places (k of 16 with k = 2 mod 4) and at four (1/32), and one that is no tie.
  const std::vector<std::pair<double, double>> figures = {
      {0.03125, 0.625}, {0.0625, 0.375}, {0.1, 0.875}, {0.2, 0.125}, {0.3, 0.5625}};
  std::vector<DbGrasp> plan;
  for (const auto& [epsilon, robustness] : figures) {
    DbGrasp g;
    g.object = "mujoco_mug";
    g.objectHash = "0123456789abcdef";
    g.label = "pour-water";
    g.epsilon = epsilon;
    g.robustness = robustness;
    g.grasp = nlohmann::json::object().dump();
    g.source = g.params = "{}";
    plan.push_back(g);
  }
  GraspDatabase(path).insertPlan(plan);

  ::testing::internal::CaptureStdout();  // the commands print with printf, past std::cout
  const test::CliRun run = test::runCli({"db", "list", path});
  std::fflush(stdout);
  const std::string printed = ::testing::internal::GetCapturedStdout();
  ASSERT_EQ(run.code, 0) << run.err;
  std::map<std::string, std::pair<std::string, std::string>> cli;  // id -> (ε, robustness) as printed
  std::istringstream lines(printed);
  for (std::string line; std::getline(lines, line);)
    if (!wordAfter(line, "id").empty()) cli[wordAfter(line, "id")] = {wordAfter(line, "epsilon"), wordAfter(line, "robustness")};
  ASSERT_EQ(cli.size(), figures.size()) << printed;

  widgets::DatabasePanel panel;
  ASSERT_TRUE(panel.setDatabase(QString::fromStdString(path))) << panel.errorText().toStdString();
  const QTableWidget* table = panel.table();
  ASSERT_EQ(table->rowCount(), static_cast<int>(figures.size()));
  for (int r = 0; r < table->rowCount(); ++r) {
    const std::string id = table->item(r, 0)->text().toStdString();
    ASSERT_TRUE(cli.count(id)) << id;
    EXPECT_EQ(table->item(r, 4)->text().toStdString(), cli[id].first) << "ε of grasp " << id;
    EXPECT_EQ(table->item(r, 6)->text().toStdString(), cli[id].second) << "robustness of grasp " << id;
  }
  // The ties as a person rounds them by hand.
  EXPECT_EQ(cli["1"], std::make_pair(std::string("0.0313"), std::string("0.63")));
  EXPECT_EQ(cli["2"].second, "0.38");
  EXPECT_EQ(cli["3"].second, "0.88");
  EXPECT_EQ(cli["4"].second, "0.13");
  EXPECT_EQ(cli["5"].second, "0.56");
}

// The planning panel's robustness columns use the same rule.
TEST(FiguresGui, ThePlanningPanelRoundsATieAsTheCommandLineDoes) {
  widgets::PlanningPanel panel;
  widgets::PlanRow row;
  row.epsilon = 0.03125;
  row.robustness = 0.625;
  row.plannedRobustness = 0.125;
  panel.setResults({row}, "one row");
  const QTableWidget* table = panel.results();
  ASSERT_EQ(table->rowCount(), 1);
  EXPECT_EQ(table->item(0, 1)->text(), "0.0313");
  EXPECT_EQ(table->item(0, 2)->text(), "0.63");
  EXPECT_EQ(table->item(0, 3)->text(), "0.13");
}

}  // namespace
}  // namespace semgrasp
