#pragma once
/// The PID baseline of paper §5 with gains designed by pole placement (docs/experiments.md
/// "Controllers"; derivation in docs/pid-design.md).
#include <array>
#include <string_view>

#include "afmpc/control/controller.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/pid/pid_config.hpp"
#include "afmpc/scalar.hpp"

namespace afmpc {

/// Gains of one axis: u = kp e + ki I - kd w  [N m/rad, N m/(rad s), N m s/rad].
struct PidGains {
  Real kp = 0.0;
  Real ki = 0.0;
  Real kd = 0.0;
};

/// Gains placing the three closed-loop poles of one axis at z = pole (docs/pid-design.md).
///
/// Plant: the exact zero-order-hold discretisation of J a'' = u at sample time ts,
///   a_{k+1} = a_k + ts w_k + ts^2/(2J) u_k,  w_{k+1} = w_k + ts/J u_k;
/// law: u_k = kp e_k + ki I_k - kd w_k, e_k = r - a_k, I_{k+1} = I_k + ts e_k (I_k, the value
/// before this step's update, is used in u_k). The closed-loop characteristic polynomial is
/// (z - pole)^3 when
///   kp = (1 - p)^2 (p + 5) / 4 * 2J/ts^2,  kd = (1 - p)(p^2 + 4p + 7) / 4 * J/ts,
///   ki = (1 - p)^3 / 2 * 2J/ts^3.
/// Preconditions: inertia > 0, ts > 0 (finite), 0 <= pole < 1 (else ParameterError).
PidGains design_pid_gains(Real inertia, Real sample_time_s, Real pole);

/// Per-axis PID on (phi, p), (theta, q), (psi, r) with anti-windup and output clamping.
///
/// step(): e = r(t_k) - y_k (preview element 0), raw_i = kp e_i + ki I_i - kd w_i with w = (p, q, r)
/// the measured body rates; u_i = clamp(raw_i, -upper_i, upper_i) with the bounds of the NOMINAL
/// parameters (flag command_saturated when any channel was clamped); then I_i += ts e_i unless
/// anti_windup is on and the output is saturated in the direction of e_i
/// (raw_i > upper_i and e_i > 0, or raw_i < -upper_i and e_i < 0).
/// Fault: a non-finite state, an empty preview or a non-finite r(t_k) returns the last valid
/// command (0 before the first one) with flag non_finite_measurement; the integrator is not updated.
/// Diagnostics: solve_status not_run, horizon 0, tracking_error = ||e||. noexcept, no allocation.
class PidController final : public Controller {
 public:
  /// Throws ParameterError for invalid `nominal` (its field names), "sample_time_s" (> 0, finite)
  /// or `config` (its field names).
  PidController(const QuadrotorParams& nominal, Real sample_time_s, const PidConfig& config = {});

  Command step(const State& x, const ReferencePreview& reference) noexcept override;
  void reset() noexcept override;
  /// Anti-windup from the torque actually applied: an axis whose achieved torque fell short of
  /// the command (|u_cmd - u_achieved| > 1e-9 upper_i, e.g. cut by the rotor allocation) does not
  /// integrate an error that pushes further in the cut direction at the next step. Non-finite
  /// feedback is ignored; without feedback only the controller's own clamp counts.
  void observe_applied(const Input& achieved_torque_nm) noexcept override;
  [[nodiscard]] std::string_view name() const noexcept override { return "pid"; }
  [[nodiscard]] int preview_length() const noexcept override { return 1; }

  /// Designed gains of axis 0 (roll), 1 (pitch), 2 (yaw).
  [[nodiscard]] const std::array<PidGains, 3>& gains() const noexcept { return gains_; }
  [[nodiscard]] const PidGains& gains(int axis) const noexcept {
    return gains_[static_cast<std::size_t>(axis)];
  }
  /// Integrator states I [rad s] per axis.
  [[nodiscard]] const Output& integrator() const noexcept { return integrator_; }
  [[nodiscard]] const InputBounds& bounds() const noexcept { return bounds_; }
  [[nodiscard]] Real sample_time_s() const noexcept { return sample_time_s_; }

 private:
  std::array<PidGains, 3> gains_;
  InputBounds bounds_;
  Real sample_time_s_;
  bool anti_windup_;
  Output integrator_ = Output::Zero();
  Input last_command_ = Input::Zero();
  /// Per axis: +1 when the last command was cut from above by the allocation, -1 from below, 0 not cut.
  Input allocation_cut_ = Input::Zero();
};

}  // namespace afmpc
