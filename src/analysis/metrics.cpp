#include "afmpc/analysis/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

void require_samples(const Trajectory& trajectory) {
  if (trajectory.empty())
    throw ParameterError("trajectory.samples", "non-empty", "the trajectory has no samples");
}

Output tracking_error(const TrajectorySample& s) { return s.reference - output_of(s.x); }

/// sqrt of the mean squared error over samples first .. N, summed in sample order (so the whole
/// run, first = 0, gives the same bits whichever entry point computed it).
Output rmse_from(const Trajectory& trajectory, std::size_t first) {
  Output sum = Output::Zero();
  for (std::size_t k = first; k < trajectory.size(); ++k) sum += tracking_error(trajectory[k]).cwiseAbs2();
  return (sum / static_cast<double>(trajectory.size() - first)).cwiseSqrt();
}

}  // namespace

Output rmse(const Trajectory& trajectory) {
  require_samples(trajectory);
  return rmse_from(trajectory, 0);
}

Output rmse_after(const Trajectory& trajectory, double from_s) {
  require_samples(trajectory);
  if (!std::isfinite(from_s) || from_s < 0.0)
    throw ParameterError("transient_s", ">= 0 and finite", "got " + format_number(from_s));
  // Sample times are k ts in floating point: accept a sample a hair before from_s.
  const double slack = 1e-9 * std::max(trajectory.sample_time_s, 1e-300);
  std::size_t first = 0;
  while (first < trajectory.size() && trajectory[first].t_s < from_s - slack) ++first;
  if (first == trajectory.size()) {
    throw ParameterError("transient_s",
                         "<= the run's last sample time " + format_number(trajectory.samples.back().t_s),
                         "got " + format_number(from_s));
  }
  return rmse_from(trajectory, first);
}

SettlingTime settling_time(const Trajectory& trajectory, const SettlingOptions& options) {
  require_samples(trajectory);
  options.validate();
  // Walk back from the end while every selected channel is inside the band.
  const auto inside = [&](const TrajectorySample& s) {
    const Output e = tracking_error(s);
    for (int c = 0; c < kOutputDim; ++c) {
      if (options.channels[static_cast<std::size_t>(c)] && !(std::abs(e(c)) <= options.band_rad))
        return false;
    }
    return true;
  };
  std::size_t first_inside = trajectory.size();
  for (std::size_t k = trajectory.size(); k-- > 0;) {
    if (!inside(trajectory[k])) break;
    first_inside = k;
  }
  SettlingTime result;
  if (first_inside == trajectory.size()) {
    result.settled = false;
    result.time_s = std::numeric_limits<double>::quiet_NaN();
  } else {
    result.settled = true;
    result.time_s = first_inside == 0 ? 0.0 : trajectory[first_inside].t_s;
  }
  return result;
}

double control_effort(const Trajectory& trajectory) {
  require_samples(trajectory);
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < trajectory.size(); ++k) sum += trajectory[k].applied.squaredNorm();
  return sum * trajectory.sample_time_s;
}

SaturationFraction saturation_fraction(const Trajectory& trajectory, const InputBounds& bounds,
                                       double relative_tolerance) {
  require_samples(trajectory);
  if (!std::isfinite(relative_tolerance) || relative_tolerance < 0.0 || relative_tolerance >= 1.0) {
    throw ParameterError("relative_tolerance", "[0, 1)", "got " + format_number(relative_tolerance));
  }
  Input counts = Input::Zero();
  double any = 0.0;
  for (const TrajectorySample& s : trajectory.samples) {
    bool at_bound = false;
    for (int i = 0; i < kInputDim; ++i) {
      if (std::abs(s.command(i)) >= bounds.upper(i) * (1.0 - relative_tolerance)) {
        counts(i) += 1.0;
        at_bound = true;
      }
    }
    if (at_bound) any += 1.0;
  }
  const double n = static_cast<double>(trajectory.size());
  SaturationFraction result;
  result.per_channel = counts / n;
  result.any = any / n;
  return result;
}

TimingStats step_time_stats(const Trajectory& trajectory) {
  require_samples(trajectory);
  std::vector<double> times;
  times.reserve(trajectory.size());
  for (const TrajectorySample& s : trajectory.samples) times.push_back(s.step_wall_time_s);
  std::sort(times.begin(), times.end());
  const std::size_t n = times.size();
  TimingStats stats;
  stats.count = n;
  double sum = 0.0;
  for (double t : times) sum += t;
  stats.mean_s = sum / static_cast<double>(n);
  stats.median_s = n % 2 == 1 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
  const std::size_t rank = (99 * n + 99) / 100;  // ceil(0.99 n) in integers, 1 <= rank <= n
  stats.p99_s = times[rank - 1];
  stats.max_s = times.back();
  return stats;
}

RunMetrics compute_metrics(const Trajectory& trajectory, const InputBounds& bounds,
                           const MetricsConfig& config) {
  config.validate();
  RunMetrics m;
  m.config = config;
  m.rmse = rmse(trajectory);
  m.rmse_after_transient = rmse_after(trajectory, config.transient_s);
  m.settling = settling_time(trajectory, config.settling);
  m.control_effort = control_effort(trajectory);
  m.saturation = saturation_fraction(trajectory, bounds);
  m.step_time = step_time_stats(trajectory);
  m.horizon = horizon_stats(trajectory);
  if (!trajectory.flight.empty()) m.flight = flight_metrics(trajectory, bounds, m.step_time);
  return m;
}

}  // namespace afmpc
