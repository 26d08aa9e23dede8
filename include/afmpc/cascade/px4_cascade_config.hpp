#pragma once
/// Settings of the PX4-style cascade (docs/px4-cascade.md): PX4's published default parameters of
/// mc_att_control and mc_rate_control, in SI units, each field naming the PX4 parameter it mirrors.
#include <numbers>

#include "afmpc/scalar.hpp"

namespace afmpc {

/// Degrees to radians, for the PX4 defaults that are published in degrees.
inline constexpr Real kDegToRad = std::numbers::pi_v<Real> / 180.0;

/// Rate PID of one body axis on NORMALISED torque (1 = the axis's full torque authority):
///   tau_n = k (p e + I - d w_dot_f) + ff w_sp,   I <- clamp(I + k i e ts, +-integrator_limit),
/// e = w_sp - w [rad/s], w_dot_f the low-passed measured angular acceleration [rad/s^2]
/// (PX4 rate_control: parallel gains scaled by MC_*RATE_K, the I limit applied to k i's integral).
struct Px4RateGains {
  Real p = 0.0;                 ///< MC_ROLLRATE_P ... [1/(rad/s)], in [0, 1e6]
  Real i = 0.0;                 ///< MC_ROLLRATE_I ... [1/rad], in [0, 1e6]
  Real d = 0.0;                 ///< MC_ROLLRATE_D ... [s/rad], in [0, 1e6]
  Real ff = 0.0;                ///< MC_ROLLRATE_FF ... [1/(rad/s)], in [0, 1e6]
  Real k = 1.0;                 ///< MC_ROLLRATE_K ..., scales p, i, d; in (0, 1e6]
  Real integrator_limit = 0.3;  ///< MC_RR_INT_LIM, MC_PR_INT_LIM, MC_YR_INT_LIM, in [0, 1e6]
  void validate() const;        ///< throws ParameterError (field names as above)
};

/// The cascade: quaternion attitude P (tilt before yaw) -> body-rate setpoint, clamped ->
/// rate PID -> normalised torque. Defaults: PX4's published defaults.
struct Px4CascadeConfig {
  // Attitude loop (mc_att_control).
  Real roll_p = 6.5;      ///< MC_ROLL_P [1/s], in [0, 1e6]. 6.5 in the classic parameter file;
                          ///< newer PX4 ships 4.0.
  Real pitch_p = 6.5;     ///< MC_PITCH_P [1/s], in [0, 1e6]
  Real yaw_p = 2.8;       ///< MC_YAW_P [1/s], in [0, 1e6]: the effective yaw gain (law divides by weight)
  Real yaw_weight = 0.4;  ///< MC_YAW_WEIGHT, in [0, 1]: share of the yaw error kept after the tilt
  Real roll_rate_max_rad_s = 220.0 * kDegToRad;   ///< MC_ROLLRATE_MAX, in (0, 1e6]
  Real pitch_rate_max_rad_s = 220.0 * kDegToRad;  ///< MC_PITCHRATE_MAX, in (0, 1e6]
  Real yaw_rate_max_rad_s = 200.0 * kDegToRad;    ///< MC_YAWRATE_MAX, in (0, 1e6]
  /// Feed the yaw rate of the reference, (psi_r(t_k + ts) - psi_r(t_k)) / ts, forward into the rate
  /// setpoint as PX4 does with a commanded yaw speed (then preview_length() is 2). Off by default:
  /// PX4 only feeds a yaw speed that is commanded, and the paper's reference is an attitude.
  bool yaw_rate_feedforward = false;

  // Rate loop (mc_rate_control).
  Px4RateGains roll_rate{0.15, 0.2, 0.003};   ///< MC_ROLLRATE_P/I/D/FF/K, MC_RR_INT_LIM
  Px4RateGains pitch_rate{0.15, 0.2, 0.003};  ///< MC_PITCHRATE_P/I/D/FF/K, MC_PR_INT_LIM
  Px4RateGains yaw_rate{0.2, 0.1, 0.0};       ///< MC_YAWRATE_P/I/D/FF/K, MC_YR_INT_LIM
  /// Cutoff of the first-order low-pass on the measured angular acceleration [Hz], in (0, inf]
  /// (inf: unfiltered). PX4's IMU_DGYRO_CUTOFF, 20 Hz (there a second-order Butterworth).
  Real d_term_cutoff_hz = 20.0;
  /// Rate error at which PX4's integrator gain falls to zero, i_factor = max(0, 1 - (e / this)^2)
  /// [rad/s], in (0, inf] (inf: no attenuation). PX4's constant 400 deg/s.
  Real integrator_attenuation_rate_rad_s = 400.0 * kDegToRad;

  void validate() const;  ///< throws ParameterError naming the field (e.g. "roll_rate.p")
};

}  // namespace afmpc
