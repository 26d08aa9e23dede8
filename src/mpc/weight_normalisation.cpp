#include "afmpc/mpc/weight_normalisation.hpp"

#include <cmath>
#include <string>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/mpc_config.hpp"

namespace afmpc {

void WeightNormalisation::validate() const {
  for (int i = 0; i < kOutputDim; ++i) {
    const Real s = reference_scale_rad(i);
    if (!std::isfinite(s) || s <= 0.0) {
      AFMPC_RAISE(ParameterError("reference_scale_rad[" + std::to_string(i) + "]", "> 0 and finite [rad]",
                                 "got " + format_number(s)));
    }
  }
}

MpcConfig resolve_weights(const MpcConfig& config, const InputBounds& bounds) {
  if (!config.normalised_weights) return config;
  MpcConfig out = config;
  const Output& s = config.normalised_weights->reference_scale_rad;
  const Input torque_scale = bounds.upper.cwiseProduct(bounds.upper);
  out.output_weight = config.output_weight.cwiseQuotient(s.cwiseProduct(s));
  out.input_weight = config.input_weight.cwiseQuotient(torque_scale);
  out.move_weight = config.move_weight.cwiseQuotient(torque_scale);
  out.normalised_weights.reset();
  return out;
}

}  // namespace afmpc
