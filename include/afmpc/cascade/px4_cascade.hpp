#pragma once
/// `px4-cascade`: the attitude controller of PX4 (mc_att_control + mc_rate_control) as a baseline
/// with PX4's default parameters (docs/px4-cascade.md).
#include <string_view>

#include "afmpc/cascade/attitude_p.hpp"
#include "afmpc/cascade/px4_cascade_config.hpp"
#include "afmpc/cascade/rate_pid.hpp"
#include "afmpc/control/controller.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/scalar.hpp"

namespace afmpc {

/// Attitude P on quaternions (AttitudeP) -> body-rate setpoint -> rate PID (RatePid) -> torque.
///
/// step(x_k, r), with y_k = (phi, theta, psi) of x_k and r(t_k) = reference.at(0):
///  1. q = quaternion_from_euler(y_k), qd = quaternion_from_euler(r(t_k)) (body-to-world);
///  2. w_sp = AttitudeP(q, qd) [rad/s], clamped to MC_*RATE_MAX (plus the yaw-rate feed-forward
///     (psi_r(t_k + ts) - psi_r(t_k)) / ts when configured);
///  3. tau_n = RatePid(w = (p, q, r) of x_k, w_sp), normalised torque;
///  4. u_n = clamp(tau_n, -1, 1) (flag command_saturated when clamped; NaN -> 0);
///     u = authority .* u_n [N m] (the normalised -> physical map, below);
///  5. the integrator is updated, frozen per axis in the direction of saturation: saturated
///     positive when tau_n,i > 1 (this step's clamp) or when observe_applied() reported, for the
///     previous command, an achieved torque below it by more than 1e-6 authority_i (negative
///     likewise). Feedback is used by the next step() only, as PX4 uses the allocator's last status.
///
/// Normalised -> physical: PX4's rate loop outputs a torque normalised so that +-1 is the
/// allocation's full authority on that axis; here u_i = authority_i * u_n,i with authority_i
/// [N m] the largest torque the vehicle can produce about body axis i (by default the paper's
/// symmetric box input_bounds(nominal).upper). The PX4 gains are therefore per unit authority:
/// a physical rate-P gain is authority_i * P [N m/(rad/s)].
///
/// Loop rates: PX4 runs the rate loop on every gyro sample (default 400 Hz or faster) and the
/// attitude loop at the estimator rate (~250 Hz); here both run once per controller sample ts.
/// The D-term filter and integrator are discretised at ts.
///
/// Fault: a non-finite x_k, an empty preview or a non-finite r(t_k) (or r(t_k + ts) with the
/// feed-forward on) returns zero torque with flag non_finite_measurement, leaving the state
/// untouched; the first valid step afterwards resets the controller (flag `recovered`).
/// Diagnostics: solve_status not_run, horizon 0, tracking_error = ||r(t_k) - y_k||.
/// step() and observe_applied() are noexcept and allocate nothing.
class Px4CascadeController final : public Controller {
 public:
  /// Throws ParameterError for invalid `config` (its field names), `nominal` (its field names),
  /// "sample_time_s" (> 0, finite) or "torque_authority_nm" (each component > 0 and finite).
  Px4CascadeController(const Px4CascadeConfig& config, const QuadrotorParams& nominal, Real sample_time_s,
                       const Input& torque_authority_nm);
  /// Authority = the paper's torque box input_bounds(nominal).upper.
  Px4CascadeController(const Px4CascadeConfig& config, const QuadrotorParams& nominal, Real sample_time_s);

  Command step(const State& x, const ReferencePreview& reference) noexcept override;
  void observe_applied(const Input& achieved_torque_nm) noexcept override;
  void reset() noexcept override;
  [[nodiscard]] std::string_view name() const noexcept override { return "px4-cascade"; }
  [[nodiscard]] int preview_length() const noexcept override { return config_.yaw_rate_feedforward ? 2 : 1; }

  [[nodiscard]] const Px4CascadeConfig& config() const noexcept { return config_; }
  /// authority [N m] per body axis; bounds().upper is the same vector.
  [[nodiscard]] const Input& torque_authority() const noexcept { return bounds_.upper; }
  [[nodiscard]] const InputBounds& bounds() const noexcept { return bounds_; }
  [[nodiscard]] Real sample_time_s() const noexcept { return sample_time_s_; }
  [[nodiscard]] const AttitudeP& attitude_loop() const noexcept { return attitude_; }
  [[nodiscard]] const RatePid& rate_loop() const noexcept { return rate_; }
  /// w_sp of the last valid step [rad/s, body frame] (0 after construction or reset).
  [[nodiscard]] const Eigen::Vector3<Real>& rate_setpoint() const noexcept { return rate_setpoint_; }

 private:
  Command fault_command() noexcept;

  Px4CascadeConfig config_;
  Real sample_time_s_;
  InputBounds bounds_;
  AttitudeP attitude_;
  RatePid rate_;
  Eigen::Vector3<Real> rate_setpoint_ = Eigen::Vector3<Real>::Zero();
  Input last_command_ = Input::Zero();
  AxisSaturation reported_;  ///< from observe_applied() since the last step
  bool faulted_ = false;
};

}  // namespace afmpc
