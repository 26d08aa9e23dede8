#pragma once
/// The paper reproduction: runs the experiment scenarios and writes the report (paper §5).
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "afmpc/io/run_output.hpp"
#include "afmpc/report/monte_carlo_run.hpp"
#include "afmpc/sim/scenario.hpp"

namespace afmpc {

/// One experiment: its scenario file, the scenario and every controller's run. It is one of the
/// paper's experiments when the scenario names one (`paper_experiment: E1` .. `E4`); any other
/// scenario gets a neutral section (its figures, no paper columns or claims).
struct ExperimentResult {
  /// The folder and heading: the scenario name up to its first '-' for a paper experiment ("E1",
  /// "E4MC"), else the file name without extension; made unique with "-2", "-3", ...
  std::string id;
  std::filesystem::path file;
  Scenario scenario;
  std::vector<io::RunRecord> runs;               ///< one run per controller (not for Monte Carlo)
  std::optional<MonteCarloSummary> monte_carlo;  ///< a scenario with a monte_carlo block
};

struct ReproductionOptions {
  std::filesystem::path scenario_dir;              ///< holds *.yaml (or *.yml), one file per experiment
  std::filesystem::path out_dir;                   ///< report.md, summary.json, <experiment>/<controller>.csv
  std::function<void(std::string_view)> progress;  ///< called before each run (may be empty)
};

/// The scenario files of a folder, as `run_experiments` takes them: every regular file named
/// `*.yaml` or `*.yml` not starting with '.', sorted by name; empty when the folder cannot be read.
std::vector<std::filesystem::path> scenario_files(const std::filesystem::path& dir);

/// The sub-folder of a scenario folder that holds the flight suite (docs/experiments.md).
inline constexpr const char* kFlightSuiteFolder = "flight";

/// Loads every file of scenario_files(scenario_dir), then of scenario_files(scenario_dir /
/// kFlightSuiteFolder), and runs all its controllers;
/// a scenario with a `monte_carlo` block runs as a Monte Carlo campaign on every core instead.
/// Throws io::ConfigError for a bad file, before any run starts.
std::vector<ExperimentResult> run_experiments(const ReproductionOptions& options);

/// A figure of the report: an SVG path relative to the report and its caption.
struct ReportFigure {
  std::string svg;
  std::string caption;
};

/// What the report shows besides the runs: figures per experiment id, and a note on plotting
/// (e.g. that gnuplot is missing), empty when all went well.
struct ReportFigures {
  std::map<std::string, std::vector<ReportFigure>> by_experiment;
  std::string note;
};

/// The report in Markdown. For the paper's experiments: one table per paper table with the
/// paper's figure, ours and the ratio ours/paper, the RMSE after the start-up transient, the
/// paper's claims checked against our numbers and a reading of the ratios generated from them.
/// Titled "Reproduction of DO-AFMPC" when at least one experiment is the paper's, else "Scenario
/// report". Every experiment: solve times, settings, the figures.
std::string reproduction_report(const std::vector<ExperimentResult>& experiments,
                                const ReportFigures& figures = {});

/// Writes report.md, summary.json, each run's CSV and the plots (SVG through gnuplot, when it
/// is installed; the report says so when it is not) to options.out_dir (atomically per file).
void write_reproduction(const ReproductionOptions& options, const std::vector<ExperimentResult>& experiments);

}  // namespace afmpc
