#include "afmpc/mpc/mpc_config.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/condenser.hpp"
#include "afmpc/mpc/latency_predictor.hpp"
#include "afmpc/observer/observer_registry.hpp"

namespace afmpc {
namespace {

// Only the ratios of the weights matter (scaling all of them scales the cost). With every
// weight in [1e-6, 1e6] they stay within 1e12, where the design (the unconstrained feedback and
// the steady-state gain K_d of paper §2) is solvable in double precision; it fails from about
// 1e15 (output weight 1e-6 against input weight 1e9).
constexpr Real kSmallestWeight = 1e-6;
constexpr Real kLargestWeight = 1e6;

/// output_weight: in [1e-6, 1e6] (a channel without weight is not controlled and has no steady
/// state); input and move weights: 0 (off) or in [1e-6, 1e6].
void validate_weights(const char* field, const Eigen::Vector3<Real>& w, bool zero_allowed) {
  for (int i = 0; i < 3; ++i) {
    const Real v = w(i);
    if (zero_allowed && v == 0.0) continue;
    if (!(v >= kSmallestWeight && v <= kLargestWeight)) {
      AFMPC_RAISE(ParameterError(std::string(field) + "[" + std::to_string(i) + "]",
                                 zero_allowed
                                     ? "0 or in [1e-6, 1e6] (weight ratios beyond 1e12 defeat the design)"
                                     : "in [1e-6, 1e6] (weight ratios beyond 1e12 defeat the design)",
                                 "got " + format_number(v)));
    }
  }
}

}  // namespace

void MpcConfig::validate() const {
  AFMPC_TRY { fuzzy.validate(); }
  AFMPC_CATCH(const ParameterError& e) { AFMPC_RAISE_CAUGHT(e.nested_in("fuzzy")); }
  AFMPC_TRY { horizon.validate(); }
  AFMPC_CATCH(const ParameterError& e) { AFMPC_RAISE_CAUGHT(e.nested_in("horizon")); }
  // The threshold compares the norm of the attitude error: with references within |phi|, |psi|
  // <= pi and |theta| < 1.5 it stays below 10 rad, so a larger threshold would never be crossed.
  if (horizon.threshold_rad > 10.0) {
    AFMPC_RAISE(ParameterError("horizon.threshold_rad",
                               "in (0, 10] rad (above, no attitude error crosses it)",
                               "got " + format_number(horizon.threshold_rad)));
  }
  if (observer) {
    AFMPC_TRY {
      observer->validate();
      validate_observer_law(*observer);
    }
    AFMPC_CATCH(const ParameterError& e) { AFMPC_RAISE_CAUGHT(e.nested_in("observer")); }
  }
  validate_weights("output_weight", output_weight, false);
  validate_weights("input_weight", input_weight, true);
  validate_weights("move_weight", move_weight, true);
  // Weights and Nc, with the condenser's rules (field names are the same as here).
  CondenserConfig condenser = CondenserConfig::from(*this);
  AFMPC_TRY { condenser.validate(); }
  AFMPC_CATCH(const ParameterError& e) {
    AFMPC_RAISE_CAUGHT(e.field() == "max_prediction_horizon" ? e.nested_in("horizon") : e);
  }
  if (!std::isfinite(rate_limit_fraction) || rate_limit_fraction <= 0.0 || rate_limit_fraction > 2.0) {
    AFMPC_RAISE(
        ParameterError("rate_limit_fraction", "in (0, 2]", "got " + format_number(rate_limit_fraction)));
  }
  if (model != PredictionModel::hover && model != PredictionModel::fuzzy) {
    AFMPC_RAISE(ParameterError("model", "hover or fuzzy", "got an unknown enumerator"));
  }
  if (control_horizon > kMaxControlHorizon) {
    AFMPC_RAISE(ParameterError("control_horizon",
                               "1 .. " + std::to_string(kMaxControlHorizon) + " (QP solver capacity)",
                               "got " + std::to_string(control_horizon)));
  }
  if (!std::isfinite(fault_hold_s) || fault_hold_s < 0.0) {
    AFMPC_RAISE(ParameterError("fault_hold_s", ">= 0 and finite", "got " + format_number(fault_hold_s)));
  }
  if (prediction_step_samples < 1 || prediction_step_samples > kMaxPredictionStepSamples) {
    AFMPC_RAISE(ParameterError("prediction_step_samples", "1 .. " + std::to_string(kMaxPredictionStepSamples),
                               "got " + std::to_string(prediction_step_samples)));
  }
  LatencyPredictor::validate_latency(measurement_latency_samples);
  validate_actuator_time_constant(actuator_time_constant_s);
  if (actuator_time_constant_s > 0.0 && fuzzy.discretisation != Discretisation::zoh) {
    AFMPC_RAISE(ParameterError("actuator_time_constant_s", "0 unless fuzzy.discretisation is zoh",
                               "got " + format_number(actuator_time_constant_s) + " with euler"));
  }
  timing.validate();
  if (normalised_weights) {
    AFMPC_TRY { normalised_weights->validate(); }
    AFMPC_CATCH(const ParameterError& e) { AFMPC_RAISE_CAUGHT(e.nested_in("normalised_weights")); }
  }
  if (max_qp_iterations < 0) {
    AFMPC_RAISE(ParameterError("max_qp_iterations", ">= 0 (0: automatic)",
                               "got " + std::to_string(max_qp_iterations)));
  }
}

}  // namespace afmpc
