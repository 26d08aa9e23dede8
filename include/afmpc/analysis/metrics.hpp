#pragma once
/// Metrics of one closed-loop run (docs/experiments.md "Common to all experiments", paper §5).
///
/// All metrics use the samples k = 0 .. N inclusive of a Trajectory unless stated otherwise.
/// Every function throws ParameterError("trajectory.samples", "non-empty", ...) on an empty
/// trajectory.
#include <cstddef>
#include <optional>

#include "afmpc/analysis/flight_metrics.hpp"
#include "afmpc/analysis/horizon_metrics.hpp"
#include "afmpc/analysis/metrics_config.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/model/types.hpp"
#include "afmpc/sim/trajectory.hpp"

namespace afmpc {

/// RMSE_i = sqrt( 1/(N+1) sum_{k=0..N} (r_i(t_k) - y_i(t_k))^2 ) per output channel
/// (phi, theta, psi) [rad]: the paper's definition, over the whole run.
Output rmse(const Trajectory& trajectory);

/// The RMSE after a start-up transient: RMSE_i = sqrt( 1/(N+1-k0) sum_{k=k0..N} e_i(t_k)^2 ) with
/// k0 the first sample at t_k >= from_s (to 1e-9 ts, so from_s = 2 s includes t = 10 x 0.2 s).
/// rmse_after(t, 0) == rmse(t) bit for bit. Throws ParameterError("transient_s", ...) when
/// from_s is negative, not finite, or later than t_N (no sample left).
Output rmse_after(const Trajectory& trajectory, double from_s);

/// Settling time at sample resolution: t_k of the first sample k such that
/// |r_c(t_j) - y_c(t_j)| <= band for every selected channel c and every j = k .. N.
struct SettlingTime {
  bool settled = false;  ///< false: the last sample is outside the band (never settles)
  double time_s = 0.0;   ///< t_k [s]; 0 when always within; NaN when !settled
};
SettlingTime settling_time(const Trajectory& trajectory, const SettlingOptions& options = {});

/// Control effort sum_{k=0..N-1} ||u_applied,k||^2 ts [N^2 m^2 s]: the exact integral of the
/// squared applied (saturated, zero-order-held) torque over [0, T]. The row k = N is excluded
/// (its command is not applied) and the disturbance is not included.
double control_effort(const Trajectory& trajectory);

/// Fraction of the samples k = 0 .. N whose command u_cmd sits at a bound:
/// |u_cmd,i| >= upper_i (1 - relative_tolerance).
struct SaturationFraction {
  Input per_channel = Input::Zero();  ///< fraction for each of u1, u2, u3, in [0, 1]
  double any = 0.0;                   ///< fraction of samples with at least one channel at a bound
};
SaturationFraction saturation_fraction(const Trajectory& trajectory, const InputBounds& bounds,
                                       double relative_tolerance = 1e-9);

/// Statistics of the runner-measured step() wall times over k = 0 .. N [s].
/// median: the mean of the two middle values for an even count; p99: nearest rank,
/// the ceil(0.99 n)-th smallest value.
struct TimingStats {
  std::size_t count = 0;
  double mean_s = 0.0;
  double median_s = 0.0;
  double p99_s = 0.0;
  double max_s = 0.0;
};
TimingStats step_time_stats(const Trajectory& trajectory);

/// All of the above for one run, and the settings they were measured with.
struct RunMetrics {
  MetricsConfig config;                          ///< what settling and the after-transient RMSE measure
  Output rmse = Output::Zero();                  ///< whole run (the paper's RMSE)
  Output rmse_after_transient = Output::Zero();  ///< t_k >= config.transient_s (= rmse when 0)
  SettlingTime settling;
  double control_effort = 0.0;
  SaturationFraction saturation;
  TimingStats step_time;
  std::optional<HorizonStats> horizon;  ///< the Np trajectory's statistics (MPC runs: some Np > 0)
  std::optional<FlightMetrics> flight;  ///< set for a flight-realistic run (trajectory.flight non-empty)
};
RunMetrics compute_metrics(const Trajectory& trajectory, const InputBounds& bounds,
                           const MetricsConfig& config = {});

}  // namespace afmpc
