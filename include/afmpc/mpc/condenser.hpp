#pragma once
/// Condensing of the MPC problem of paper §3.1 into a dense QP (qp::Problem), for any Np and Nc.
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <vector>

#include "afmpc/control/reference_preview.hpp"
#include "afmpc/fuzzy/actuator_lag.hpp"
#include "afmpc/fuzzy/discrete_affine_model.hpp"
#include "afmpc/model/types.hpp"
#include "afmpc/mpc/mpc_config.hpp"
#include "afmpc/qp/problem.hpp"

namespace afmpc {

/// Sizes and weights of the condensed problem; everything fixed at construction.
struct CondenserConfig {
  int max_prediction_horizon = 20;  ///< largest Np (HorizonConfig::capacity()), 1 .. 10000
  int control_horizon = 3;          ///< Nc, 1 .. 50
  /// Smallest Np that prepare() is given (a policy's minimum()), 1 .. max_prediction_horizon:
  /// problems are kept for Nu = min(Nc, this) .. Nc only (prepare() clamps Np to the range).
  int min_prediction_horizon = 1;
  Output output_weight = Output::Ones();      ///< Q = diag(output_weight) >= 0, on every predicted output
  Input input_weight = Input::Constant(0.1);  ///< W = diag >= 0, on every decision move (paper's U'WU)
  Input move_weight = Input::Zero();          ///< W_d = diag >= 0, on the moves dU (0: off)

  /// Throws ParameterError: sizes in range, weights finite and >= 0, and for every channel
  /// input_weight_i > 0 or move_weight_i > 0 (so that E is positive definite for any model).
  void validate() const;
  /// The condenser of an MPC configuration: its weights, Nc and Np capacity().
  static CondenserConfig from(const MpcConfig& config);
  /// The same with the range of Np given (a policy's minimum() and capacity(); from() builds
  /// config.horizon's capacity, with every Np from 1).
  static CondenserConfig from(const MpcConfig& config, int max_prediction_horizon,
                              int min_prediction_horizon = 1);
};

/// What the QP of one step depends on besides the model: the measurement, the known additive
/// term, the previous command and the limits chosen by the controller for this step.
struct StepInputs {
  State state = State::Zero();           ///< x_k [rad, rad/s]
  State offset = State::Zero();          ///< known per-step additive term, e.g. G_z d̂ (integrated mode)
  Input previous_input = Input::Zero();  ///< u_prev [N m] (rate limit of U_0, move weight of dU_0)
  Input lower = Input::Constant(-qp::kInfinity);      ///< amplitude lower bound of every move [N m]
  Input upper = Input::Constant(qp::kInfinity);       ///< amplitude upper bound of every move [N m]
  Input rate_limit = Input::Constant(qp::kInfinity);  ///< |U_0 - u_prev| <= limit, >= 0 (one ts)
  /// m, the model's step in samples (Tp = m ts; 1 at a single rate): prediction step j compares
  /// with reference.at(j m) = r(t_k + j Tp), and |U_i - U_{i-1}| <= m rate_limit for i >= 1
  /// (consecutive moves are Tp apart).
  int step_samples = 1;
  /// tau_k, the torque the motors produce now [N m]: the start of the lag's state when the model
  /// of prepare() has a motor lag (unused otherwise).
  Input actuator_torque = Input::Zero();
};

/// The condensed MPC QP of paper §3.1.
///
/// Model, frozen over the horizon: x_{j+1} = A x_j + B u_j + c, c = R + offset, y = C x.
/// Decision U = [U_0 .. U_{Nu-1}] with Nu = min(Nc, Np) (the effective control horizon); the
/// inputs after the control horizon are held: u_j = U_{Nu-1} for j >= Nu.
/// Prediction Y = [y_{k+1} .. y_{k+Np}] = Y_free + H U, where Y_free is the response to x_k and c
/// with U = 0 (P x_k plus the affine and disturbance terms) and H the block lower-triangular
/// matrix of Markov parameters C A^l B (last block column: their cumulative sums, for the hold).
/// Cost (r_j = reference.at(j m) = r(t_k + j Tp), m = StepInputs::step_samples, Tp = m ts the
/// model's step):
///   J(U) = sum_{j=1}^{Np} (y_j - r_j)' Q (y_j - r_j) + sum_{i<Nu} U_i' W U_i
///          + sum_{i<Nu} dU_i' W_d dU_i,  dU_0 = U_0 - u_prev, dU_i = U_i - U_{i-1}
/// (W counts each decision move once, even the held last one; held moves have dU = 0.)
/// QP, in the scale the paper writes (J = 1/2 U'EU + F'U + const):
///   E = 2 (H'QH + W + D'W_d D),  F = 2 (H'Q (Y_free - Rref) - D'W_d e_1 u_prev),
/// with lb <= U_i <= ub (variable bounds) and the 3 Nu rate rows A U, A = [I; -I I; ...]:
///   u_prev - limit <= U_0 <= u_prev + limit,  -m limit <= U_i - U_{i-1} <= m limit
/// (the moves after the first are Tp apart).
/// The QP has n = m = 3 Nu; one qp::Problem per Nu in 1..Nc is preallocated (so the solver's
/// warm start sees a constant size while Nu is constant), its constraint matrix filled once.
///
/// Cost of a step: prepare() O(Np (108 + 27 (2 Nu - 1))) multiply-adds (18 Np more with a lag) — Markov
/// parameters by the recursion T_{l+1} = A T_l (6x6 by 6x3, no powers), M_l the angle rows of T_l; Q is
/// diagonal, and the blocks of E along one block diagonal share their sums, so E takes 2 Nu - 1 stacked
/// column products plus O(Nu^2) 3x3 terms. prepare() returns at once when A, B and Np are exactly those of
/// the last prepare() (e.g. the hover model at a fixed horizon; R is still taken). update()
/// O(Np (36 + 9 Nu)). Both are noexcept and allocation-free for Np <= max_prediction_horizon.
class Condenser {
 public:
  explicit Condenser(const CondenserConfig& config);  ///< validates; allocates all workspace

  /// The part that depends on the model and Np only: Markov parameters and the Hessian E of the
  /// problem for Nu = min(Nc, Np). Np is clamped to [min_prediction_horizon, max_prediction_horizon]. `lag`:
  /// the model's motor lag over its step (nullptr: none, the paper's model).
  void prepare(const DiscreteAffineModel& model, int prediction_horizon,
               const ActuatorLagTerms* lag = nullptr) noexcept;

  /// The part that depends on x_k, the reference and the limits: free response, gradient F and
  /// the bounds, for the model of the last prepare(). Precondition: prepare() was called and
  /// !reference.empty() (samples beyond the preview are held by ReferencePreview::at).
  const qp::Problem& update(const StepInputs& inputs, const ReferencePreview& reference) noexcept;

  /// prepare() then update().
  const qp::Problem& condense(const DiscreteAffineModel& model, int prediction_horizon,
                              const StepInputs& inputs, const ReferencePreview& reference) noexcept {
    prepare(model, prediction_horizon);
    return update(inputs, reference);
  }

  /// The problem of the last update() (n = m = 3 control_horizon()).
  [[nodiscard]] const qp::Problem& problem() const noexcept {
    return problems_[control_horizon_ - smallest_nu_];
  }
  [[nodiscard]] int prediction_horizon() const noexcept { return prediction_horizon_; }  ///< Np in use
  [[nodiscard]] int control_horizon() const noexcept { return control_horizon_; }        ///< Nu = min(Nc, Np)
  [[nodiscard]] int max_prediction_horizon() const noexcept { return config_.max_prediction_horizon; }
  [[nodiscard]] int max_control_horizon() const noexcept { return config_.control_horizon; }
  [[nodiscard]] const CondenserConfig& config() const noexcept { return config_; }

  /// Y = Y_free + H U for the last update(): moves has 3 Nu entries, outputs 3 Np (preconditions).
  void predict_outputs(const Eigen::Ref<const Eigen::VectorX<Real>>& moves,
                       Eigen::Ref<Eigen::VectorX<Real>> outputs) const noexcept;
  /// Y_free (3 Np) of the last update().
  [[nodiscard]] Eigen::VectorX<Real>::ConstSegmentReturnType free_response() const noexcept {
    return free_response_.head(kOutputDim * prediction_horizon_);
  }
  /// The cost J(U) above, evaluated directly (not through E and F), for the last update().
  [[nodiscard]] Real cost(const Eigen::Ref<const Eigen::VectorX<Real>>& moves) const noexcept;
  /// Block (j, i) of H: the effect of move i on y_{k+j}, j = 1..Np, i = 0..Nu-1.
  [[nodiscard]] Eigen::Matrix3<Real> prediction_block(int j, int i) const noexcept;
  /// The dense H (3 Np x 3 Nu) for diagnostics and tests (resizes out: allocates).
  void prediction_matrix(Eigen::MatrixX<Real>& out) const;

 private:
  /// The Markov parameters M_l, S_l and their Q-scaled copies for l < Np (prepare()).
  void write_markov_parameters(const DiscreteAffineModel& model, const ActuatorLagTerms* lag) noexcept;

  CondenserConfig config_;
  std::vector<qp::Problem> problems_;  // index Nu - smallest_nu_
  int smallest_nu_ = 1;                // min(Nc, min_prediction_horizon)
  // Markov parameters stacked by rows (3 Np x 3): block l is M_l = C A^l B, and the cumulative
  // sums S_l = sum_{s<=l} M_s; q_markov_ / q_markov_sum_ are the same scaled by Q (diagonal).
  using Stack = Eigen::Matrix<Real, Eigen::Dynamic, kInputDim>;
  Stack markov_;
  Stack markov_sum_;
  Stack q_markov_;
  Stack q_markov_sum_;
  Eigen::VectorX<Real> free_response_;                                             // 3 Npmax
  Eigen::VectorX<Real> reference_;                                                 // 3 Npmax: r_1 .. r_Np
  Eigen::VectorX<Real> error_;                                                     // 3 Npmax: Y_free - Rref
  StateMatrix a_ = StateMatrix::Constant(std::numeric_limits<Real>::quiet_NaN());  // NaN: none yet
  InputMatrix b_ = InputMatrix::Constant(std::numeric_limits<Real>::quiet_NaN());
  std::optional<ActuatorLagTerms> lag_;  // the motor lag of the last prepare()
  State r_ = State::Zero();
  Output q_diag_ = Output::Ones();
  Eigen::Matrix3<Real> w_ = Eigen::Matrix3<Real>::Zero();
  Eigen::Matrix3<Real> w_move_ = Eigen::Matrix3<Real>::Zero();
  int prepared_horizon_ = 0;  // Np of the last full prepare() (0: none)
  Input previous_input_ = Input::Zero();
  int prediction_horizon_ = 1;
  int control_horizon_ = 1;
};

}  // namespace afmpc
