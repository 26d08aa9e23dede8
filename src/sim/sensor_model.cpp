#include "afmpc/sim/sensor_model.hpp"

#include <cmath>
#include <string>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/sim/plant.hpp"  // integer_multiple

namespace afmpc {
namespace {

constexpr double kMaxAttitudeNoise = 0.5;  // [rad]; ~29 deg is no longer an attitude estimate
constexpr double kMaxLatency = 1.0;        // [s]; a loop a second late is not flying

/// `config` after validate(): so the gyro's errors carry the "gyro." prefix.
const SensorConfig& validated(const SensorConfig& config, double sample_time_s) {
  config.validate(sample_time_s);
  return config;
}

}  // namespace

void SensorConfig::validate(double sample_time_s) const {
  if (!(sample_time_s > 0.0) || !std::isfinite(sample_time_s))
    throw ParameterError("sample_time_s", "> 0 s and finite", "got " + format_number(sample_time_s));
  try {
    gyro.validate();
  } catch (const ParameterError& e) {
    throw e.nested_in("gyro");
  }
  if (!(attitude_noise_rad >= 0.0 && attitude_noise_rad <= kMaxAttitudeNoise)) {
    throw ParameterError("attitude_noise_rad", "in [0, 0.5] rad (a standard deviation)",
                         "got " + format_number(attitude_noise_rad));
  }
  if (!(latency_s >= 0.0 && latency_s <= kMaxLatency))
    throw ParameterError("latency_s", "in [0, 1] s", "got " + format_number(latency_s));
  if (latency_s > 0.0 && integer_multiple(latency_s, sample_time_s) == 0) {
    throw ParameterError("latency_s",
                         "an integer multiple of sample_time_s (" + format_number(sample_time_s) +
                             " s) within relative slack 1e-9",
                         "got " + format_number(latency_s));
  }
}

long SensorConfig::latency_samples(double sample_time_s) const {
  validate(sample_time_s);
  return latency_s > 0.0 ? integer_multiple(latency_s, sample_time_s) : 0;
}

bool SensorConfig::ideal() const {
  return gyro.ideal() && attitude_noise_rad == 0.0 && latency_s == 0.0 && !computation_delay;
}

SensorModel::SensorModel(const SensorConfig& config, double sample_time_s, std::uint64_t seed)
    : gyro_(validated(config, sample_time_s).gyro, sample_time_s, seed),
      attitude_(stream_seed(seed, noise_stream::kAttitudeNoise)),
      attitude_sigma_(config.attitude_noise_rad),
      delay_(config.latency_samples(sample_time_s)) {}

State SensorModel::sample(const State& truth) noexcept {
  using namespace state_index;
  State z = truth;
  if (attitude_sigma_ > 0.0) {
    for (int i : {kPhi, kTheta, kPsi}) z(i) += attitude_sigma_ * attitude_.next();
  }
  const Eigen::Vector3d rate = gyro_.measure(Eigen::Vector3d(truth(kP), truth(kQ), truth(kR)));
  z(kP) = rate(0);
  z(kQ) = rate(1);
  z(kR) = rate(2);
  return z;
}

State SensorModel::measure(const State& truth) noexcept { return delay_.shift(sample(truth)); }

void SensorModel::reset() noexcept {
  gyro_.reset();
  attitude_.reset();
  delay_.reset();
}

}  // namespace afmpc
