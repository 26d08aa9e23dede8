#pragma once
/// Writers for the results of closed-loop runs: trajectory CSV, metrics JSON, atomic files.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "afmpc/analysis/metrics.hpp"
#include "afmpc/sim/scenario.hpp"
#include "afmpc/sim/trajectory.hpp"

namespace afmpc::io {

/// One controller's run of a scenario and its metrics.
struct RunRecord {
  const ControllerSpec* spec = nullptr;
  Trajectory trajectory;
  RunMetrics metrics;
};

/// The CSV columns, in order (docs/results-format.md): t_s, the state, the reference, u_cmd,
/// u_applied, d, Np, Nc, qp_status, qp_iterations, flags, d_hat (empty when not valid), u_c,
/// tracking_error, then mu_1 .. mu_R for the rules the run reports; for a flight-realistic run
/// (trajectory.flight non-empty, `flight`) then the measurement the controller received
/// y_phi .. y_r, the achieved collective thrust_n, omega_cmd1..4, the true rotor speeds
/// omega1..4, the rotors' torque u_rotor1..3 and rotor_saturated (0/1). In such a run u1..u3 are
/// the torques the allocation achieves (docs/results-format.md).
std::string trajectory_csv_header(int rule_count, bool flight = false);

/// Writes the header and one row per sample; numbers in shortest round-trip form.
void write_trajectory_csv(std::ostream& out, const Trajectory& trajectory);

/// JSON object of one run's metrics and solver statistics.
std::string run_metrics_json(const RunRecord& run, int indent = 2);

/// JSON of all runs of a scenario: {"scenario", "version", "seed", "runs": [...]}. Holds only
/// deterministic quantities: the same scenario gives byte-identical JSON (wall times are in
/// timing_json).
std::string scenario_metrics_json(const Scenario& scenario, const std::vector<RunRecord>& runs);

/// JSON of the step() wall-time statistics per controller [us].
std::string timing_json(const Scenario& scenario, const std::vector<RunRecord>& runs);

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so a
/// reader never sees a truncated file. Throws std::runtime_error naming the path on failure.
/// The temporary is named "<path>.tmp.<pid>"; while it exists, pending_atomic_write() names it.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

/// The temporary file of the write_file_atomically call in progress, or nullptr when none.
/// Async-signal-safe (one lock-free atomic load), so a signal handler can unlink(2) it before
/// _exit(2) and leave no partial file behind. Tracks one write at a time: callers that write
/// from several threads at once must not rely on it.
const char* pending_atomic_write() noexcept;

/// Text name of a SolveStatus ("optimal", "iteration_limit", ...).
const char* solve_status_name(SolveStatus status);

}  // namespace afmpc::io
