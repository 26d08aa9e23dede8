#pragma once
/// The quaternion attitude P law of PX4's mc_att_control (AttitudeControl), after Brescianini,
/// Hehn, D'Andrea, "Nonlinear Quadrocopter Attitude Control", technical report, ETH Zurich
/// (IDSC), 2013. Quaternion conventions: afmpc/control/attitude_quaternion.hpp.
#include <Eigen/Geometry>

#include "afmpc/scalar.hpp"

namespace afmpc {

/// The attitude error e_q [rad-like, = 2 sin(alpha/2) axis] of q (measured) towards qd (desired),
/// both body-to-world unit quaternions, with the tilt corrected before the yaw:
///  1. tilt: q_t = the shortest rotation taking the body z axis e_z = R(q) e3 onto e_zd = R(qd) e3
///     (world frame); the reduced desired attitude qd_red = q_t q has qd's thrust axis and q's yaw.
///     When the two axes are (nearly) opposite, |q_t.x| or |q_t.y| > 1 - 1e-5, qd_red = qd.
///  2. yaw: q_mix = canonical(qd_red^-1 qd) is a rotation about body z; only the share yaw_weight
///     of it is kept: qd' = qd_red (cos(w acos(q_mix.w)), 0, 0, sin(w asin(q_mix.z))) (w, z of q_mix
///     clamped to [-1, 1]).
///  3. error: q_e = canonical(q^-1 qd'), e_q = 2 (q_e.x, q_e.y, q_e.z) [body frame].
/// For yaw_weight = 1, e_q is the full-attitude error 2 vec(canonical(q^-1 qd)); for 0, e_q has no
/// component about e_z_d's yaw. The tilt part has the full tilt angle for every weight.
/// Preconditions: q, qd unit (normalised inside), yaw_weight in [0, 1].
Eigen::Vector3<Real> attitude_error(const Eigen::Quaternion<Real>& q, const Eigen::Quaternion<Real>& qd,
                                    Real yaw_weight) noexcept;

/// Gains and limits of the attitude loop (SI); see Px4CascadeConfig for their PX4 names.
struct AttitudeGains {
  Eigen::Vector3<Real> p_per_s = Eigen::Vector3<Real>::Zero();  ///< (MC_ROLL_P, MC_PITCH_P, MC_YAW_P) [1/s]
  Real yaw_weight = 1.0;                                        ///< MC_YAW_WEIGHT in [0, 1]
  Eigen::Vector3<Real> rate_max_rad_s = Eigen::Vector3<Real>::Zero();  ///< MC_*RATE_MAX, > 0 [rad/s]
};

/// Body-rate setpoint of the attitude loop, PX4's AttitudeControl::update:
///   w_sp = K .* e_q(q, qd, w_yaw) + R(q)^T e3 yaw_rate_ff,  then w_sp,i clamped to +-rate_max_i,
/// with K = (P_roll, P_pitch, P_yaw / w_yaw) (the division, for w_yaw > 1e-4, makes P_yaw the
/// effective yaw gain, as PX4's setProportionalGain does). yaw_rate_ff [rad/s] is a rate about the
/// world vertical, expressed in the body frame by R(q)^T. Stateless; the hot call is const.
class AttitudeP {
 public:
  /// Preconditions (checked by Px4CascadeConfig::validate, not here): gains >= 0, weight in
  /// [0, 1], rate limits > 0.
  explicit AttitudeP(const AttitudeGains& gains) noexcept;

  /// w_sp [rad/s, body frame]; `clamped` (optional) is set when any axis hit its rate limit.
  [[nodiscard]] Eigen::Vector3<Real> rate_setpoint(const Eigen::Quaternion<Real>& q,
                                                   const Eigen::Quaternion<Real>& qd,
                                                   Real yaw_rate_ff_rad_s = 0.0,
                                                   bool* clamped = nullptr) const noexcept;

  /// K of the law (yaw compensated by the weight) [1/s].
  [[nodiscard]] const Eigen::Vector3<Real>& gain() const noexcept { return gain_; }
  [[nodiscard]] const AttitudeGains& gains() const noexcept { return gains_; }

 private:
  AttitudeGains gains_;
  Eigen::Vector3<Real> gain_;
};

}  // namespace afmpc
