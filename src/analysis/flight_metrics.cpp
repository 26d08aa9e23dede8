#include "afmpc/analysis/flight_metrics.hpp"

#include <cmath>
#include <numbers>

#include "afmpc/analysis/metrics.hpp"
#include "afmpc/model/format_number.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {

Output max_error(const Trajectory& trajectory) {
  if (trajectory.empty())
    throw ParameterError("trajectory.samples", "non-empty", "the trajectory has no samples");
  Output worst = Output::Zero();
  for (const TrajectorySample& s : trajectory.samples)
    worst = worst.cwiseMax((s.reference - output_of(s.x)).cwiseAbs());
  return worst;
}

Input command_oscillation(const Trajectory& trajectory, const InputBounds& bounds, double cutoff_hz) {
  if (!std::isfinite(cutoff_hz) || cutoff_hz <= 0.0)
    throw ParameterError("cutoff_hz", "> 0 and finite", "got " + format_number(cutoff_hz));
  const std::size_t applied_rows = trajectory.empty() ? 0 : trajectory.size() - 1;
  if (applied_rows < 2) return Input::Zero();
  const double tau = 1.0 / (2.0 * std::numbers::pi * cutoff_hz);
  const double a = tau / (tau + trajectory.sample_time_s);
  Input high = Input::Zero();
  Input sum_squares = Input::Zero();
  for (std::size_t k = 1; k < applied_rows; ++k) {
    high = a * (high + trajectory[k].applied - trajectory[k - 1].applied);
    sum_squares += high.cwiseAbs2();
  }
  const Input rms = (sum_squares / static_cast<double>(applied_rows - 1)).cwiseSqrt();
  return rms.cwiseQuotient(bounds.upper);
}

double rotor_saturation_fraction(const Trajectory& trajectory) {
  const std::size_t rows = trajectory.flight.empty() ? 0 : trajectory.flight.size() - 1;
  if (rows == 0) return 0.0;
  std::size_t saturated = 0;
  for (std::size_t k = 0; k < rows; ++k) saturated += trajectory.flight[k].rotor_saturated ? 1 : 0;
  return static_cast<double>(saturated) / static_cast<double>(rows);
}

FlightMetrics flight_metrics(const Trajectory& trajectory, const InputBounds& bounds,
                             const TimingStats& step_time) {
  FlightMetrics m;
  m.max_error = max_error(trajectory);
  m.oscillation = command_oscillation(trajectory, bounds, kOscillationCutoffHz);
  m.rotor_saturation = rotor_saturation_fraction(trajectory);
  const double ts = trajectory.sample_time_s;
  m.step_time_p50 = step_time.median_s / ts;
  m.step_time_p99 = step_time.p99_s / ts;
  m.step_time_max = step_time.max_s / ts;
  return m;
}

}  // namespace afmpc
