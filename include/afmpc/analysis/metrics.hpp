#pragma once
/// Metrics of one closed-loop run (docs/experiments.md "Common to all experiments", paper §5).
///
/// All metrics use the samples k = 0 .. N inclusive of a Trajectory unless stated otherwise.
/// Every function throws ParameterError("trajectory.samples", "non-empty", ...) on an empty
/// trajectory.
#include <cstddef>

#include "afmpc/model/input_bounds.hpp"
#include "afmpc/model/types.hpp"
#include "afmpc/sim/trajectory.hpp"

namespace afmpc {

/// RMSE_i = sqrt( 1/(N+1) sum_{k=0..N} (r_i(t_k) - y_i(t_k))^2 ) per output channel
/// (phi, theta, psi) [rad].
Output rmse(const Trajectory& trajectory);

/// Which channel and which band define "settled".
struct SettlingOptions {
  int channel = 0;              ///< output channel: 0 phi, 1 theta, 2 psi (docs/experiments.md: roll)
  double tolerance_rad = 0.05;  ///< band |r - y| <= tolerance (docs/experiments.md: 0.05 rad); >= 0
  void validate() const;        ///< throws ParameterError("channel" | "tolerance_rad", ...)
};

/// Settling time at sample resolution: t_k of the first sample k such that
/// |r_c(t_j) - y_c(t_j)| <= tolerance for every j = k .. N.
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

/// All of the above for one run.
struct RunMetrics {
  Output rmse = Output::Zero();
  SettlingTime settling;
  double control_effort = 0.0;
  SaturationFraction saturation;
  TimingStats step_time;
};
RunMetrics compute_metrics(const Trajectory& trajectory, const InputBounds& bounds,
                           const SettlingOptions& settling = {});

}  // namespace afmpc
