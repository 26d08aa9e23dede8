#pragma once
/// Torque bounds from the rotor-speed limits (paper §1).
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

/// Symmetric box |u_i| <= upper_i [N m]:
///   upper_1 = upper_2 = k_T l (omega_max^2 - omega_min^2),  upper_3 = k_D (2 omega_max^2 - 2 omega_min^2).
/// For the paper's table: 0.83689 N m and 0.131277 N m.
struct InputBounds {
  Input upper = Input::Zero();

  [[nodiscard]] Input lower() const { return -upper; }
  /// Component-wise clamp into [-upper, upper]; a NaN component maps to 0.
  [[nodiscard]] Input saturate(const Input& u) const;
  /// True when every component is within the box (with absolute slack `tolerance`).
  [[nodiscard]] bool contains(const Input& u, Real tolerance = 0.0) const;
};

/// The bounds of paper §1 for these parameters.
InputBounds input_bounds(const QuadrotorParams& params);

}  // namespace afmpc
