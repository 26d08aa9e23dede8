#pragma once
/// Driving any Controller as a flight stack drives an attitude controller: measured attitude as a
/// unit quaternion plus body rates in, normalised torques and collective thrust out.
/// Conventions (Hamilton, body-to-world, FRD/NED, ZYX Euler): afmpc/control/attitude_quaternion.hpp.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "afmpc/control/attitude_quaternion.hpp"
#include "afmpc/control/command.hpp"
#include "afmpc/control/controller.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

/// Unit of the collective thrust, passed through unchanged (the attitude controllers ignore it).
enum class ThrustUnit : std::uint8_t {
  normalised,  ///< fraction of the maximum collective thrust, as PX4's thrust setpoint
  newton,      ///< [N]
};

/// What the estimator reports.
struct AttitudeMeasurement {
  Eigen::Quaternion<Real> attitude = Eigen::Quaternion<Real>::Identity();  ///< body-to-world (any norm > 0)
  Eigen::Vector3<Real> body_rate_rad_s = Eigen::Vector3<Real>::Zero();     ///< (p, q, r) about body x, y, z
};

/// What the position loop or pilot asks for: an attitude, as a quaternion or as ZYX Euler angles.
struct AttitudeSetpoint {
  enum class Form : std::uint8_t { quaternion, euler };
  Form form = Form::quaternion;
  Eigen::Quaternion<Real> attitude =
      Eigen::Quaternion<Real>::Identity();  ///< body-to-world, if form = quaternion
  Output euler_rad = Output::Zero();        ///< (phi, theta, psi), if form = euler
  Real thrust = 0.0;
  ThrustUnit thrust_unit = ThrustUnit::normalised;

  static AttitudeSetpoint from_quaternion(const Eigen::Quaternion<Real>& q, Real thrust = 0.0,
                                          ThrustUnit unit = ThrustUnit::normalised) {
    return {Form::quaternion, q, Output::Zero(), thrust, unit};
  }
  static AttitudeSetpoint from_euler(const Output& euler_rad, Real thrust = 0.0,
                                     ThrustUnit unit = ThrustUnit::normalised) {
    return {Form::euler, Eigen::Quaternion<Real>::Identity(), euler_rad, thrust, unit};
  }
};

/// Events of the adapter, beside the controller's own StepDiagnostics::flags.
struct AdapterEvents {
  bool euler_singularity = false;           ///< measured |cos(theta)| < threshold: Euler angles held
  bool setpoint_euler_singularity = false;  ///< setpoint |cos(theta)| < threshold: its pitch clamped
  bool torque_beyond_authority = false;     ///< the controller's torque exceeded the authority: clamped
  bool non_finite_thrust = false;           ///< thrust setpoint NaN/Inf: the last finite one held

  [[nodiscard]] bool any() const noexcept {
    return euler_singularity || setpoint_euler_singularity || torque_beyond_authority || non_finite_thrust;
  }
};

/// What goes to the control allocation.
struct ActuatorSetpoint {
  Eigen::Vector3<Real> torque_normalised =
      Eigen::Vector3<Real>::Zero();  ///< torque_nm ./ authority, in [-1, 1]
  Input torque_nm = Input::Zero();   ///< body x, y, z [N m]
  Real thrust = 0.0;                 ///< the setpoint's, in thrust_unit
  ThrustUnit thrust_unit = ThrustUnit::normalised;
  AdapterEvents events;
  State state = State::Zero();        ///< the Euler state x handed to the controller
  Output reference = Output::Zero();  ///< the Euler reference r handed to the controller
  StepDiagnostics diagnostics;        ///< the controller's
};

/// Settings of the adapter.
struct FlightStackOptions {
  /// |cos(theta)| below which Euler angles count as singular, in (0, 1).
  Real singularity_cos_threshold = kEulerSingularityCos;
};

/// Wraps a Controller (not owned; it must outlive the adapter) for flight-stack I/O.
///
/// step(measurement, setpoint):
///  1. state x = [phi, p, theta, q, psi, r]: angles = euler_from_quaternion(attitude), rates = the
///     measured body rates. psi is unwrapped: it continues from the previous step's psi (no 2 pi
///     jumps, so integrators and observers see a continuous signal).
///     Near the singularity (|cos(theta)| < threshold) the angles are not trusted: the last valid
///     (phi, theta, psi) are held, the rates stay live (damping keeps working), and the event
///     euler_singularity is set. Before any valid step: the angles of euler_from_quaternion with
///     theta clamped to +-acos(threshold).
///  2. reference r: euler_rad, or euler_from_quaternion(attitude) (near the singularity: theta
///     clamped to +-acos(threshold), event setpoint_euler_singularity). Its psi is moved by a
///     multiple of 2 pi when it is more than pi from x's psi (the same rotation, the short way).
///  3. the controller's step(x, preview) with the preview r held over preview_length() samples
///     (a buffer sized at construction).
///  4. torque_normalised = torque ./ authority; an entry beyond +-1 is clamped (event
///     torque_beyond_authority) and torque_nm = authority .* torque_normalised; otherwise
///     torque_nm is the controller's torque itself.
/// A non-finite or zero quaternion or non-finite rates give a NaN state, and a non-finite setpoint
/// a NaN reference: the controller's own documented fallback runs and its diagnostics say so.
/// step() is noexcept and allocates nothing (if the controller's step does not).
class FlightStackAdapter {
 public:
  /// Throws ParameterError for "torque_authority_nm[i]" (> 0, finite) or
  /// "singularity_cos_threshold" (in (0, 1)).
  FlightStackAdapter(Controller& controller, const Input& torque_authority_nm,
                     const FlightStackOptions& options = {});

  ActuatorSetpoint step(const AttitudeMeasurement& measurement, const AttitudeSetpoint& setpoint) noexcept;

  /// Forwards the torque achieved after allocation [N m] to the controller (observe_applied).
  void observe_applied(const Input& achieved_torque_nm) noexcept {
    controller_.observe_applied(achieved_torque_nm);
  }
  /// The same for an achieved torque in normalised units.
  void observe_applied_normalised(const Eigen::Vector3<Real>& achieved) noexcept {
    observe_applied(physical_torque(achieved));
  }

  /// Resets the controller and the adapter's yaw unwrapping and held angles.
  void reset() noexcept;

  /// torque [N m] ./ authority, and its inverse authority .* normalised.
  [[nodiscard]] Eigen::Vector3<Real> normalised_torque(const Input& torque_nm) const noexcept {
    return torque_nm.cwiseQuotient(authority_);
  }
  [[nodiscard]] Input physical_torque(const Eigen::Vector3<Real>& normalised) const noexcept {
    return normalised.cwiseProduct(authority_);
  }
  [[nodiscard]] const Input& torque_authority() const noexcept { return authority_; }

 private:
  State euler_state(const AttitudeMeasurement& m, AdapterEvents& events) noexcept;
  Output euler_reference(const AttitudeSetpoint& s, Real measured_psi, AdapterEvents& events) const noexcept;

  Controller& controller_;
  Input authority_;
  Real threshold_;
  Real max_pitch_rad_;
  std::vector<Output> preview_;
  bool has_valid_angles_ = false;
  Output last_angles_ = Output::Zero();
  Real last_thrust_ = 0.0;
};

}  // namespace afmpc
