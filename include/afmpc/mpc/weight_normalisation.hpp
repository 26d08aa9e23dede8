#pragma once
/// Weights in physical terms (docs/flight-rates.md "Weights in physical terms"): dimensionless
/// output, input and move weights turned into the QP's Q, W and W_d by the references' scale and
/// the vehicle's torque bounds, so that one set of numbers means the same on another vehicle.
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

struct MpcConfig;

/// The scales of MpcConfig::normalised_weights. With s = reference_scale_rad and ū the torque
/// bounds (InputBounds::upper):
///   Q_i = output_weight_i / s_i^2,   W_i = input_weight_i / ū_i^2,   W_d,i = move_weight_i / ū_i^2,
/// so that J = sum_j sum_i q_i ((y_j,i - r_j,i) / s_i)^2 + sum_k sum_i (w_i (u_k,i / ū_i)^2 +
/// w_d,i (du_k,i / ū_i)^2): each term is a share of its scale, squared. A vehicle whose torque
/// bounds and inertias are both k times larger then gets k times the torques for the same
/// numbers. At a prediction step Tp fixed in seconds (MpcTiming) the sums run over the same times
/// at every loop rate, so the numbers also mean the same at 250 Hz and at 1 kHz.
struct WeightNormalisation {
  Output reference_scale_rad = Output::Ones();  ///< s_i > 0: the angle error that counts as 1 [rad]
  /// Throws ParameterError("reference_scale_rad[i]", "> 0 and finite [rad]", ...).
  void validate() const;
};

/// `config` with Q, W, W_d in absolute units: the normalisation above applied with `bounds` and
/// normalised_weights reset; `config` itself when it has no normalisation. Precondition:
/// config.validate() passed (it checks the scales, "normalised_weights.reference_scale_rad[i]").
MpcConfig resolve_weights(const MpcConfig& config, const InputBounds& bounds);

}  // namespace afmpc
