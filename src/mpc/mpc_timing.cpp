#include "afmpc/mpc/mpc_timing.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/format_number.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/mpc_config.hpp"

namespace afmpc {
namespace {

constexpr Real kRatioTolerance =
    AFMPC_SCALAR_TOLERANCE(1e-9, 1e-4);  // relative, as for duration_s / ts (closed_loop.hpp)

/// A given duration is finite and > 0 (>= 0 when zero is allowed, as for a latency).
void validate_duration(const char* field, const std::optional<Real>& value, bool zero_allowed = false) {
  if (value && !(std::isfinite(*value) && (*value > 0.0 || (zero_allowed && *value == 0.0)))) {
    AFMPC_RAISE(ParameterError(std::string("timing.") + field,
                               zero_allowed ? ">= 0 and finite [s]" : "> 0 and finite [s]",
                               "got " + format_number(*value)));
  }
}

/// Six significant digits: for the ratio and the suggested durations of a message.
std::string short_text(Real value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

/// value / step as an integer count >= minimum (1 for a duration, 0 for a latency), or a
/// ParameterError naming the nearest valid durations.
int count_of(const char* field, Real value, Real step, const char* step_name, Real minimum = 1.0) {
  const Real ratio = value / step;
  const Real rounded = std::round(ratio);
  if (rounded >= minimum && rounded <= 1e6 && std::abs(ratio - rounded) <= kRatioTolerance * rounded) {
    return static_cast<int>(rounded);
  }
  const Real below = std::max(minimum, std::floor(ratio));
  AFMPC_RAISE(
      ParameterError(std::string("timing.") + field,
                     std::string("an integer multiple of ") + step_name + " = " + format_number(step) +
                         " s, e.g. " + short_text(below * step) + " or " + short_text((below + 1.0) * step),
                     "got " + format_number(value) + " s (" + short_text(ratio) + " " + step_name + ")"));
}

}  // namespace

bool MpcTiming::any() const noexcept {
  return prediction_step_s || prediction_horizon_s || horizon_min_s || horizon_max_s || control_horizon_s ||
         measurement_latency_s;
}

void MpcTiming::validate() const {
  validate_duration("prediction_step_s", prediction_step_s);
  validate_duration("prediction_horizon_s", prediction_horizon_s);
  validate_duration("horizon_min_s", horizon_min_s);
  validate_duration("horizon_max_s", horizon_max_s);
  validate_duration("control_horizon_s", control_horizon_s);
  validate_duration("measurement_latency_s", measurement_latency_s, true);
}

MpcConfig resolve_timing(const MpcConfig& config, Real sample_time_s) {
  const bool observer_tau = config.observer && config.observer->time_constant_s;
  if (!config.timing.any() && !observer_tau) return config;
  const MpcTiming& t = config.timing;
  t.validate();
  MpcConfig out = config;
  out.timing = MpcTiming{};
  if (t.prediction_step_s) {
    out.prediction_step_samples = count_of("prediction_step_s", *t.prediction_step_s, sample_time_s, "ts");
  }
  const Real tp = sample_time_s * out.prediction_step_samples;
  if (t.prediction_horizon_s)
    out.horizon.initial = count_of("prediction_horizon_s", *t.prediction_horizon_s, tp, "Tp");
  if (t.horizon_min_s) out.horizon.minimum = count_of("horizon_min_s", *t.horizon_min_s, tp, "Tp");
  if (t.horizon_max_s) out.horizon.maximum = count_of("horizon_max_s", *t.horizon_max_s, tp, "Tp");
  if (t.control_horizon_s)
    out.control_horizon = count_of("control_horizon_s", *t.control_horizon_s, tp, "Tp");
  if (t.measurement_latency_s) {
    out.measurement_latency_samples =
        count_of("measurement_latency_s", *t.measurement_latency_s, sample_time_s, "ts", 0.0);
  }
  if (observer_tau) {
    out.observer->lambda = Input::Constant(std::exp(-sample_time_s / *out.observer->time_constant_s));
    out.observer->time_constant_s.reset();
  }
  out.validate();
  return out;
}

}  // namespace afmpc
