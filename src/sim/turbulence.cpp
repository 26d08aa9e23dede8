#include "afmpc/sim/turbulence.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/sim/gaussian_noise.hpp"

namespace afmpc {
namespace {

constexpr double kMaxIntensity = 1e6;  // [N m], the torque limit of every scenario signal
constexpr double kMaxSteps = 1e7;      // grid cells of one run (24 bytes each)

/// n = ceil(duration / h - 1e-9), after checking both.
long grid_steps(double step_s, double duration_s) {
  if (!(step_s > 0.0) || !std::isfinite(step_s))
    throw ParameterError("integration_step_s", "> 0 s and finite", "got " + format_number(step_s));
  if (!(duration_s >= 0.0) || !std::isfinite(duration_s))
    throw ParameterError("duration_s", ">= 0 s and finite", "got " + format_number(duration_s));
  const double steps = std::ceil(duration_s / step_s - 1e-9);
  if (!(steps <= kMaxSteps)) {
    throw ParameterError("duration_s", "at most 1e7 steps of integration_step_s",
                         "got " + format_number(duration_s) + " s = " + format_number(steps) + " steps");
  }
  return steps > 0.0 ? static_cast<long>(steps) : 0;
}

}  // namespace

void TurbulenceConfig::validate() const {
  for (int i = 0; i < 3; ++i) {
    if (!(intensity_nm(i) >= 0.0 && intensity_nm(i) <= kMaxIntensity)) {
      throw ParameterError("intensity_nm", "in [0, 1e6] N m on each axis",
                           "entry " + std::to_string(i) + " is " + format_number(intensity_nm(i)));
    }
  }
  if (!(bandwidth_hz > 0.0) || !std::isfinite(bandwidth_hz))
    throw ParameterError("bandwidth_hz", "> 0 Hz and finite", "got " + format_number(bandwidth_hz));
}

TurbulenceTorque::TurbulenceTorque(const TurbulenceConfig& config, double integration_step_s,
                                   double duration_s, std::uint64_t seed)
    : step_s_(integration_step_s), correlation_(0.0) {
  config.validate();
  const long n = grid_steps(integration_step_s, duration_s);
  if (!(config.bandwidth_hz <= 0.5 / step_s_)) {
    throw ParameterError(
        "bandwidth_hz",
        "<= " + format_number(0.5 / step_s_) + " Hz (1 / (2 h), the Nyquist frequency of the grid)",
        "got " + format_number(config.bandwidth_hz));
  }
  correlation_ = std::exp(-2.0 * std::numbers::pi * config.bandwidth_hz * step_s_);
  const double innovation = std::sqrt(1.0 - correlation_ * correlation_);
  samples_.assign(static_cast<std::size_t>(n) + 1, Input::Zero());
  GaussianStream noise(stream_seed(seed, noise_stream::kTurbulence));
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      const double sigma = config.intensity_nm(axis);
      const double draw = noise.next();  // drawn for every axis, so one axis's intensity moves no other's
      if (sigma == 0.0) continue;
      samples_[i](axis) =
          i == 0 ? sigma * draw : correlation_ * samples_[i - 1](axis) + sigma * innovation * draw;
    }
  }
}

Input TurbulenceTorque::at(double t) const noexcept {
  const double cell = std::floor(t / step_s_ + 1e-9);
  const double last = static_cast<double>(samples_.size() - 1);
  if (!(cell > 0.0)) return samples_.front();  // t < h, before 0, or NaN
  if (cell >= last) return samples_.back();
  return samples_[static_cast<std::size_t>(cell)];
}

}  // namespace afmpc
