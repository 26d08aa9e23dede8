#pragma once
/// Rotor mixer: body torques <-> rotor speeds squared (paper §1).
#include <Eigen/Core>

#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

using RotorSpeedsSquared = Eigen::Matrix<Real, 4, 1>;  ///< [omega_1^2 .. omega_4^2] [(rad/s)^2]

/// The paper's allocation u = M w with w = [omega_1^2 .. omega_4^2]:
///   M = [ 0     k_T l  0     -k_T l ]
///       [-k_T l 0      k_T l  0     ]
///       [ k_D  -k_D    k_D   -k_D   ]
/// completed by the collective-thrust row T = k_T (w1 + w2 + w3 + w4) so it can be inverted.
class RotorMixer {
 public:
  explicit RotorMixer(const QuadrotorParams& params);

  /// The paper's 3x4 torque matrix M.
  [[nodiscard]] const Eigen::Matrix<Real, 3, 4>& torque_matrix() const { return torque_matrix_; }

  /// u = M w [N m].
  [[nodiscard]] Input torques(const RotorSpeedsSquared& w) const;
  /// Total thrust k_T sum(w) [N].
  [[nodiscard]] Real thrust(const RotorSpeedsSquared& w) const;

  /// w solving [M; k_T 1'] w = [u; thrust]; thrust defaults to the hover thrust m g.
  [[nodiscard]] RotorSpeedsSquared speeds_squared(const Input& u) const;
  [[nodiscard]] RotorSpeedsSquared speeds_squared(const Input& u, Real thrust_n) const;

  /// True when every rotor speed sqrt(w_i) lies in [omega_min, omega_max] (w_i >= 0 required).
  [[nodiscard]] bool within_rotor_limits(const RotorSpeedsSquared& w) const;

 private:
  Eigen::Matrix<Real, 3, 4> torque_matrix_;
  Eigen::Matrix4<Real> inverse_;  // inverse of [M; k_T 1']
  Real thrust_coefficient_;
  Real hover_thrust_;
  Real omega_min_;
  Real omega_max_;
};

}  // namespace afmpc
