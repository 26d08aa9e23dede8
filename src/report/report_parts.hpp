#pragma once
// Internal to report: the parts of report.md (`afmpc reproduce`). Tables show our figures (beside
// the paper's for one of its experiments); claims and the reading of the ratios exist only for the
// paper's experiments (a scenario with `paper_experiment`); any other scenario gets a neutral section.
#include <string>
#include <string_view>
#include <vector>

#include "afmpc/report/reproduction.hpp"

namespace afmpc::report_detail {

/// The run labelled `label`, or nullptr.
const io::RunRecord* find_run(const ExperimentResult& e, std::string_view label);

// ---- tables (report_tables.cpp) --------------------------------------------------------------

/// The paper's E2-E4 table: per channel our whole-run RMSE, the paper's and ours / paper.
std::string paper_rmse_table(const ExperimentResult& e);
/// The paper's E1 table: Np, our settling time (labelled with its channels and band), the paper's
/// roll settling time and the ratio, and the phi RMSE.
std::string paper_settling_table(const ExperimentResult& e);
/// Whole-run and after-transient RMSE side by side; "" when the scenario sets no transient.
std::string transient_rmse_table(const ExperimentResult& e);
/// A user scenario: RMSE (whole run, and after the transient when set), settling time, saturation
/// and control effort per run; no paper column.
std::string neutral_run_table(const ExperimentResult& e);
/// Median, p99 and max step time per run [us].
std::string timing_table(const ExperimentResult& e);
/// A Monte Carlo campaign: mean and p95 of each RMSE, with the paper's E4 figure and the ratio
/// when `e` is one of the paper's experiments.
std::string monte_carlo_table(const ExperimentResult& e);

// ---- the flight suite (flight_tables.cpp) -----------------------------------------------------

/// True when a run of `e` is flight-realistic (its metrics carry FlightMetrics).
bool has_flight_runs(const ExperimentResult& e);
/// A flight-realistic scenario: per run RMSE and maximum error per channel, settling, rotor
/// saturation, control effort, the oscillation score per axis and the step time as % of ts.
std::string flight_run_table(const ExperimentResult& e);

// ---- claims (paper_claims.cpp) ---------------------------------------------------------------

/// The paper's claims for its experiment `e.scenario.paper_experiment`, each "confirmed" or
/// "not confirmed" from our numbers, as Markdown bullets ("" for a user scenario).
std::string paper_claims(const ExperimentResult& e);

// ---- reading the ratios (paper_interpretation.cpp) -------------------------------------------

/// A few sentences per paper experiment on why our figures differ from the paper's and what
/// decides them, generated from the numbers so they stay true ("" when no experiment is the paper's).
std::string ratio_interpretation(const std::vector<ExperimentResult>& experiments);

// ---- the improved preset (improved_preset.cpp) ----------------------------------------------

/// Where the row labelled do-afmpc-plus stands against its targets in each experiment that has it:
/// lowest RMSE of all rows per channel in the paper's experiments (the Monte Carlo mean in a
/// campaign), E1's roll settling against the earliest fixed horizon, and no higher than
/// do-afmpc-flight in a flight scenario; which experiment was the tuning set ("" when no
/// experiment has the row).
std::string improved_preset_section(const std::vector<ExperimentResult>& experiments);

}  // namespace afmpc::report_detail
