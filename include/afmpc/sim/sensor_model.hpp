#pragma once
/// What the controller measures of the true state: attitude estimate noise, a rate gyro and a
/// fixed measurement latency (issue 14).
///
/// At controller sample k (t_k = k ts) the sensor sees the true state x_k = [phi, p, theta, q,
/// psi, r] and forms
///   z_k = [phi_k + s e1_k, g_p, theta_k + s e2_k, g_q, psi_k + s e3_k, g_r],
/// where s = attitude_noise_rad, e_k are independent N(0, 1) (stream noise_stream::kAttitudeNoise,
/// the order phi, theta, psi) and (g_p, g_q, g_r) = GyroModel::measure(p_k, q_k, r_k). Angles are
/// not wrapped. The controller at sample k receives
///   y_k = z_{k-L}  for k >= L,     y_k = z_0  for k < L   (the first measurement held),
/// with L = latency_s / ts samples: the noise is drawn when the sample is taken, then delayed.
#include <cstdint>

#include "afmpc/model/types.hpp"
#include "afmpc/sim/delay_line.hpp"
#include "afmpc/sim/gaussian_noise.hpp"
#include "afmpc/sim/gyro_model.hpp"

namespace afmpc {

/// The sensor and timing settings of a run; all zero / false (the default) is the paper's
/// perfect, immediate measurement.
struct SensorConfig {
  GyroConfig gyro;                  ///< the body-rate measurement
  double attitude_noise_rad = 0.0;  ///< standard deviation of each angle's estimate noise [rad], in [0, 0.5]
  double latency_s = 0.0;           ///< measurement latency [s]: an integer multiple of ts, in [0, 1]
  /// The command of sample k applies during [t_{k+1}, t_{k+2}) (CommandDelay; the closed loop
  /// applies it, SensorModel does not use this flag).
  bool computation_delay = false;

  /// Throws ParameterError naming the field: "gyro.<field>" (GyroConfig::validate),
  /// "attitude_noise_rad", "latency_s" (finite, in [0, 1] s, an integer multiple of ts within
  /// relative slack 1e-9), "sample_time_s" (> 0, finite).
  void validate(double sample_time_s) const;
  /// L = latency_s / ts (0 for no latency). Calls validate(sample_time_s).
  [[nodiscard]] long latency_samples(double sample_time_s) const;
  /// True when nothing is set: the measurement is the true state, at once.
  [[nodiscard]] bool ideal() const;
};

/// The measurement chain of SensorConfig at sample period ts, drawing from the streams of `seed`.
/// The ring buffer of the latency is allocated at construction; measure() allocates nothing.
class SensorModel {
 public:
  /// Throws ParameterError from config.validate(sample_time_s).
  SensorModel(const SensorConfig& config, double sample_time_s, std::uint64_t seed);

  /// y_k for the true state x_k of sample k. Call once per controller sample, in order.
  /// With an ideal config it returns `truth` bit for bit.
  State measure(const State& truth) noexcept;
  /// Back to sample 0: the gyro's bias and every stream at their start, the latency buffer empty.
  void reset() noexcept;

  /// L, the latency in samples.
  [[nodiscard]] long latency_samples() const noexcept { return delay_.samples(); }

 private:
  State sample(const State& truth) noexcept;  ///< z_k

  GyroModel gyro_;
  GaussianStream attitude_;
  double attitude_sigma_;
  DelayLine<State> delay_;
};

}  // namespace afmpc
