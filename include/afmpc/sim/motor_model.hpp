#pragma once
/// Motor lag of the rotor-level plant: each rotor speed follows its command through a first-order
/// lag with separate spin-up and spin-down time constants (the PX4 SITL motor model, e.g. the
/// gazebo iris and x500 vehicles: 0.0125 s up, 0.025 s down).
#include "afmpc/model/rotor_geometry.hpp"  // RotorSpeeds

namespace afmpc {

/// Time constants of the first-order motor lag [s].
struct MotorConfig {
  double spin_up_time_constant_s = 0.0125;   ///< tau when omega_cmd > omega [s]; > 0, finite
  double spin_down_time_constant_s = 0.025;  ///< tau when omega_cmd <= omega [s]; > 0, finite

  /// Throws ParameterError naming the field ("spin_up_time_constant_s" or
  /// "spin_down_time_constant_s") unless it is > 0 and finite.
  void validate() const;

  /// The smaller of the two time constants [s] (the stiffest rotor mode).
  [[nodiscard]] double fastest_time_constant_s() const noexcept;
};

/// Per rotor i:  omega_i' = (omega_cmd_i - omega_i) / tau_i  [rad/s^2], with
/// tau_i = spin_up_time_constant_s when omega_cmd_i > omega_i, else spin_down_time_constant_s.
/// From omega_0 under a constant command c the solution is c + (omega_0 - c) exp(-t / tau):
/// the rotor approaches c without crossing it, so tau stays the same along the response.
class MotorModel {
 public:
  /// Throws ParameterError (MotorConfig::validate) for an invalid config.
  explicit MotorModel(MotorConfig config);

  [[nodiscard]] const MotorConfig& config() const noexcept { return config_; }

  /// omega' [rad/s^2] for rotor speeds `omega` and commands `omega_cmd` [rad/s]. noexcept,
  /// allocation-free.
  [[nodiscard]] RotorSpeeds derivative(const RotorSpeeds& omega, const RotorSpeeds& omega_cmd) const noexcept;

 private:
  MotorConfig config_;
};

}  // namespace afmpc
