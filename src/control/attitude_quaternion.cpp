#include "afmpc/control/attitude_quaternion.hpp"

#include <cmath>
#include <numbers>

namespace afmpc {
namespace {

/// hypot(R32, R33) below which theta is taken as exactly +-pi/2 (header).
constexpr Real kGimbalLockCos = AFMPC_SCALAR_TOLERANCE(1e-12, 5e-6);

/// R(q / |q|); all NaN when q is not finite or is zero (Eigen would leave a zero q unscaled).
Eigen::Matrix3<Real> rotation_of(const Eigen::Quaternion<Real>& q) noexcept {
  const Real norm = q.norm();
  if (!std::isfinite(norm) || norm == 0.0) return Eigen::Matrix3<Real>::Constant(std::nan(""));
  return Eigen::Quaternion<Real>(q.coeffs() / norm).toRotationMatrix();
}

}  // namespace

Eigen::Quaternion<Real> quaternion_from_euler(Real phi, Real theta, Real psi) noexcept {
  const Real cr = std::cos(0.5 * phi), sr = std::sin(0.5 * phi);
  const Real cp = std::cos(0.5 * theta), sp = std::sin(0.5 * theta);
  const Real cy = std::cos(0.5 * psi), sy = std::sin(0.5 * psi);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
          cr * cp * sy - sr * sp * cy};
}

Eigen::Quaternion<Real> quaternion_from_euler(const Output& euler) noexcept {
  return quaternion_from_euler(euler(0), euler(1), euler(2));
}

Output euler_from_quaternion(const Eigen::Quaternion<Real>& q) noexcept {
  const Eigen::Matrix3<Real> r = rotation_of(q);
  const Real cos_theta = std::hypot(r(2, 1), r(2, 2));
  if (cos_theta < kGimbalLockCos) {  // gimbal lock: phi = 0 by convention, the rest into psi
    const Real half_pi = 0.5 * std::numbers::pi_v<Real>;
    return {0.0, r(2, 0) < 0.0 ? half_pi : -half_pi, std::atan2(-r(0, 1), r(1, 1))};
  }
  return {std::atan2(r(2, 1), r(2, 2)), std::atan2(-r(2, 0), cos_theta), std::atan2(r(1, 0), r(0, 0))};
}

Real euler_singularity_measure(const Eigen::Quaternion<Real>& q) noexcept {
  const Eigen::Matrix3<Real> r = rotation_of(q);
  return std::hypot(r(2, 1), r(2, 2));
}

bool near_euler_singularity(const Eigen::Quaternion<Real>& q, Real cos_threshold) noexcept {
  return euler_singularity_measure(q) < cos_threshold;
}

Eigen::Quaternion<Real> canonical(const Eigen::Quaternion<Real>& q) noexcept {
  const Eigen::Vector4<Real>& c = q.coeffs();  // (x, y, z, w)
  Real lead = c(3);
  for (int i = 0; i < 3 && lead == 0.0; ++i) lead = c(i);
  return lead < 0.0 ? Eigen::Quaternion<Real>(-q.w(), -q.x(), -q.y(), -q.z()) : q;
}

}  // namespace afmpc
