#include "afmpc/control/flight_stack_interface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <string>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

constexpr Real kTwoPi = 2.0 * std::numbers::pi_v<Real>;

/// A quaternion the conversions can use: finite and of non-zero norm.
bool usable(const Eigen::Quaternion<Real>& q) {
  const Real n = q.norm();
  return std::isfinite(n) && n > 0.0;
}

/// psi moved by a multiple of 2 pi to lie within pi of `near` (unchanged when it already does).
Real nearest_branch(Real psi, Real near) {
  const Real gap = psi - near;
  return std::abs(gap) <= std::numbers::pi_v<Real> ? psi : near + std::remainder(gap, kTwoPi);
}

}  // namespace

FlightStackAdapter::FlightStackAdapter(Controller& controller, const Input& torque_authority_nm,
                                       const FlightStackOptions& options)
    : controller_(controller),
      authority_(torque_authority_nm),
      threshold_(options.singularity_cos_threshold),
      max_pitch_rad_(std::acos(options.singularity_cos_threshold)) {
  for (int i = 0; i < 3; ++i) {
    if (!(std::isfinite(authority_(i)) && authority_(i) > 0.0)) {
      AFMPC_RAISE(ParameterError("torque_authority_nm[" + std::to_string(i) + "]", "> 0 and finite",
                                 "got " + format_number(authority_(i))));
    }
  }
  if (!(threshold_ > 0.0 && threshold_ < 1.0)) {
    AFMPC_RAISE(ParameterError("singularity_cos_threshold", "(0, 1)", "got " + format_number(threshold_)));
  }
  preview_.assign(static_cast<std::size_t>(std::max(1, controller.preview_length())), Output::Zero());
}

void FlightStackAdapter::reset() noexcept {
  controller_.reset();
  has_valid_angles_ = false;
  last_angles_.setZero();
  last_thrust_ = 0.0;
}

State FlightStackAdapter::euler_state(const AttitudeMeasurement& m, AdapterEvents& events) noexcept {
  if (!usable(m.attitude) || !m.body_rate_rad_s.allFinite()) {
    return State::Constant(std::numeric_limits<Real>::quiet_NaN());
  }
  Output angles = euler_from_quaternion(m.attitude);
  if (near_euler_singularity(m.attitude, threshold_)) {
    events.euler_singularity = true;
    if (has_valid_angles_) {
      angles = last_angles_;
    } else {
      angles(1) = std::clamp(angles(1), -max_pitch_rad_, max_pitch_rad_);
    }
  } else {
    if (has_valid_angles_) angles(2) = nearest_branch(angles(2), last_angles_(2));
    last_angles_ = angles;
    has_valid_angles_ = true;
  }
  State x;
  x << angles(0), m.body_rate_rad_s(0), angles(1), m.body_rate_rad_s(1), angles(2), m.body_rate_rad_s(2);
  return x;
}

Output FlightStackAdapter::euler_reference(const AttitudeSetpoint& s, Real measured_psi,
                                           AdapterEvents& events) const noexcept {
  Output r = s.euler_rad;
  if (s.form == AttitudeSetpoint::Form::quaternion) {
    if (!usable(s.attitude)) return Output::Constant(std::numeric_limits<Real>::quiet_NaN());
    r = euler_from_quaternion(s.attitude);
    if (near_euler_singularity(s.attitude, threshold_)) {
      events.setpoint_euler_singularity = true;
      r(1) = std::clamp(r(1), -max_pitch_rad_, max_pitch_rad_);
    }
  }
  if (std::isfinite(measured_psi) && std::isfinite(r(2))) r(2) = nearest_branch(r(2), measured_psi);
  return r;
}

ActuatorSetpoint FlightStackAdapter::step(const AttitudeMeasurement& measurement,
                                          const AttitudeSetpoint& setpoint) noexcept {
  ActuatorSetpoint out;
  out.state = euler_state(measurement, out.events);
  out.reference = euler_reference(setpoint, out.state(state_index::kPsi), out.events);
  std::fill(preview_.begin(), preview_.end(), out.reference);
  const Command command = controller_.step(out.state, ReferencePreview(std::span<const Output>(preview_)));
  out.diagnostics = command.diagnostics;

  out.torque_normalised = normalised_torque(command.torque);
  out.torque_nm = command.torque;
  if ((out.torque_normalised.array().abs() > 1.0).any()) {
    out.events.torque_beyond_authority = true;
    out.torque_normalised = out.torque_normalised.cwiseMax(-1.0).cwiseMin(1.0);
    out.torque_nm = physical_torque(out.torque_normalised);
  }

  if (std::isfinite(setpoint.thrust)) {
    last_thrust_ = setpoint.thrust;
  } else {
    out.events.non_finite_thrust = true;
  }
  out.thrust = last_thrust_;
  out.thrust_unit = setpoint.thrust_unit;
  return out;
}

}  // namespace afmpc
