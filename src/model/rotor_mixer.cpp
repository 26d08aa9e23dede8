#include "afmpc/model/rotor_mixer.hpp"

#include <Eigen/LU>
#include <cmath>

namespace afmpc {

RotorMixer::RotorMixer(const QuadrotorParams& params)
    : thrust_coefficient_(params.thrust_coefficient),
      hover_thrust_(params.mass_kg * params.gravity),
      omega_min_(params.omega_min),
      omega_max_(params.omega_max) {
  const Real kl = params.thrust_coefficient * params.arm_length_m;
  const Real kd = params.drag_coefficient;
  torque_matrix_ << 0.0, kl, 0.0, -kl,  //
      -kl, 0.0, kl, 0.0,                //
      kd, -kd, kd, -kd;
  Eigen::Matrix4<Real> full;
  full.topRows<3>() = torque_matrix_;
  full.row(3).setConstant(thrust_coefficient_);
  inverse_ = full.inverse();
}

Input RotorMixer::torques(const RotorSpeedsSquared& w) const { return torque_matrix_ * w; }

Real RotorMixer::thrust(const RotorSpeedsSquared& w) const { return thrust_coefficient_ * w.sum(); }

RotorSpeedsSquared RotorMixer::speeds_squared(const Input& u) const {
  return speeds_squared(u, hover_thrust_);
}

RotorSpeedsSquared RotorMixer::speeds_squared(const Input& u, Real thrust_n) const {
  Eigen::Vector4<Real> rhs;
  rhs << u, thrust_n;
  return inverse_ * rhs;
}

bool RotorMixer::within_rotor_limits(const RotorSpeedsSquared& w) const {
  for (int i = 0; i < 4; ++i) {
    if (!(w(i) >= 0.0)) return false;
    const Real omega = std::sqrt(w(i));
    if (omega < omega_min_ || omega > omega_max_) return false;
  }
  return true;
}

}  // namespace afmpc
