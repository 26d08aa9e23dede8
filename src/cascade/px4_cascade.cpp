#include "afmpc/cascade/px4_cascade.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "afmpc/control/attitude_quaternion.hpp"
#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

/// Unallocated torque, as a fraction of the authority, above which an axis counts as saturated.
constexpr Real kUnallocatedFraction = 1e-6;

AttitudeGains attitude_gains(const Px4CascadeConfig& c) {
  AttitudeGains g;
  g.p_per_s = Eigen::Vector3<Real>(c.roll_p, c.pitch_p, c.yaw_p);
  g.yaw_weight = c.yaw_weight;
  g.rate_max_rad_s =
      Eigen::Vector3<Real>(c.roll_rate_max_rad_s, c.pitch_rate_max_rad_s, c.yaw_rate_max_rad_s);
  return g;
}

/// Validates in construction order, so the members below are built from checked values.
const Px4CascadeConfig& checked(const Px4CascadeConfig& config, const QuadrotorParams& nominal,
                                Real sample_time_s, const Input& authority) {
  config.validate();
  nominal.validate();
  if (!std::isfinite(sample_time_s) || sample_time_s <= 0.0) {
    AFMPC_RAISE(ParameterError("sample_time_s", "> 0 and finite", "got " + format_number(sample_time_s)));
  }
  for (int i = 0; i < 3; ++i) {
    if (!(std::isfinite(authority(i)) && authority(i) > 0.0)) {
      AFMPC_RAISE(ParameterError("torque_authority_nm[" + std::to_string(i) + "]", "> 0 and finite",
                                 "got " + format_number(authority(i))));
    }
  }
  return config;
}

}  // namespace

Px4CascadeController::Px4CascadeController(const Px4CascadeConfig& config, const QuadrotorParams& nominal,
                                           Real sample_time_s, const Input& torque_authority_nm)
    : config_(checked(config, nominal, sample_time_s, torque_authority_nm)),
      sample_time_s_(sample_time_s),
      bounds_{torque_authority_nm},
      attitude_(attitude_gains(config)),
      rate_(config, sample_time_s) {}

Px4CascadeController::Px4CascadeController(const Px4CascadeConfig& config, const QuadrotorParams& nominal,
                                           Real sample_time_s)
    : Px4CascadeController(config, nominal, sample_time_s,
                           (nominal.validate(), input_bounds(nominal).upper)) {}

void Px4CascadeController::reset() noexcept {
  rate_.reset();
  rate_setpoint_.setZero();
  last_command_.setZero();
  reported_ = AxisSaturation{};
  faulted_ = false;
}

void Px4CascadeController::observe_applied(const Input& achieved_torque_nm) noexcept {
  if (!achieved_torque_nm.allFinite()) return;
  for (int i = 0; i < 3; ++i) {
    const auto axis = static_cast<std::size_t>(i);
    const Real unallocated = (last_command_(i) - achieved_torque_nm(i)) / bounds_.upper(i);
    reported_.positive[axis] = unallocated > kUnallocatedFraction;
    reported_.negative[axis] = unallocated < -kUnallocatedFraction;
  }
}

Command Px4CascadeController::fault_command() noexcept {
  faulted_ = true;
  last_command_.setZero();
  reported_ = AxisSaturation{};
  Command command;
  command.diagnostics.flags = StepFlag::non_finite_measurement;
  return command;
}

Command Px4CascadeController::step(const State& x, const ReferencePreview& reference) noexcept {
  const bool feedforward = config_.yaw_rate_feedforward;
  if (!x.allFinite() || reference.empty() || !reference.at(0).allFinite() ||
      (feedforward && !reference.at(1).allFinite())) {
    return fault_command();
  }
  StepFlag flags = StepFlag::none;
  if (faulted_) {  // valid again: start afresh rather than from the state before the fault
    reset();
    flags |= StepFlag::recovered;
  }
  const Output y = output_of(x);
  const Output& r = reference.at(0);
  const Real yaw_rate_ff = feedforward ? (reference.at(1)(2) - r(2)) / sample_time_s_ : 0.0;
  rate_setpoint_ = attitude_.rate_setpoint(quaternion_from_euler(y), quaternion_from_euler(r), yaw_rate_ff);

  const Eigen::Vector3<Real> rates(x(state_index::kP), x(state_index::kQ), x(state_index::kR));
  const Eigen::Vector3<Real> raw = rate_.torque(rates, rate_setpoint_);
  AxisSaturation saturation = reported_;
  Command command;
  bool clamped = false;
  for (int i = 0; i < 3; ++i) {
    const auto axis = static_cast<std::size_t>(i);
    const bool high = raw(i) > 1.0, low = raw(i) < -1.0;
    clamped = clamped || high || low;
    saturation.positive[axis] = saturation.positive[axis] || high;
    saturation.negative[axis] = saturation.negative[axis] || low;
    // NaN only from inf - inf on absurd finite states: command 0 then.
    const Real normalised = std::isnan(raw(i)) ? 0.0 : std::clamp(raw(i), -1.0, 1.0);
    command.torque(i) = bounds_.upper(i) * normalised;
  }
  rate_.integrate(saturation);
  reported_ = AxisSaturation{};
  if (clamped) flags |= StepFlag::command_saturated;
  command.diagnostics.flags = flags;
  command.diagnostics.tracking_error = (r - y).norm();
  last_command_ = command.torque;
  return command;
}

}  // namespace afmpc
