#include "afmpc/report/reproduction.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "afmpc/report/paper_results.hpp"

namespace afmpc {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(AFMPC_SOURCE_DIR) / "scenarios";

std::vector<ExperimentResult> all_experiments() {
  static const std::vector<ExperimentResult> experiments = run_experiments({kScenarios, {}, {}});
  return experiments;
}

TEST(Reproduction, RunsEveryExperimentScenarioWithAllItsControllers) {
  const auto experiments = all_experiments();
  ASSERT_EQ(experiments.size(), 5u);
  EXPECT_EQ(experiments[0].id, "E1");
  EXPECT_EQ(experiments[3].id, "E4");
  EXPECT_EQ(experiments[4].id, "E4MC");
  // The Monte Carlo scenario runs as a campaign: 200 draws of every controller, no single runs.
  ASSERT_TRUE(experiments[4].monte_carlo.has_value());
  EXPECT_TRUE(experiments[4].runs.empty());
  EXPECT_EQ(experiments[4].monte_carlo->draws, 200);
  EXPECT_EQ(experiments[4].monte_carlo->controllers.size(), 4u);
  for (const ExperimentResult& e : experiments) {
    if (e.monte_carlo) continue;
    EXPECT_EQ(e.runs.size(), e.scenario.controllers.size()) << e.id;
    for (const io::RunRecord& r : e.runs) {
      // N + 1 samples, t_N = duration (docs/experiments.md).
      EXPECT_EQ(r.trajectory.size(), static_cast<std::size_t>(std::lround(e.scenario.duration_s / 0.2)) + 1);
      EXPECT_TRUE(r.metrics.rmse.allFinite()) << e.id << " " << r.spec->label;
    }
  }
}

TEST(Reproduction, ReportPutsThePapersFiguresBesideOursWithTheRatio) {
  const auto experiments = all_experiments();
  const std::string report = reproduction_report(experiments);
  EXPECT_NE(report.find("\"DO-AFMPC maintains the lowest errors under model mismatch\""), std::string::npos);
  for (const char* heading : {"## E1", "## E2", "## E3", "## E4", "## E4MC"})
    EXPECT_NE(report.find(heading), std::string::npos);
  // The E2 row of the paper's DO-AFMPC (0.0251 0.0242 0.0332) and our ratio next to it.
  const io::RunRecord* ours = nullptr;
  for (const io::RunRecord& r : experiments[1].runs) {
    if (r.spec->label == "do-afmpc") ours = &r;
  }
  ASSERT_NE(ours, nullptr);
  char expected[128];
  std::snprintf(expected, sizeof expected, "| do-afmpc | %.4f | 0.0251 | %.2f |", ours->metrics.rmse(0),
                ours->metrics.rmse(0) / 0.0251);
  EXPECT_NE(report.find(expected), std::string::npos) << expected;
  EXPECT_NE(report.find("\"DO-AFMPC has the lowest RMSE in every channel\""), std::string::npos);
  EXPECT_NE(report.find("\"settling time falls as Np grows\""), std::string::npos);
  EXPECT_NE(report.find("\"roll RMSE 36 % below AFMPC\""), std::string::npos);
}

TEST(Reproduction, WritesReportSummaryCsvAndSaysWhetherPlotsWereDrawn) {
  const auto out = std::filesystem::temp_directory_path() / "afmpc_reproduction_test";
  std::filesystem::remove_all(out);
  const auto experiments = all_experiments();
  write_reproduction({kScenarios, out, {}}, experiments);
  EXPECT_TRUE(std::filesystem::exists(out / "report.md"));
  EXPECT_TRUE(std::filesystem::exists(out / "E2" / "do-afmpc.csv"));
  std::ifstream in(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["experiments"]["E3"]["runs"].size(), experiments[2].runs.size());
  std::ifstream report_in(out / "report.md");
  std::stringstream report;
  report << report_in.rdbuf();
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(std::filesystem::exists(out / "E2" / "attitude.svg"));
    EXPECT_NE(report.str().find("![E2: attitude"), std::string::npos);
  } else {
    EXPECT_NE(report.str().find("gnuplot was not found"), std::string::npos);
  }
  for (const auto& entry : std::filesystem::recursive_directory_iterator(out)) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  }
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace afmpc
