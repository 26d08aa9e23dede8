#include "afmpc/cascade/attitude_p.hpp"

#include <algorithm>
#include <cmath>

#include "afmpc/control/attitude_quaternion.hpp"

namespace afmpc {
namespace {

/// PX4's corner case of the reduced attitude: a tilt of (almost) 180 deg about world x or y.
constexpr Real kOppositeAxisComponent = 1.0 - 1e-5;
/// Below this norm of (1 + a.b, a x b) the shortest rotation's axis is undefined (a = -b).
constexpr Real kDegenerateTilt = 1e-6;
/// Yaw weights below which PX4 does not compensate the yaw gain (the yaw error is ~0 anyway).
constexpr Real kSmallestCompensatedWeight = 1e-4;

/// qd_red = q_t q, q_t the shortest rotation taking R(q) e3 onto R(qd) e3; qd for opposite axes.
Eigen::Quaternion<Real> reduced_attitude(const Eigen::Quaternion<Real>& q,
                                         const Eigen::Quaternion<Real>& qd) noexcept {
  const Eigen::Vector3<Real> e_z = q * Eigen::Vector3<Real>::UnitZ();
  const Eigen::Vector3<Real> e_zd = qd * Eigen::Vector3<Real>::UnitZ();
  const Eigen::Vector3<Real> axis = e_z.cross(e_zd);
  Eigen::Quaternion<Real> tilt(1.0 + e_z.dot(e_zd), axis.x(), axis.y(), axis.z());
  const Real norm = tilt.norm();
  if (!(norm > kDegenerateTilt)) return qd;
  tilt.coeffs() /= norm;
  if (std::abs(tilt.x()) > kOppositeAxisComponent || std::abs(tilt.y()) > kOppositeAxisComponent) return qd;
  return tilt * q;
}

}  // namespace

Eigen::Vector3<Real> attitude_error(const Eigen::Quaternion<Real>& q_in, const Eigen::Quaternion<Real>& qd_in,
                                    Real yaw_weight) noexcept {
  const Eigen::Quaternion<Real> q = q_in.normalized(), qd = qd_in.normalized();
  const Eigen::Quaternion<Real> qd_red = reduced_attitude(q, qd);
  const Eigen::Quaternion<Real> mix = canonical(qd_red.conjugate() * qd);
  const Real mix_w = std::clamp(mix.w(), -1.0, 1.0), mix_z = std::clamp(mix.z(), -1.0, 1.0);
  const Eigen::Quaternion<Real> yaw(std::cos(yaw_weight * std::acos(mix_w)), 0.0, 0.0,
                                    std::sin(yaw_weight * std::asin(mix_z)));
  const Eigen::Quaternion<Real> error = canonical(q.conjugate() * (qd_red * yaw));
  return 2.0 * error.vec();
}

AttitudeP::AttitudeP(const AttitudeGains& gains) noexcept : gains_(gains), gain_(gains.p_per_s) {
  if (gains.yaw_weight > kSmallestCompensatedWeight) gain_(2) /= gains.yaw_weight;
}

Eigen::Vector3<Real> AttitudeP::rate_setpoint(const Eigen::Quaternion<Real>& q,
                                              const Eigen::Quaternion<Real>& qd, Real yaw_rate_ff_rad_s,
                                              bool* clamped) const noexcept {
  Eigen::Vector3<Real> rate = attitude_error(q, qd, gains_.yaw_weight).cwiseProduct(gain_);
  if (yaw_rate_ff_rad_s != 0.0)
    rate += (q.normalized().conjugate() * Eigen::Vector3<Real>::UnitZ()) * yaw_rate_ff_rad_s;
  bool any = false;
  for (int i = 0; i < 3; ++i) {
    const Real limit = gains_.rate_max_rad_s(i);
    any = any || std::abs(rate(i)) > limit;
    rate(i) = std::clamp(rate(i), -limit, limit);
  }
  if (clamped != nullptr) *clamped = any;
  return rate;
}

}  // namespace afmpc
