#include "afmpc/report/reproduction.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "afmpc/report/paper_results.hpp"

namespace afmpc {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(AFMPC_SOURCE_DIR) / "scenarios";

/// Every shipped scenario: the paper's experiments, then the flight suite (scenarios/flight/).
std::vector<ExperimentResult> all_experiments() {
  static const std::vector<ExperimentResult> experiments = run_experiments({kScenarios, {}, {}});
  return experiments;
}

/// The paper's experiments alone: a folder linking the shipped scenarios/*.yaml without their
/// flight suite (the flight suite would triple its time). The tests that use it run in one process
/// (tests/CMakeLists.txt: Reproduction.PaperReportTests), so it runs once.
std::vector<ExperimentResult> paper_experiments() {
  static const std::vector<ExperimentResult> experiments = [] {
    // One folder per test process: ctest runs these tests in parallel processes.
    const auto dir = std::filesystem::temp_directory_path() /
                     ("afmpc_reproduction_paper_scenarios." + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (const auto& file : scenario_files(kScenarios))
      std::filesystem::create_symlink(file, dir / file.filename());
    auto result = run_experiments({dir, {}, {}});
    std::filesystem::remove_all(dir);
    return result;
  }();
  return experiments;
}

TEST(Reproduction, RunsEveryShippedScenarioWithAllItsControllers) {
  const auto experiments = all_experiments();
  // The paper's E1-E4 and the E4 Monte Carlo, then the flight suite of scenarios/flight/.
  ASSERT_EQ(experiments.size(), 16u);
  EXPECT_EQ(experiments[0].id, "E1");
  EXPECT_EQ(experiments[3].id, "E4");
  EXPECT_EQ(experiments[4].id, "E4MC");
  // The Monte Carlo scenario runs as a campaign: 200 draws of every controller, no single runs.
  ASSERT_TRUE(experiments[4].monte_carlo.has_value());
  EXPECT_TRUE(experiments[4].runs.empty());
  EXPECT_EQ(experiments[4].monte_carlo->draws, 200);
  EXPECT_EQ(experiments[4].monte_carlo->controllers.size(), 5u);  // the paper's four and do-afmpc-plus
  for (const ExperimentResult& e : experiments) {
    if (e.monte_carlo) continue;
    EXPECT_EQ(e.runs.size(), e.scenario.controllers.size()) << e.id;
    for (const io::RunRecord& r : e.runs) {
      // N + 1 samples, t_N = duration (docs/experiments.md).
      EXPECT_EQ(r.trajectory.size(),
                static_cast<std::size_t>(std::lround(e.scenario.duration_s / e.scenario.sample_time_s)) + 1);
      EXPECT_TRUE(r.metrics.rmse.allFinite()) << e.id << " " << r.spec->label;
      // Flight-realistic runs, and only they, carry the rotor record and its metrics.
      EXPECT_EQ(r.metrics.flight.has_value(), e.scenario.flight.any()) << e.id;
      EXPECT_EQ(r.trajectory.flight.size(), e.scenario.flight.any() ? r.trajectory.size() : 0u) << e.id;
    }
  }
  // The flight suite, after the paper's experiments, in file-name order.
  const char* const ids[] = {"f1_steps",         "f1_steps_1khz",         "f2_tracking",
                             "f2_tracking_1khz", "f2_tracking_500hz",     "f3_gusts",
                             "f3_gusts_1khz",    "f3_gusts_500hz",        "f4_mismatch",
                             "f4_mismatch_1khz", "f4_mismatch_montecarlo"};
  for (std::size_t i = 0; i < std::size(ids); ++i) {
    const ExperimentResult& e = experiments[5 + i];
    EXPECT_EQ(e.id, ids[i]);
    EXPECT_TRUE(e.scenario.flight.vehicle.has_value()) << e.id;
    EXPECT_TRUE(e.scenario.paper_experiment.empty()) << e.id;
    const double ts = e.id.find("1khz") != std::string::npos    ? 0.001
                      : e.id.find("500hz") != std::string::npos ? 0.002
                                                                : 0.004;
    EXPECT_EQ(e.scenario.sample_time_s, ts) << e.id;
  }
  const ExperimentResult& mc = experiments.back();
  ASSERT_TRUE(mc.monte_carlo.has_value());
  EXPECT_EQ(mc.monte_carlo->draws, 40);
  EXPECT_EQ(mc.monte_carlo->controllers.size(), 6u);  // with do-afmpc-flight
  const std::string report = reproduction_report(experiments);
  EXPECT_NE(report.find("## f3_gusts — F3-gusts"), std::string::npos);
  EXPECT_NE(report.find("| controller | RMSE [rad] | max error [rad] | settle [s] | rotors at a limit [%]"),
            std::string::npos);
  EXPECT_NE(report.find("| px4-cascade | "), std::string::npos);
}

TEST(Reproduction, ReportPutsThePapersFiguresBesideOursWithTheRatio) {
  const auto experiments = paper_experiments();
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

const io::RunRecord& run_of(const ExperimentResult& e, const std::string& label) {
  for (const io::RunRecord& r : e.runs) {
    if (r.spec->label == label) return r;
  }
  throw std::runtime_error("no run " + label);
}

TEST(Reproduction, TheReadingOfTheRatiosIsGeneratedFromTheNumbers) {
  std::vector<ExperimentResult> experiments = paper_experiments();
  std::string report = reproduction_report(experiments);
  ASSERT_NE(report.find("## Reading the ratios"), std::string::npos);
  // E2: theta's start-up, with our own whole-run and after-transient figures.
  const io::RunRecord& e2 = run_of(experiments[1], "do-afmpc");
  char text[160];
  std::snprintf(text, sizeof text, "(%.4f whole run, %.4f from 2 s)", e2.metrics.rmse(1),
                e2.metrics.rmse_after_transient(1));
  EXPECT_NE(report.find(text), std::string::npos) << text;
  // E1: the settling range of the fixed horizons Np 6, 10, 20.
  double lo = 1e9, hi = 0.0;
  for (const char* label : {"fuzzy-mpc-Np6", "fuzzy-mpc-Np10", "fuzzy-mpc-Np20"}) {
    lo = std::min(lo, run_of(experiments[0], label).metrics.settling.time_s);
    hi = std::max(hi, run_of(experiments[0], label).metrics.settling.time_s);
  }
  std::snprintf(text, sizeof text, "settle in %.1f–%.1f s against the paper's 2–5 s", lo, hi);
  EXPECT_NE(report.find(text), std::string::npos) << text;
  // Change the numbers: the sentences and the claim follow them.
  ExperimentResult& changed = experiments[1];
  for (io::RunRecord& r : changed.runs) {
    if (r.spec->label == "do-afmpc") r.metrics.rmse = Output::Constant(1e-4);
  }
  report = reproduction_report(experiments);
  const std::string e2_reading =
      report.substr(report.find("- **E2.**"), report.find("- **E3.**") - report.find("- **E2.**"));
  EXPECT_NE(e2_reading.find("phi do-afmpc (0.0001), theta do-afmpc (0.0001), psi do-afmpc (0.0001)"),
            std::string::npos)
      << e2_reading;
  const std::size_t e2_section = report.find("## E2 ");
  EXPECT_NE(report.find("\"DO-AFMPC has the lowest RMSE in every channel\": **confirmed**", e2_section),
            std::string::npos);
}

TEST(Reproduction, TheReadingOfTheImprovedPresetFollowsItsNumbers) {
  std::vector<ExperimentResult> experiments = paper_experiments();
  std::string report = reproduction_report(experiments);
  const std::size_t section = report.find("## The improved preset (do-afmpc-plus)");
  ASSERT_NE(section, std::string::npos);
  const std::string table = report.substr(section, report.find("## E1 ") - section);
  EXPECT_NE(table.find("| E2 | tuning | lowest of all rows |"), std::string::npos) << table;
  EXPECT_NE(table.find("| E3 | test | lowest of all rows |"), std::string::npos) << table;
  // E3's roll against the lowest other row, with the gap, from the runs.
  const ExperimentResult& e3 = experiments[2];
  const io::RunRecord* lowest = nullptr;
  for (const io::RunRecord& r : e3.runs) {
    if (r.spec->label != "do-afmpc-plus" &&
        (lowest == nullptr || r.metrics.rmse(0) < lowest->metrics.rmse(0)))
      lowest = &r;
  }
  ASSERT_NE(lowest, nullptr);
  const double plus = run_of(e3, "do-afmpc-plus").metrics.rmse(0);
  char text[200];
  if (plus > lowest->metrics.rmse(0)) {
    std::snprintf(text, sizeof text, "%.5f (**no**: %s %.5f, +%.1f %%)", plus, lowest->spec->label.c_str(),
                  lowest->metrics.rmse(0), 100.0 * (plus / lowest->metrics.rmse(0) - 1.0));
  } else {
    std::snprintf(text, sizeof text, "%.5f (lowest)", plus);
  }
  EXPECT_NE(table.find(text), std::string::npos) << text << "\n" << table;
  // E1's target is the roll settling time against the earliest fixed horizon.
  double earliest = 1e9;
  for (const io::RunRecord& r : experiments[0].runs) {
    if (r.spec->uses_mpc() && r.spec->mpc.horizon.rule == "fixed" && r.metrics.settling.settled)
      earliest = std::min(earliest, r.metrics.settling.time_s);
  }
  std::snprintf(text, sizeof text,
                "In E1 the preset's roll settles in %.1f s against %.1f s for the earliest",
                run_of(experiments[0], "do-afmpc-plus").metrics.settling.time_s, earliest);
  EXPECT_NE(table.find(text), std::string::npos) << text << "\n" << table;
  // Change the numbers: the verdicts follow them.
  for (io::RunRecord& r : experiments[2].runs) {
    if (r.spec->label == "do-afmpc-plus") r.metrics.rmse = Output::Constant(1e-6);
  }
  report = reproduction_report(experiments);
  EXPECT_NE(
      report.find(
          "| E3 | test | lowest of all rows | 0.00000 (lowest) | 0.00000 (lowest) | 0.00000 (lowest) |"),
      std::string::npos);
}

TEST(Reproduction, WritesReportSummaryCsvAndSaysWhetherPlotsWereDrawn) {
  const auto out = std::filesystem::temp_directory_path() / "afmpc_reproduction_test";
  std::filesystem::remove_all(out);
  const auto experiments = paper_experiments();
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
