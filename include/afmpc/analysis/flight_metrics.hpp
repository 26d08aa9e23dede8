#pragma once
/// Metrics of a flight-realistic run (docs/experiments.md "The flight suite F1-F4"): what the paper
/// world has no use for — the worst error, a limit-cycle measure, rotor saturation and the step
/// time against the sample period. All use the TRUE state of the trajectory's samples.
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/model/types.hpp"
#include "afmpc/sim/trajectory.hpp"

namespace afmpc {

/// max_k |r_i(t_k) - y_i(t_k)| per output channel (phi, theta, psi) over k = 0 .. N [rad].
Output max_error(const Trajectory& trajectory);

/// Oscillation of the applied torque: the RMS of u_applied passed through a first-order high-pass
/// at `cutoff_hz`, per channel, as a fraction of the channel's bound upper_i. The filter is the
/// backward-Euler discretisation of s / (s + 1/tau), tau = 1 / (2 pi f_c):
///   h_0 = 0,  h_k = a (h_{k-1} + u_k - u_{k-1}),  a = tau / (tau + ts),   k = 1 .. N-1,
/// and the RMS is over k = 1 .. N-1 (row N's command is not applied; 0 for fewer than 3 rows).
/// A bang-bang limit cycle well above f_c scores near 1; a smooth command far below it near 0.
/// Throws ParameterError("cutoff_hz", "> 0 and finite", ...).
Input command_oscillation(const Trajectory& trajectory, const InputBounds& bounds, double cutoff_hz);

/// The cut-off of the flight suite's oscillation measure [Hz].
inline constexpr double kOscillationCutoffHz = 10.0;

/// Fraction of the samples k = 0 .. N-1 with a rotor command at a speed limit (the trajectory's
/// flight records; 0 when it has none).
double rotor_saturation_fraction(const Trajectory& trajectory);

/// The flight metrics of one run.
struct FlightMetrics {
  Output max_error = Output::Zero();  ///< [rad]
  Input oscillation = Input::Zero();  ///< command_oscillation at kOscillationCutoffHz [fraction of bound]
  double rotor_saturation = 0.0;      ///< rotor_saturation_fraction, in [0, 1]
  double step_time_p50 = 0.0;         ///< median step() wall time / ts
  double step_time_p99 = 0.0;         ///< p99 step() wall time / ts
  double step_time_max = 0.0;         ///< longest step() wall time / ts
};

struct TimingStats;  // analysis/metrics.hpp

/// All of the above; `step_time` is the run's step_time_stats (metrics.hpp), computed once by
/// compute_metrics.
FlightMetrics flight_metrics(const Trajectory& trajectory, const InputBounds& bounds,
                             const TimingStats& step_time);

}  // namespace afmpc
