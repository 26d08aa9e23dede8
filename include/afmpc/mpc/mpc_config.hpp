#pragma once
/// Settings shared by the MPC family (docs/experiments.md "Controllers (shared settings)").
#include <algorithm>
#include <optional>

#include "afmpc/fuzzy/fuzzy_config.hpp"
#include "afmpc/model/types.hpp"
#include "afmpc/mpc/horizon_config.hpp"
#include "afmpc/mpc/mpc_timing.hpp"
#include "afmpc/mpc/weight_normalisation.hpp"
#include "afmpc/observer/observer_config.hpp"
#include "afmpc/qp/types.hpp"

namespace afmpc {

/// Which prediction model the MPC uses.
enum class PredictionModel {
  hover,  ///< one linearisation at phi = theta = 0 (plain MPC)
  fuzzy,  ///< the T-S blend at the current state, frozen over the horizon
};

/// Largest Nc: the QP has 3 Nc variables and 3 Nc rate rows, within the solver's capacity
/// (16 with the default 48 variables and 192 rows; CMake AFMPC_QP_MAX_VARIABLES).
inline constexpr int kMaxControlHorizon = std::min(qp::kMaxVariables, qp::kMaxConstraints) / kInputDim;
static_assert(kMaxControlHorizon >= 1, "the QP solver's capacity holds no MPC move (3 variables, 3 rows)");
/// Largest prediction step in samples (Tp = m ts).
inline constexpr int kMaxPredictionStepSamples = 1000;

/// The MPC family: MPC = hover + fixed; fuzzy MPC = fuzzy + fixed; AFMPC = fuzzy + adaptive;
/// DO-AFMPC = AFMPC + observer. Weights are diagonals, in absolute units unless
/// normalised_weights is present.
struct MpcConfig {
  Output output_weight = Output::Ones();      ///< Q = diag, on every predicted output (SCENARIOS: I3)
  Input input_weight = Input::Constant(0.1);  ///< W = diag, on absolute torques (paper's U'WU)
  Input move_weight = Input::Zero();          ///< optional weight on moves dU (0: off)
  /// Present: the three weights above are dimensionless, scaled by the references' scale and the
  /// torque bounds when the controller is built (resolve_weights()). Absent: the paper's units.
  std::optional<WeightNormalisation> normalised_weights;
  int control_horizon = 3;  ///< Nc >= 1, in prediction steps
  /// m: the prediction (and each decision move) steps Tp = m ts; the model is discretised exactly
  /// at Tp and the QP re-solved every ts (docs/flight-rates.md). 1: the paper's single rate.
  int prediction_step_samples = 1;
  /// L: the measurement a step receives is L samples old, y_k = x_{k-L}; the step predicts it
  /// forward to the present with the torques applied since (LatencyPredictor). 0: none (the paper).
  int measurement_latency_samples = 0;
  /// T_a: the motors' torque lag tau' = (u - tau) / T_a in the prediction model [s]
  /// (ActuatorLagModel; docs/flight-rates.md "Motor lag in the prediction"). 0: none (the paper).
  Real actuator_time_constant_s = 0.0;
  MpcTiming timing;                ///< physical-unit settings, resolved into the counts by resolve_timing()
  Real rate_limit_fraction = 0.5;  ///< |u_k - u_{k-1}| <= fraction * upper bound, (0, 2]
  PredictionModel model = PredictionModel::fuzzy;
  FuzzyModelConfig fuzzy;  ///< used for the fuzzy model, and its discretisation for hover too
  HorizonConfig horizon;
  std::optional<ObserverConfig> observer;  ///< present: DO-AFMPC
  int max_qp_iterations = 0;               ///< 0: the solver's automatic cap
  Real fault_hold_s =
      0.4;  ///< on a non-finite measurement: hold the last command this long [s], then ramp to 0
  void validate() const;  ///< throws ParameterError
};

}  // namespace afmpc
