#pragma once
/// A Dryden-like turbulence torque: white noise through a first-order shaping filter per axis
/// (issue 14; the forming-filter idea of the MIL-F-8785C Dryden model, applied to the body
/// torque directly instead of to an air velocity through an aerodynamic model).
///
/// Continuous model, per axis (u1, u2, u3) [N m]: the stationary Ornstein-Uhlenbeck process
///   d' = -2 pi f_b d + sigma sqrt(4 pi f_b) w(t),   w unit white noise,
/// with variance sigma^2 = intensity_nm^2 and autocorrelation R(tau) = sigma^2 exp(-2 pi f_b |tau|)
/// (a first-order low-pass of corner f_b [Hz]). Sampled exactly on the grid t_i = i h:
///   d_0 ~ N(0, sigma^2),  d_{i+1} = a d_i + sigma sqrt(1 - a^2) n_{i+1},  a = exp(-2 pi f_b h),
/// n_i independent N(0, 1) (stream noise_stream::kTurbulence of the seed, per i the order u1, u2,
/// u3). Every d_i has the stationary distribution, so there is no start-up transient.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "afmpc/model/types.hpp"

namespace afmpc {

/// The turbulence's statistics; zero intensity (the default) is no turbulence.
struct TurbulenceConfig {
  Eigen::Vector3d intensity_nm =
      Eigen::Vector3d::Zero();  ///< stationary standard deviation per axis [N m], >= 0
  double bandwidth_hz = 1.0;    ///< corner frequency f_b of the filter [Hz], > 0

  /// Throws ParameterError naming "intensity_nm" (finite, >= 0, <= 1e6 N m) or "bandwidth_hz"
  /// (> 0, finite).
  void validate() const;
};

/// One realisation of the turbulence torque over a run, precomputed at construction.
class TurbulenceTorque {
 public:
  /// Draws d_0 .. d_n on t_i = i h, n = ceil(duration_s / h - 1e-9) (the grid covers the run).
  /// Throws ParameterError from config.validate(), "integration_step_s" (> 0, finite),
  /// "duration_s" (>= 0, finite, at most 1e7 steps of h) and "bandwidth_hz" (<= 1 / (2 h),
  /// the Nyquist frequency of the grid).
  TurbulenceTorque(const TurbulenceConfig& config, double integration_step_s, double duration_s,
                   std::uint64_t seed);

  /// d(t) [N m] as a zero-order hold on the grid: d_i with i = floor(t / h + 1e-9) (the 1e-9
  /// absorbs the rounding of t = i h computed as a product), clamped to [0, n]: a t before 0 or
  /// NaN reads d_0, a t after the run d_n. Note that an RK4 step [t_i, t_i + h] evaluated at its
  /// end stage t_i + h reads d_{i+1}; pass the step's start time to hold d_i over the whole step.
  [[nodiscard]] Input at(double t) const noexcept;

  /// d_0 .. d_n, in grid order.
  [[nodiscard]] std::span<const Input> samples() const noexcept { return samples_; }
  /// h [s].
  [[nodiscard]] double step_s() const noexcept { return step_s_; }
  /// a = exp(-2 pi f_b h), the correlation of consecutive samples.
  [[nodiscard]] double correlation() const noexcept { return correlation_; }

 private:
  double step_s_;
  double correlation_;
  std::vector<Input> samples_;
};

}  // namespace afmpc
