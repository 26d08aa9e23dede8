#include "afmpc/mpc/mpc_config.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/condenser.hpp"

namespace afmpc {
void MpcConfig::validate() const {
  try {
    fuzzy.validate();
  } catch (const ParameterError& e) {
    throw e.nested_in("fuzzy");
  }
  try {
    horizon.validate();
  } catch (const ParameterError& e) {
    throw e.nested_in("horizon");
  }
  if (observer) {
    try {
      observer->validate();
    } catch (const ParameterError& e) {
      throw e.nested_in("observer");
    }
  }
  // Weights and Nc, with the condenser's rules (field names are the same as here).
  CondenserConfig condenser = CondenserConfig::from(*this);
  try {
    condenser.validate();
  } catch (const ParameterError& e) {
    if (e.field() == "max_prediction_horizon") throw e.nested_in("horizon");
    throw;
  }
  if (!std::isfinite(rate_limit_fraction) || rate_limit_fraction <= 0.0 || rate_limit_fraction > 2.0) {
    throw ParameterError("rate_limit_fraction", "in (0, 2]", "got " + format_number(rate_limit_fraction));
  }
  if (model != PredictionModel::hover && model != PredictionModel::fuzzy) {
    throw ParameterError("model", "hover or fuzzy", "got an unknown enumerator");
  }
  if (control_horizon > kMaxControlHorizon) {
    throw ParameterError("control_horizon",
                         "1 .. " + std::to_string(kMaxControlHorizon) + " (QP solver capacity)",
                         "got " + std::to_string(control_horizon));
  }
  if (!std::isfinite(fault_hold_s) || fault_hold_s < 0.0) {
    throw ParameterError("fault_hold_s", ">= 0 and finite", "got " + format_number(fault_hold_s));
  }
  if (max_qp_iterations < 0) {
    throw ParameterError("max_qp_iterations", ">= 0 (0: automatic)",
                         "got " + std::to_string(max_qp_iterations));
  }
}

}  // namespace afmpc
