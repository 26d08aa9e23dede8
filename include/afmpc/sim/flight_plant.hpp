#pragma once
/// The rotor-level quadrotor of the flight simulation: the attitude model of paper §1 driven by
/// four lagged rotor speeds instead of instantly applied torques (issue 14, "Plant and actuators").
#include <Eigen/Core>
#include <functional>

#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/model/rotor_geometry.hpp"
#include "afmpc/model/types.hpp"
#include "afmpc/sim/motor_model.hpp"
#include "afmpc/sim/plant.hpp"

namespace afmpc {

/// Body state and rotor speeds.
struct FlightState {
  State x = State::Zero();                        ///< [phi, p, theta, q, psi, r] [rad, rad/s]
  RotorSpeeds rotor_speed = RotorSpeeds::Zero();  ///< omega_1 .. omega_4 [rad/s] (rotor_geometry.hpp)
};

/// What advance() returns: the state at the end of the interval and what the rotors produce there.
struct FlightStep {
  FlightState state;
  double thrust_n = 0.0;  ///< k_T sum(omega_i^2) at the end of the interval [N]
  Input torque_nm =
      Input::Zero();  ///< rotor torques, rows 2-4 of E omega^2 at the end [N m] (no disturbance)
};

/// Time derivative of a FlightState.
struct FlightDerivative {
  State x = State::Zero();
  RotorSpeeds rotor_speed = RotorSpeeds::Zero();  ///< [rad/s^2]
};

/// The "true" vehicle at rotor level. Over one hold interval [t0, t0 + T) with omega_cmd held
/// (zero-order hold) it integrates together
///   x'      = f_true(x, u_rot(omega) + d(t)),   u_rot(omega) = rows 2-4 of E_true omega.^2
///   omega_i' = (c_i - omega_i) / tau_i           (MotorModel; c = omega_cmd saturated, below)
/// with classic RK4 at the fixed step h, as Plant does: f_true is dynamics() with the TRUE
/// parameters, E_true = effectiveness_matrix(true params, frame), step times t0 + i h (no
/// accumulation), d(t) [N m] evaluated at each RK4 stage time t_i, t_i + h/2, t_i + h/2, t_i + h.
/// The torques follow the rotor speeds within each step (no hold of the torque).
/// The command is saturated to the TRUE rotor limits [omega_min, omega_max] (the motors' physical
/// range; a controller's allocator may use other, nominal, limits).
class FlightPlant {
 public:
  /// d(t) [N m] at time t [s]; an empty function means zero.
  using DisturbanceTorque = std::function<Input(double)>;

  /// Throws ParameterError: "true_params.<field>" (QuadrotorParams::validate, via Plant),
  /// "integration_step_s" unless finite and 0 < h <= the fastest motor time constant (RK4 on the
  /// lag then has a per-step relative error below (h/tau)^5 / 120 < 1 % and no overshoot), and the
  /// MotorConfig fields.
  FlightPlant(const QuadrotorParams& true_params, RotorFrame frame, MotorConfig motor,
              double integration_step_s);

  [[nodiscard]] const QuadrotorParams& params() const noexcept { return rigid_body_.params(); }
  [[nodiscard]] RotorFrame frame() const noexcept { return frame_; }
  [[nodiscard]] const MotorModel& motor() const noexcept { return motor_; }
  [[nodiscard]] double integration_step_s() const noexcept { return rigid_body_.integration_step_s(); }
  [[nodiscard]] const Eigen::Matrix4d& effectiveness() const noexcept { return effectiveness_; }

  /// The state at t0 + duration [s] from `state` at t0 with `omega_cmd` [rad/s] held.
  /// `duration` must be a positive integer multiple of the step (integer_multiple(), relative
  /// slack 1e-9), else ParameterError("duration_s", ...); a non-finite command component throws
  /// ParameterError("omega_cmd", ...). Allocation-free when `disturbance` is (or is empty).
  [[nodiscard]] FlightStep advance(const FlightState& state, const RotorSpeeds& omega_cmd, double t0,
                                   double duration, const DisturbanceTorque& disturbance = {}) const;

  /// The command the motors follow: omega_cmd clamped to the true [omega_min, omega_max].
  [[nodiscard]] RotorSpeeds applied_command(const RotorSpeeds& omega_cmd) const noexcept;

  /// [T; u1; u2; u3] = E_true omega.^2 [N; N m] for rotor speeds omega [rad/s].
  [[nodiscard]] Eigen::Vector4d produced(const RotorSpeeds& omega) const noexcept;

  /// The derivative of (x, omega) for a held, already applied command and disturbance torque d [N m].
  [[nodiscard]] FlightDerivative derivative(const FlightState& state, const RotorSpeeds& applied_cmd,
                                            const Input& disturbance_nm) const noexcept;

 private:
  Plant rigid_body_;  // the true parameters, their validation and the hold-interval rule (steps_in)
  RotorFrame frame_;
  MotorModel motor_;
  Eigen::Matrix4d effectiveness_;
};

}  // namespace afmpc
