#include "afmpc/pid/pid_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
PidGains design_pid_gains(Real inertia, Real sample_time_s, Real pole) {
  if (!std::isfinite(inertia) || inertia <= 0.0) {
    AFMPC_RAISE(ParameterError("inertia", "> 0 and finite", "got " + format_number(inertia)));
  }
  if (!std::isfinite(sample_time_s) || sample_time_s <= 0.0) {
    AFMPC_RAISE(ParameterError("sample_time_s", "> 0 and finite", "got " + format_number(sample_time_s)));
  }
  PidConfig{pole, true}.validate();
  const Real p = pole, ts = sample_time_s, j = inertia;
  const Real one_minus = 1.0 - p;
  // Normalised gains alpha = kp b1, beta = kd b2, gamma = ki ts b1 with b1 = ts^2/(2J), b2 = ts/J.
  const Real alpha = one_minus * one_minus * (p + 5.0) / 4.0;
  const Real beta = one_minus * (p * p + 4.0 * p + 7.0) / 4.0;
  const Real gamma = one_minus * one_minus * one_minus / 2.0;
  const Real b1 = ts * ts / (2.0 * j);
  const Real b2 = ts / j;
  return PidGains{alpha / b1, gamma / (ts * b1), beta / b2};
}

PidController::PidController(const QuadrotorParams& nominal, Real sample_time_s, const PidConfig& config)
    : sample_time_s_(sample_time_s), anti_windup_(config.anti_windup) {
  nominal.validate();
  if (!std::isfinite(sample_time_s) || sample_time_s <= 0.0) {
    AFMPC_RAISE(ParameterError("sample_time_s", "> 0 and finite", "got " + format_number(sample_time_s)));
  }
  config.validate();
  const Real inertia[3] = {nominal.inertia_xx, nominal.inertia_yy, nominal.inertia_zz};
  for (std::size_t i = 0; i < 3; ++i) {
    gains_[i] = design_pid_gains(inertia[i], sample_time_s, config.closed_loop_pole);
  }
  bounds_ = input_bounds(nominal);
}

void PidController::reset() noexcept {
  integrator_.setZero();
  last_command_.setZero();
  allocation_cut_.setZero();
}

void PidController::observe_applied(const Input& achieved_torque_nm) noexcept {
  if (!achieved_torque_nm.allFinite()) return;
  for (int i = 0; i < kInputDim; ++i) {
    const Real shortfall = last_command_(i) - achieved_torque_nm(i);
    const Real tolerance = AFMPC_SCALAR_TOLERANCE(1e-9, 1e-4) * bounds_.upper(i);
    allocation_cut_(i) = shortfall > tolerance ? 1.0 : (shortfall < -tolerance ? -1.0 : 0.0);
  }
}

Command PidController::step(const State& x, const ReferencePreview& reference) noexcept {
  Command command;
  if (!x.allFinite() || reference.empty() || !reference.current().allFinite()) {
    command.torque = last_command_;
    command.diagnostics.flags = StepFlag::non_finite_measurement;
    return command;
  }
  const Output error = reference.current() - output_of(x);
  const Input rates(x(state_index::kP), x(state_index::kQ), x(state_index::kR));
  bool saturated = false;
  for (int i = 0; i < 3; ++i) {
    const PidGains& g = gains_[static_cast<std::size_t>(i)];
    const Real raw = g.kp * error(i) + g.ki * integrator_(i) - g.kd * rates(i);
    const Real upper = bounds_.upper(i);
    // A NaN can only arise from inf - inf for absurdly large finite states; command 0 then.
    const Real u = std::isnan(raw) ? 0.0 : std::clamp(raw, -upper, upper);
    const bool high = raw > upper, low = raw < -upper;
    saturated = saturated || high || low;
    const bool cut_high = high || allocation_cut_(i) > 0.0, cut_low = low || allocation_cut_(i) < 0.0;
    const bool winding_up = (cut_high && error(i) > 0.0) || (cut_low && error(i) < 0.0);
    if (!(anti_windup_ && winding_up)) integrator_(i) += sample_time_s_ * error(i);
    command.torque(i) = u;
  }
  if (saturated) command.diagnostics.flags = StepFlag::command_saturated;
  command.diagnostics.tracking_error = error.norm();
  last_command_ = command.torque;
  allocation_cut_.setZero();  // until observe_applied reports on this command
  return command;
}

}  // namespace afmpc
