#include "afmpc/sim/motor_model.hpp"

#include <algorithm>
#include <cmath>

#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

void require_time_constant(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw ParameterError(field, "> 0 and finite [s]", "got " + format_number(value));
  }
}

}  // namespace

void MotorConfig::validate() const {
  require_time_constant("spin_up_time_constant_s", spin_up_time_constant_s);
  require_time_constant("spin_down_time_constant_s", spin_down_time_constant_s);
}

double MotorConfig::fastest_time_constant_s() const noexcept {
  return std::min(spin_up_time_constant_s, spin_down_time_constant_s);
}

MotorModel::MotorModel(MotorConfig config) : config_(config) { config_.validate(); }

RotorSpeeds MotorModel::derivative(const RotorSpeeds& omega, const RotorSpeeds& omega_cmd) const noexcept {
  RotorSpeeds rate;
  for (int i = 0; i < 4; ++i) {
    const double tau =
        omega_cmd(i) > omega(i) ? config_.spin_up_time_constant_s : config_.spin_down_time_constant_s;
    rate(i) = (omega_cmd(i) - omega(i)) / tau;
  }
  return rate;
}

}  // namespace afmpc
