#pragma once
/// The body-rate PID of PX4's mc_rate_control (RateControl), on normalised torque, sampled at ts.
#include <Eigen/Core>
#include <array>

#include "afmpc/cascade/px4_cascade_config.hpp"
#include "afmpc/scalar.hpp"

namespace afmpc {

/// Per axis, the directions in which the torque was saturated at the last step (either flag may
/// be set; both freeze the integrator completely).
struct AxisSaturation {
  std::array<bool, 3> positive{};  ///< the torque could not go higher: I must not grow
  std::array<bool, 3> negative{};  ///< the torque could not go lower: I must not shrink
};

/// One sample of the rate loop, per body axis i (gains g = config's roll/pitch/yaw_rate):
///   e_k     = w_sp,k - w_k                                   [rad/s]
///   a_k     = (w_k - w_{k-1}) / ts  (0 at the first sample)  measured angular acceleration [rad/s^2]
///   f_k     = f_{k-1} + alpha (a_k - f_{k-1}),  alpha = 1 - exp(-2 pi f_c ts)  (f_0 = 0)
///   tau_k   = g.k (g.p e_k + I_k - g.d f_k) + g.ff w_sp,k    normalised torque (not clamped here)
/// so the D term acts on the measured rate only, not the setpoint. alpha is the exact
/// discretisation of the first-order low-pass f' = 2 pi f_c (a - f) under a zero-order hold of a;
/// f_c = inf gives alpha = 1 (no filter). PX4 writes the integral as the integral of k i e; here
/// I_k is that integral divided by k, so tau uses k I_k; the limit applies to k I_k:
///   e'      = min(e_k, 0) if positive[i], max(e', 0) if negative[i]   (directional freeze)
///   factor  = max(0, 1 - (e' / e_att)^2)                               (PX4's large-error attenuation)
///   I_{k+1} = clamp(I_k + factor g.i e' ts, +-g.integrator_limit / g.k)  (forward Euler)
/// A non-finite update is discarded (I kept), as PX4 does.
class RatePid {
 public:
  /// Preconditions (Px4CascadeConfig::validate): gains valid, ts > 0 finite.
  RatePid(const Px4CascadeConfig& config, Real sample_time_s) noexcept;

  /// tau_k for the measured rate w [rad/s] and setpoint w_sp [rad/s] (body frame); advances the
  /// D filter. Call integrate() afterwards with this step's saturation.
  Eigen::Vector3<Real> torque(const Eigen::Vector3<Real>& rate,
                              const Eigen::Vector3<Real>& rate_setpoint) noexcept;
  /// I_{k+1} from the error of the last torque() call.
  void integrate(const AxisSaturation& saturation) noexcept;
  void reset() noexcept;

  /// k I: the integral's share of tau [normalised torque].
  [[nodiscard]] Eigen::Vector3<Real> integral() const noexcept { return k_.cwiseProduct(integral_); }
  [[nodiscard]] const Eigen::Vector3<Real>& filtered_acceleration() const noexcept { return filtered_; }
  [[nodiscard]] Real filter_alpha() const noexcept { return alpha_; }

 private:
  Eigen::Vector3<Real> p_, i_, d_, ff_, k_, limit_;
  Real sample_time_s_;
  Real alpha_;
  Real attenuation_rate_;
  Eigen::Vector3<Real> integral_ = Eigen::Vector3<Real>::Zero();
  Eigen::Vector3<Real> filtered_ = Eigen::Vector3<Real>::Zero();
  Eigen::Vector3<Real> previous_rate_ = Eigen::Vector3<Real>::Zero();
  Eigen::Vector3<Real> error_ = Eigen::Vector3<Real>::Zero();
  bool has_previous_ = false;
};

}  // namespace afmpc
