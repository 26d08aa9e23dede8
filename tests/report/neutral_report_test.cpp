// `afmpc reproduce --scenarios DIR` on a user's folder: a scenario is one of the paper's experiments
// only when its file says so (`paper_experiment:`), whatever its name; any other gets a neutral
// section (its figures, no paper columns, no claims, no reading of the ratios).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "afmpc/report/reproduction.hpp"

namespace afmpc {
namespace {

namespace fs = std::filesystem;

/// A fresh folder holding the given files (name, text).
fs::path folder_with(const std::string& name, const std::vector<std::pair<std::string, std::string>>& files) {
  const fs::path dir = fs::temp_directory_path() / ("afmpc_neutral_report_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [file, text] : files) std::ofstream(dir / file) << text;
  return dir;
}

// A pitch step, deliberately named like the paper's E2 (the name must not make it a paper experiment).
const std::string kUserScenario =
    "name: E2-tracking\n"
    "description: a user's pitch step\n"
    "duration_s: 3\n"
    "reference: {theta: {step: {time_s: 0.4, value: 0.2}}}\n"
    "metrics: {settling: {channels: [theta], band_rad: 0.02}, transient_s: 1}\n"
    "controllers: [pid, mpc, do-afmpc]\n";

std::string shipped(const char* file) {
  std::ifstream in(fs::path(AFMPC_SOURCE_DIR) / "scenarios" / file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The report section of experiment `id` (from its heading to the next "## ").
std::string section(const std::string& report, const std::string& id) {
  const std::size_t start = report.find("## " + id + " ");
  if (start == std::string::npos) return "";
  return report.substr(start, report.find("\n## ", start + 1) - start);
}

TEST(NeutralReport, AUserScenarioGetsItsFiguresAndNothingOfThePaper) {
  const fs::path dir = folder_with("user", {{"my_pitch.yml", kUserScenario}});
  const std::vector<ExperimentResult> experiments = run_experiments({dir, {}, {}});
  ASSERT_EQ(experiments.size(), 1u);
  EXPECT_EQ(experiments[0].id, "my_pitch");  // the file name, not the scenario name's "E2"
  const std::string report = reproduction_report(experiments);
  EXPECT_EQ(report.rfind("# Scenario report\n", 0), 0u) << report.substr(0, 80);
  EXPECT_EQ(report.find("Reproduction of DO-AFMPC"), std::string::npos);
  for (const char* paper_only : {"| paper", "ratio", "confirmed", "Reading the ratios", "DO-AFMPC has"})
    EXPECT_EQ(report.find(paper_only), std::string::npos) << paper_only;
  // Its own figures, labelled with what they measure.
  EXPECT_NE(report.find("| settle theta ±0.02 rad [s] |"), std::string::npos) << report;
  EXPECT_NE(report.find("| theta RMSE t ≥ 1 s |"), std::string::npos) << report;
  const io::RunRecord& mpc = experiments[0].runs[1];
  char row[160];
  std::snprintf(row, sizeof row, "| mpc | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f |", mpc.metrics.rmse(0),
                mpc.metrics.rmse(1), mpc.metrics.rmse(2), mpc.metrics.rmse_after_transient(0),
                mpc.metrics.rmse_after_transient(1), mpc.metrics.rmse_after_transient(2));
  EXPECT_NE(report.find(row), std::string::npos) << row << "\n" << report;
  fs::remove_all(dir);
}

TEST(NeutralReport, AMixedFolderIsAReproductionWithTheUserScenarioMarkedNeutral) {
  std::string e3 = shipped("e3_disturbance.yaml");  // shortened and with the paper's four only
  e3.replace(e3.find("duration_s: 60"), 14, "duration_s: 4");
  e3 = e3.substr(0, e3.find("  # Variants")) + e3.substr(e3.find("# Shared settings"));
  const fs::path dir = folder_with("mixed", {{"e3.yaml", e3}, {"user.yaml", kUserScenario}});
  const std::vector<ExperimentResult> experiments = run_experiments({dir, {}, {}});
  ASSERT_EQ(experiments.size(), 2u);
  EXPECT_EQ(experiments[0].id, "E3");
  const std::string report = reproduction_report(experiments);
  EXPECT_EQ(report.rfind("# Reproduction of DO-AFMPC", 0), 0u);
  const std::string paper = section(report, "E3");
  const std::string user = section(report, "user");
  ASSERT_FALSE(paper.empty());
  ASSERT_FALSE(user.empty()) << report;
  EXPECT_NE(paper.find("| paper | ratio"), std::string::npos);
  EXPECT_NE(paper.find("\"roll RMSE 36 % below AFMPC\""), std::string::npos);
  EXPECT_NE(user.find("*Not one of the paper's experiments*"), std::string::npos);
  for (const char* paper_only : {"| paper", "ratio", "confirmed"})
    EXPECT_EQ(user.find(paper_only), std::string::npos) << paper_only;
  // The reading of the ratios covers the paper's experiment only.
  EXPECT_NE(report.find("- **E3.**"), std::string::npos);
  EXPECT_EQ(report.find("- **user.**"), std::string::npos);
  fs::remove_all(dir);
}

TEST(NeutralReport, APx4CascadeRowIsReportedLikeAnyOtherController) {
  const fs::path dir = folder_with(
      "px4", {{"px4.yaml",
               "name: px4\nsample_time_s: 0.004\nintegration_step_s: 0.0005\nduration_s: 1\n"
               "reference: {phi: {step: {time_s: 0.2, value: 0.2}}}\ncontrollers: [pid, px4-cascade]\n"}});
  const std::vector<ExperimentResult> experiments = run_experiments({dir, {}, {}});
  ASSERT_EQ(experiments.size(), 1u);
  ASSERT_EQ(experiments[0].runs.size(), 2u);
  const std::string report = reproduction_report(experiments);
  const io::RunRecord& px4 = experiments[0].runs[1];
  char row[120];
  std::snprintf(row, sizeof row, "| px4-cascade | %.4f | %.4f | %.4f |", px4.metrics.rmse(0),
                px4.metrics.rmse(1), px4.metrics.rmse(2));
  EXPECT_NE(report.find(row), std::string::npos) << row << "\n" << report;
  fs::remove_all(dir);
}

TEST(NeutralReport, APx4CascadeEntryInAPaperExperimentIsAVariantRowThatDecidesNoClaim) {
  std::string e3 = shipped("e3_disturbance.yaml");  // shortened, the paper's four and a px4-cascade
  e3.replace(e3.find("duration_s: 60"), 14, "duration_s: 4");
  e3 = e3.substr(0, e3.find("  # Variants")) + "  - {type: px4-cascade, label: px4}\n" +
       e3.substr(e3.find("# Shared settings"));
  const fs::path dir = folder_with("px4_e3", {{"e3.yaml", e3}});
  const std::vector<ExperimentResult> experiments = run_experiments({dir, {}, {}});
  ASSERT_EQ(experiments.size(), 1u);
  const std::string report = reproduction_report(experiments);
  const std::string paper = section(report, "E3");
  EXPECT_NE(paper.find("| px4 |"), std::string::npos) << paper;
  EXPECT_NE(paper.find("\"roll RMSE 36 % below AFMPC\""), std::string::npos) << paper;
  EXPECT_NE(report.find("- **E3.**"), std::string::npos);
  fs::remove_all(dir);
}

TEST(NeutralReport, RepeatedIdsGetDistinctFolders) {
  const fs::path dir = folder_with("ids", {{"a.yaml", "paper_experiment: E3\n" + kUserScenario},
                                           {"b.yaml", "paper_experiment: E3\n" + kUserScenario}});
  const std::vector<ExperimentResult> experiments = run_experiments({dir, {}, {}});
  ASSERT_EQ(experiments.size(), 2u);
  EXPECT_EQ(experiments[0].id, "E2");  // a paper experiment: the name up to its first '-'
  EXPECT_EQ(experiments[1].id, "E2-2");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace afmpc
