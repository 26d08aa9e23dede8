#pragma once
/// A rate gyro sampled by the controller: white noise, a bias and a bias random walk (issue 14).
///
/// At controller sample k (period ts) the measured body rate is, per axis (p, q, r),
///   w_m,k = w_k + b_k + sigma n_k,           sigma = noise_density sqrt(1 / ts),
///   b_{k+1} = b_k + bias_random_walk sqrt(ts) n'_k,   b_0 = bias,
/// with n_k, n'_k independent N(0, 1) (sim/gaussian_noise.hpp; streams noise_stream::kGyroWhiteNoise
/// and kGyroBiasWalk of the seed, three values per sample in the order p, q, r).
/// Assumption: the gyro's white noise (two-sided density noise_density^2 [(rad/s)^2/Hz]) is
/// band-limited at the sample rate, as by an anti-aliasing filter averaging over one period, so a
/// sample's standard deviation is noise_density / sqrt(ts); a faster controller sees noisier
/// samples. The walk's density [rad/s/sqrt(s)] is the same as [rad/s^2/sqrt(Hz)] of datasheets.
/// Typical values (PX4 SITL IMU models): noise_density 3.4e-4 .. 8.7e-4 rad/s/sqrt(Hz), bias
/// random walk 3.9e-5 rad/s/sqrt(s), turn-on bias up to 8.7e-3 rad/s.
#include <Eigen/Core>
#include <cstdint>

#include "afmpc/sim/gaussian_noise.hpp"

namespace afmpc {

/// The gyro's error model; all zero (the default) is a perfect gyro.
struct GyroConfig {
  double noise_density = 0.0;                      ///< [rad/s/sqrt(Hz)], in [0, 1]
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();  ///< b_0 on (p, q, r) [rad/s], each |b| <= 1
  double bias_random_walk = 0.0;                   ///< [rad/s/sqrt(s)], in [0, 1]

  /// Throws ParameterError naming "noise_density", "bias" or "bias_random_walk" when a value is
  /// not finite or outside its range (the bounds are ~1000 x real MEMS gyros: a larger value is
  /// a unit mistake, e.g. deg/s for rad/s).
  void validate() const;
  /// True when every value is zero: measure() returns the true rate unchanged.
  [[nodiscard]] bool ideal() const;
};

/// The gyro of GyroConfig at sample period ts, drawing from the streams of `seed`.
class GyroModel {
 public:
  /// Throws ParameterError from config.validate() or "sample_time_s" (> 0, finite).
  GyroModel(const GyroConfig& config, double sample_time_s, std::uint64_t seed);

  /// w_m,k for the true rate w_k = (p, q, r) [rad/s] of sample k; then advances b to b_{k+1}.
  /// Call once per controller sample, in order. A term whose coefficient is 0 draws nothing and
  /// adds nothing, so a perfect gyro returns true_rate bit for bit. Allocation-free.
  Eigen::Vector3d measure(const Eigen::Vector3d& true_rate) noexcept;
  /// Back to sample 0: b = config.bias and both streams at their first value.
  void reset() noexcept;

  /// b_k, the bias of the next measurement [rad/s].
  [[nodiscard]] const Eigen::Vector3d& bias() const noexcept { return bias_; }
  /// sigma = noise_density / sqrt(ts) [rad/s], the standard deviation of one sample's noise.
  [[nodiscard]] double noise_sigma() const noexcept { return noise_sigma_; }
  /// bias_random_walk sqrt(ts) [rad/s], the standard deviation of one step of the bias.
  [[nodiscard]] double walk_sigma() const noexcept { return walk_sigma_; }

 private:
  Eigen::Vector3d initial_bias_;
  Eigen::Vector3d bias_;
  double noise_sigma_;
  double walk_sigma_;
  GaussianStream white_;
  GaussianStream walk_;
};

}  // namespace afmpc
