#pragma once
/// What a run's metrics measure: the settling channels and band, and the start-up transient that
/// the after-transient RMSE leaves out. A scenario setting (docs/scenario-format.md "Metrics block");
/// plain structs, so `sim/scenario.hpp` can hold one without depending on the metrics code.
#include <array>
#include <string>

#include "afmpc/model/types.hpp"

namespace afmpc {

/// Which output channels and which band define "settled": the run is settled at t_k when every
/// selected channel c has |r_c(t_j) - y_c(t_j)| <= band_rad for every j >= k.
/// Default: roll only, 0.05 rad (the paper's E1, §5.1).
struct SettlingOptions {
  std::array<bool, kOutputDim> channels{true, false, false};  ///< phi, theta, psi
  double band_rad = 0.05;                                     ///< half-width of the band [rad], >= 0

  SettlingOptions() = default;
  /// One channel: 0 phi, 1 theta, 2 psi. Throws ParameterError("channels", ...) for another index.
  SettlingOptions(int channel, double band);
  SettlingOptions(const std::array<bool, kOutputDim>& selected, double band);

  /// Throws ParameterError("channels" | "band_rad", ...): at least one channel, band finite, >= 0.
  void validate() const;
  /// The selected channel names joined by ", " ("phi", "phi, theta").
  [[nodiscard]] std::string channel_list() const;
  /// What is measured, for table headers: "phi ±0.05 rad", "phi, theta ±0.1 rad".
  [[nodiscard]] std::string describe() const;
};

/// The metrics settings of a scenario.
struct MetricsConfig {
  SettlingOptions settling;
  /// The after-transient RMSE uses the samples t_k >= transient_s [s]; 0: it equals the whole-run
  /// RMSE. >= 0, and less than the run's duration (checked by the scenario loader and by
  /// compute_metrics).
  double transient_s = 0.0;

  /// Throws ParameterError("settling.channels" | "settling.band_rad" | "transient_s", ...).
  void validate() const;
};

/// The channel names of the output y = (phi, theta, psi), as the scenario file spells them.
inline constexpr std::array<const char*, kOutputDim> kOutputChannelNames = {"phi", "theta", "psi"};

}  // namespace afmpc
