#include "afmpc/sim/gyro_model.hpp"

#include <cmath>
#include <string>

#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

/// Throws ParameterError(field, allowed) unless lo <= value <= hi (NaN fails).
void require_within(const std::string& field, double value, double lo, double hi, const char* allowed) {
  if (!(value >= lo && value <= hi)) throw ParameterError(field, allowed, "got " + format_number(value));
}

double checked_sample_time(double sample_time_s) {
  if (!(sample_time_s > 0.0) || !std::isfinite(sample_time_s))
    throw ParameterError("sample_time_s", "> 0 s and finite", "got " + format_number(sample_time_s));
  return sample_time_s;
}

}  // namespace

void GyroConfig::validate() const {
  require_within("noise_density", noise_density, 0.0, 1.0, "in [0, 1] rad/s/sqrt(Hz)");
  for (int i = 0; i < 3; ++i) {
    if (!(std::abs(bias(i)) <= 1.0)) {
      throw ParameterError("bias", "|b| <= 1 rad/s on each axis",
                           "entry " + std::to_string(i) + " is " + format_number(bias(i)));
    }
  }
  require_within("bias_random_walk", bias_random_walk, 0.0, 1.0, "in [0, 1] rad/s/sqrt(s)");
}

bool GyroConfig::ideal() const { return noise_density == 0.0 && bias.isZero(0.0) && bias_random_walk == 0.0; }

GyroModel::GyroModel(const GyroConfig& config, double sample_time_s, std::uint64_t seed)
    : initial_bias_(config.bias),
      bias_(config.bias),
      noise_sigma_(0.0),
      walk_sigma_(0.0),
      white_(stream_seed(seed, noise_stream::kGyroWhiteNoise)),
      walk_(stream_seed(seed, noise_stream::kGyroBiasWalk)) {
  config.validate();
  const double ts = checked_sample_time(sample_time_s);
  noise_sigma_ = config.noise_density * std::sqrt(1.0 / ts);
  walk_sigma_ = config.bias_random_walk * std::sqrt(ts);
}

Eigen::Vector3d GyroModel::measure(const Eigen::Vector3d& true_rate) noexcept {
  Eigen::Vector3d measured = true_rate;
  if (!bias_.isZero(0.0)) measured += bias_;
  if (noise_sigma_ > 0.0) {
    for (int i = 0; i < 3; ++i) measured(i) += noise_sigma_ * white_.next();
  }
  if (walk_sigma_ > 0.0) {
    for (int i = 0; i < 3; ++i) bias_(i) += walk_sigma_ * walk_.next();
  }
  return measured;
}

void GyroModel::reset() noexcept {
  bias_ = initial_bias_;
  white_.reset();
  walk_.reset();
}

}  // namespace afmpc
