#pragma once
/// MPC settings in physical units (docs/flight-rates.md): one configuration that means the same at
/// the paper's 5 Hz and at a flight controller's 1 kHz. Each setting given here replaces the
/// sample count it stands for when the controller is built for a sample time ts.
#include <optional>

#include "afmpc/scalar.hpp"

namespace afmpc {

struct MpcConfig;

/// Optional physical-unit settings of an MpcConfig. Tp is the prediction step (ts when
/// prediction_step_s is not given).
struct MpcTiming {
  std::optional<Real> prediction_step_s;     ///< Tp = m ts, m an integer >= 1 -> prediction_step_samples
  std::optional<Real> prediction_horizon_s;  ///< Np(0) Tp -> horizon.initial
  std::optional<Real> horizon_min_s;         ///< Np_min Tp -> horizon.minimum
  std::optional<Real> horizon_max_s;         ///< Np_max Tp -> horizon.maximum
  std::optional<Real> control_horizon_s;     ///< Nc Tp -> control_horizon
  /// L ts, L an integer >= 0 (a multiple of ts, not of Tp) -> measurement_latency_samples
  std::optional<Real> measurement_latency_s;

  [[nodiscard]] bool any() const noexcept;
  /// Throws ParameterError naming the field: every given value finite and > 0 (the latency >= 0).
  void validate() const;
};

/// The sample-count configuration `config` stands for at sample time ts [s]: each setting of
/// config.timing replaces its count (a duration T gives the count T / Tp, which must be an integer
/// within 1e-9 relative; Tp / ts likewise), and config.timing is cleared; an observer's
/// time_constant_s gives lambda = exp(-ts / tau) on every axis, and is cleared. A config without timing
/// settings comes back unchanged. Throws ParameterError("timing.<field>", ...) naming the
/// nearest valid durations when a ratio is not an integer, and the errors of MpcConfig::validate()
/// for the resolved counts (so the allowed ranges of the counts apply).
MpcConfig resolve_timing(const MpcConfig& config, Real sample_time_s);

}  // namespace afmpc
