#include "afmpc/io/run_output.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "afmpc/version.hpp"

namespace afmpc::io {
namespace {

int run_rule_count(const Trajectory& trajectory) {
  int rules = 0;
  for (const TrajectorySample& s : trajectory.samples) rules = std::max(rules, s.diagnostics.rule_count);
  return rules;
}

void append_flight_fields(fmt::memory_buffer& row, const FlightSample& f) {
  auto it = std::back_inserter(row);
  for (int i = 0; i < kStateDim; ++i) fmt::format_to(it, ",{}", f.measured(i));
  fmt::format_to(it, ",{}", f.thrust_n);
  for (int i = 0; i < 4; ++i) fmt::format_to(it, ",{}", f.rotor_command(i));
  for (int i = 0; i < 4; ++i) fmt::format_to(it, ",{}", f.rotor_speed(i));
  for (int i = 0; i < 3; ++i) fmt::format_to(it, ",{}", f.rotor_torque(i));
  fmt::format_to(it, ",{}", f.rotor_saturated ? 1 : 0);
}

}  // namespace

const char* solve_status_name(SolveStatus status) {
  switch (status) {
    case SolveStatus::not_run:
      return "not_run";
    case SolveStatus::optimal:
      return "optimal";
    case SolveStatus::iteration_limit:
      return "iteration_limit";
    case SolveStatus::infeasible:
      return "infeasible";
    case SolveStatus::not_positive_definite:
      return "not_positive_definite";
  }
  return "?";
}

std::string trajectory_csv_header(int rule_count, bool flight) {
  std::string h =
      "t_s,phi,p,theta,q,psi,r,r_phi,r_theta,r_psi,u1_cmd,u2_cmd,u3_cmd,u1,u2,u3,d1,d2,d3,Np,Nc,qp_status,"
      "qp_iterations,flags,d_hat1,d_hat2,d_hat3,u_c1,u_c2,u_c3,tracking_error";
  for (int i = 1; i <= rule_count; ++i) h += fmt::format(",mu_{}", i);
  if (flight) {
    h += ",y_phi,y_p,y_theta,y_q,y_psi,y_r,thrust_n,omega_cmd1,omega_cmd2,omega_cmd3,omega_cmd4,"
         "omega1,omega2,omega3,omega4,u_rotor1,u_rotor2,u_rotor3,rotor_saturated";
  }
  return h;
}

void write_trajectory_csv(std::ostream& out, const Trajectory& trajectory) {
  const int rules = run_rule_count(trajectory);
  const bool flight = !trajectory.flight.empty();
  out << trajectory_csv_header(rules, flight) << '\n';
  fmt::memory_buffer row;
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const TrajectorySample& s = trajectory[k];
    row.clear();
    auto it = std::back_inserter(row);
    const StepDiagnostics& d = s.diagnostics;
    fmt::format_to(it, "{}", s.t_s);
    for (int i = 0; i < kStateDim; ++i) fmt::format_to(it, ",{}", s.x(i));
    for (int i = 0; i < 3; ++i) fmt::format_to(it, ",{}", s.reference(i));
    for (int i = 0; i < 3; ++i) fmt::format_to(it, ",{}", s.command(i));
    for (int i = 0; i < 3; ++i) fmt::format_to(it, ",{}", s.applied(i));
    for (int i = 0; i < 3; ++i) fmt::format_to(it, ",{}", s.disturbance(i));
    fmt::format_to(it, ",{},{},{},{},{}", d.horizon, d.control_horizon, solve_status_name(d.solve_status),
                   d.qp_iterations, static_cast<std::uint32_t>(d.flags));
    for (int i = 0; i < 3; ++i) {
      if (d.disturbance_estimate_valid) {
        fmt::format_to(it, ",{}", d.disturbance_estimate(i));
      } else {
        fmt::format_to(it, ",");
      }
    }
    for (int i = 0; i < 3; ++i) fmt::format_to(it, ",{}", d.optimiser_command(i));
    if (std::isfinite(d.tracking_error)) {
      fmt::format_to(it, ",{}", d.tracking_error);
    } else {
      fmt::format_to(it, ",");
    }
    for (int i = 0; i < rules; ++i) {
      if (i < d.rule_count) {
        fmt::format_to(it, ",{}", d.memberships[static_cast<std::size_t>(i)]);
      } else {
        fmt::format_to(it, ",");
      }
    }
    if (flight) append_flight_fields(row, trajectory.flight[k]);
    row.push_back('\n');
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
}

namespace {

/// Mean, p99 (nearest rank, as TimingStats) and max of the QP iterations per solve: the
/// deterministic measure of compute per step (wall times are in timing.json).
nlohmann::json qp_iteration_json(std::vector<int> iterations) {
  if (iterations.empty()) return {{"mean", 0.0}, {"p99", 0}, {"max", 0}};
  long total = 0;
  for (const int i : iterations) total += i;
  std::sort(iterations.begin(), iterations.end());
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(iterations.size())));
  return {{"mean", static_cast<double>(total) / static_cast<double>(iterations.size())},
          {"p99", iterations[std::max<std::size_t>(rank, 1) - 1]},
          {"max", iterations.back()}};
}

nlohmann::json run_json(const RunRecord& run) {
  const RunMetrics& m = run.metrics;
  nlohmann::json j;
  j["label"] = run.spec->label;
  j["type"] = run.spec->type;
  j["rmse_rad"] = {{"phi", m.rmse(0)}, {"theta", m.rmse(1)}, {"psi", m.rmse(2)}};
  // What the after-transient RMSE and the settling time measure, beside them.
  j["transient_s"] = m.config.transient_s;
  const Output& tail = m.rmse_after_transient;
  j["rmse_after_transient_rad"] = {{"phi", tail(0)}, {"theta", tail(1)}, {"psi", tail(2)}};
  j["settling_time_s"] = m.settling.settled ? nlohmann::json(m.settling.time_s) : nlohmann::json(nullptr);
  j["settled"] = m.settling.settled;
  nlohmann::json channels = nlohmann::json::array();
  for (std::size_t c = 0; c < m.config.settling.channels.size(); ++c) {
    if (m.config.settling.channels[c]) channels.push_back(kOutputChannelNames[c]);
  }
  j["settling_channels"] = channels;
  j["settling_band_rad"] = m.config.settling.band_rad;
  j["control_effort_N2m2s"] = m.control_effort;
  j["saturation_fraction"] = {{"u1", m.saturation.per_channel(0)},
                              {"u2", m.saturation.per_channel(1)},
                              {"u3", m.saturation.per_channel(2)},
                              {"any", m.saturation.any}};
  // Solver and horizon statistics from the diagnostics.
  std::map<std::string, int> statuses;
  std::vector<int> iterations;
  int faults = 0;
  for (const TrajectorySample& s : run.trajectory.samples) {
    const StepDiagnostics& d = s.diagnostics;
    statuses[solve_status_name(d.solve_status)] += 1;
    if (d.solve_status != SolveStatus::not_run) iterations.push_back(d.qp_iterations);
    if (has_flag(d.flags, StepFlag::non_finite_measurement) || has_flag(d.flags, StepFlag::qp_not_optimal))
      ++faults;
  }
  j["solve_status_counts"] = statuses;
  j["qp_iterations"] = qp_iteration_json(iterations);
  if (const std::optional<HorizonStats>& h = m.horizon) {
    j["horizon"] = {{"min", h->minimum},         {"max", h->maximum},
                    {"mean", h->mean},           {"changes", h->changes},
                    {"reversals", h->reversals}, {"reversal_share", h->reversal_share}};
  }
  j["fault_steps"] = faults;
  j["samples"] = run.trajectory.size();
  if (const std::optional<FlightMetrics>& f = m.flight) {  // flight-realistic runs only
    j["max_error_rad"] = {{"phi", f->max_error(0)}, {"theta", f->max_error(1)}, {"psi", f->max_error(2)}};
    j["oscillation"] = {{"u1", f->oscillation(0)}, {"u2", f->oscillation(1)}, {"u3", f->oscillation(2)}};
    j["oscillation_cutoff_hz"] = kOscillationCutoffHz;
    j["rotor_saturation_fraction"] = f->rotor_saturation;
  }
  return j;
}

}  // namespace

std::string timing_json(const Scenario& scenario, const std::vector<RunRecord>& runs) {
  nlohmann::json j;
  j["scenario"] = scenario.name;
  j["note"] = "wall time of each controller step() measured by the runner; differs between runs";
  for (const RunRecord& run : runs) {
    const TimingStats& t = run.metrics.step_time;
    j["step_time_us"][run.spec->label] = {{"mean", t.mean_s * 1e6},
                                          {"median", t.median_s * 1e6},
                                          {"p99", t.p99_s * 1e6},
                                          {"max", t.max_s * 1e6}};
    if (const std::optional<FlightMetrics>& f = run.metrics.flight) {
      j["step_time_fraction_of_ts"][run.spec->label] = {
          {"median", f->step_time_p50}, {"p99", f->step_time_p99}, {"max", f->step_time_max}};
    }
  }
  return j.dump(2) + "\n";
}

std::string run_metrics_json(const RunRecord& run, int indent) { return run_json(run).dump(indent); }

std::string scenario_metrics_json(const Scenario& scenario, const std::vector<RunRecord>& runs) {
  nlohmann::json j;
  j["scenario"] = scenario.name;
  j["version"] = kVersion;
  j["seed"] = scenario.seed;
  j["runs"] = nlohmann::json::array();
  for (const RunRecord& run : runs) j["runs"].push_back(run_json(run));
  return j.dump(2) + "\n";
}

namespace {
// The temporary being written; published only once its name is complete (see the header).
std::atomic<const char*> g_pending_write{nullptr};
static_assert(std::atomic<const char*>::is_always_lock_free);

/// Publishes the name for the lifetime of the guard.
class PendingWrite {
 public:
  explicit PendingWrite(const std::filesystem::path& temporary) : name_(temporary.string()) {
    g_pending_write.store(name_.c_str());
  }
  ~PendingWrite() { g_pending_write.store(nullptr); }
  PendingWrite(const PendingWrite&) = delete;
  PendingWrite& operator=(const PendingWrite&) = delete;

 private:
  std::string name_;
};
}  // namespace

const char* pending_atomic_write() noexcept { return g_pending_write.load(); }

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path temporary = path.string() + ".tmp." + std::to_string(::getpid());
  const PendingWrite pending(temporary);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path.string() + ": cannot be written: " + std::strerror(errno));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::filesystem::remove(temporary);
      throw std::runtime_error(path.string() + ": write failed: " + std::strerror(errno));
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary);
    throw std::runtime_error(path.string() + ": cannot be renamed into place: " + ec.message());
  }
}

}  // namespace afmpc::io
