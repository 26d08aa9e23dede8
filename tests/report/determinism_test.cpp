// Issue 7: the same scenario run twice gives byte-identical trajectory CSV and metrics JSON.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "afmpc/io/run_output.hpp"
#include "afmpc/io/scenario_file.hpp"
#include "afmpc/report/scenario_runner.hpp"

namespace afmpc {
namespace {

struct Written {
  std::vector<std::string> csv;  // one per controller, in scenario order
  std::string metrics_json;
};

Written run_and_write(const Scenario& scenario) {
  const std::vector<io::RunRecord> runs = run_scenario(scenario);
  Written w;
  for (const io::RunRecord& run : runs) {
    std::ostringstream csv;
    io::write_trajectory_csv(csv, run.trajectory);
    w.csv.push_back(csv.str());
  }
  w.metrics_json = io::scenario_metrics_json(scenario, runs);
  return w;
}

TEST(Determinism, SameScenarioTwiceGivesByteIdenticalCsvAndMetricsJson) {
  // E3 (disturbance: every controller, the observer, the adaptive horizon), shortened for CI.
  const Scenario scenario =
      io::load_scenario(std::string(AFMPC_SOURCE_DIR) + "/scenarios/e3_disturbance.yaml",
                        {io::parse_override("duration_s=20")});
  const Written first = run_and_write(scenario);
  const Written second = run_and_write(scenario);
  ASSERT_EQ(first.csv.size(), scenario.controllers.size());
  ASSERT_EQ(second.csv.size(), first.csv.size());
  for (std::size_t i = 0; i < first.csv.size(); ++i) {
    EXPECT_GT(first.csv[i].size(), 1000u);  // a real trajectory, not an empty file
    EXPECT_TRUE(first.csv[i] == second.csv[i]) << scenario.controllers[i].label << ": CSV differs";
  }
  EXPECT_EQ(first.metrics_json, second.metrics_json);
}

}  // namespace
}  // namespace afmpc
