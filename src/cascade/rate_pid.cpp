#include "afmpc/cascade/rate_pid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace afmpc {

RatePid::RatePid(const Px4CascadeConfig& config, Real sample_time_s) noexcept
    : sample_time_s_(sample_time_s),
      alpha_(1.0 - std::exp(-2.0 * std::numbers::pi_v<Real> * config.d_term_cutoff_hz * sample_time_s)),
      attenuation_rate_(config.integrator_attenuation_rate_rad_s) {
  const Px4RateGains* axes[] = {&config.roll_rate, &config.pitch_rate, &config.yaw_rate};
  for (int i = 0; i < 3; ++i) {
    const Px4RateGains& g = *axes[i];
    p_(i) = g.p;
    i_(i) = g.i;
    d_(i) = g.d;
    ff_(i) = g.ff;
    k_(i) = g.k;
    limit_(i) = g.integrator_limit / g.k;
  }
}

void RatePid::reset() noexcept {
  integral_.setZero();
  filtered_.setZero();
  previous_rate_.setZero();
  error_.setZero();
  has_previous_ = false;
}

Eigen::Vector3<Real> RatePid::torque(const Eigen::Vector3<Real>& rate,
                                     const Eigen::Vector3<Real>& rate_setpoint) noexcept {
  const Eigen::Vector3<Real> acceleration =
      has_previous_ ? Eigen::Vector3<Real>((rate - previous_rate_) / sample_time_s_)
                    : Eigen::Vector3<Real>::Zero();
  filtered_ += alpha_ * (acceleration - filtered_);
  previous_rate_ = rate;
  has_previous_ = true;
  error_ = rate_setpoint - rate;
  const Eigen::Vector3<Real> pid = p_.cwiseProduct(error_) + integral_ - d_.cwiseProduct(filtered_);
  return k_.cwiseProduct(pid) + ff_.cwiseProduct(rate_setpoint);
}

void RatePid::integrate(const AxisSaturation& saturation) noexcept {
  for (int i = 0; i < 3; ++i) {
    const auto axis = static_cast<std::size_t>(i);
    Real e = error_(i);
    if (saturation.positive[axis]) e = std::min(e, 0.0);
    if (saturation.negative[axis]) e = std::max(e, 0.0);
    const Real ratio = e / attenuation_rate_;  // 0 for an infinite attenuation rate
    const Real factor = std::max(0.0, 1.0 - ratio * ratio);
    const Real next = integral_(i) + factor * i_(i) * e * sample_time_s_;
    if (std::isfinite(next)) integral_(i) = std::clamp(next, -limit_(i), limit_(i));
  }
}

}  // namespace afmpc
