#pragma once
/// Physical parameters of the quadrotor (paper §1 and the table of §5).
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/scalar.hpp"

namespace afmpc {

/// Rigid-body and rotor parameters, SI units. Defaults are the paper's table (§5).
struct QuadrotorParams {
  Real mass_kg = 1.545;               ///< m [kg]
  Real arm_length_m = 0.255;          ///< l [m]
  Real thrust_coefficient = 5.84e-6;  ///< k_T [N/(rad/s)^2]
  Real drag_coefficient = 1.168e-7;   ///< k_D [N m/(rad/s)^2]
  Real inertia_xx = 0.029;            ///< J_xx [kg m^2]
  Real inertia_yy = 0.029;            ///< J_yy [kg m^2]
  Real inertia_zz = 0.055;            ///< J_zz [kg m^2]
  Real omega_min = 805.0;             ///< minimum rotor speed [rad/s]
  Real omega_max = 1100.0;            ///< maximum rotor speed [rad/s]
  Real gravity = 9.81;                ///< g [m/s^2], for the hover thrust m g of the mixer

  /// The paper's table of §5 (the same as the default-constructed value; named for readers).
  static QuadrotorParams paper() { return {}; }

  /// Throws ParameterError naming the field and its allowed range when a value is invalid:
  /// every value finite; mass, arm length, k_T, k_D, inertias and g > 0; 0 < omega_min < omega_max;
  /// every value in [1e-12, 1e6] in SI units (beyond 1e6 the torque bounds and PID gains
  /// overflow; below 1e-12 is smaller than any vehicle's coefficient and defeats the designs).
  /// The rigid-body triangle inequality of the inertias is deliberately not required: the E4
  /// corner of docs/experiments.md violates it (docs/paper-notes.md).
  void validate() const;
};

}  // namespace afmpc
