#include "afmpc/mpc/condenser.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

constexpr int kLargestPredictionHorizon = 10000;
constexpr int kLargestControlHorizon = 50;

template <int N>
void require_non_negative(const char* field, const Eigen::Matrix<Real, N, 1>& v) {
  for (int i = 0; i < N; ++i) {
    if (!std::isfinite(v(i)) || v(i) < 0.0) {
      AFMPC_RAISE(ParameterError(std::string(field) + "[" + std::to_string(i) + "]", ">= 0 and finite",
                                 "got " + format_number(v(i))));
    }
  }
}

}  // namespace

void CondenserConfig::validate() const {
  if (max_prediction_horizon < 1 || max_prediction_horizon > kLargestPredictionHorizon) {
    AFMPC_RAISE(ParameterError("max_prediction_horizon", "1 .. " + std::to_string(kLargestPredictionHorizon),
                               "got " + std::to_string(max_prediction_horizon)));
  }
  if (control_horizon < 1 || control_horizon > kLargestControlHorizon) {
    AFMPC_RAISE(ParameterError("control_horizon", "1 .. " + std::to_string(kLargestControlHorizon),
                               "got " + std::to_string(control_horizon)));
  }
  if (min_prediction_horizon < 1 || min_prediction_horizon > max_prediction_horizon) {
    AFMPC_RAISE(ParameterError("min_prediction_horizon",
                               "1 .. max_prediction_horizon (" + std::to_string(max_prediction_horizon) + ")",
                               "got " + std::to_string(min_prediction_horizon)));
  }
  require_non_negative("output_weight", output_weight);
  require_non_negative("input_weight", input_weight);
  require_non_negative("move_weight", move_weight);
  for (int i = 0; i < kInputDim; ++i) {
    if (input_weight(i) <= 0.0 && move_weight(i) <= 0.0) {
      AFMPC_RAISE(ParameterError("input_weight[" + std::to_string(i) + "]",
                                 "> 0, or move_weight[" + std::to_string(i) + "] > 0 (positive definite E)",
                                 "both weights of input channel " + std::to_string(i) + " are 0"));
    }
  }
}

CondenserConfig CondenserConfig::from(const MpcConfig& config) {
  return from(config, config.horizon.capacity());
}

CondenserConfig CondenserConfig::from(const MpcConfig& config, int max_prediction_horizon,
                                      int min_prediction_horizon) {
  CondenserConfig out;
  out.max_prediction_horizon = max_prediction_horizon;
  out.min_prediction_horizon = min_prediction_horizon;
  out.control_horizon = config.control_horizon;
  out.output_weight = config.output_weight;
  out.input_weight = config.input_weight;
  out.move_weight = config.move_weight;
  return out;
}

Condenser::Condenser(const CondenserConfig& config) : config_(config) {
  config_.validate();
  const int np = config_.max_prediction_horizon;
  const int nc = config_.control_horizon;
  smallest_nu_ = std::min(nc, config_.min_prediction_horizon);
  prediction_horizon_ = config_.min_prediction_horizon;  // problem() is the smallest one until prepare()
  control_horizon_ = smallest_nu_;
  problems_.reserve(nc - smallest_nu_ + 1);
  for (int nu = smallest_nu_; nu <= nc; ++nu) {
    qp::Problem p = qp::Problem::sized(kInputDim * nu, kInputDim * nu);
    // Rate rows: block 0 is U_0 (bounds shifted by u_prev), block i is U_i - U_{i-1}.
    for (int i = 0; i < nu; ++i) {
      p.constraint_matrix.block<kInputDim, kInputDim>(kInputDim * i, kInputDim * i).setIdentity();
      if (i > 0) {
        p.constraint_matrix.block<kInputDim, kInputDim>(kInputDim * i, kInputDim * (i - 1)) =
            -Eigen::Matrix3<Real>::Identity();
      }
    }
    problems_.push_back(std::move(p));
  }
  markov_ = Stack::Zero(kOutputDim * np, kInputDim);
  markov_sum_ = Stack::Zero(kOutputDim * np, kInputDim);
  q_markov_ = Stack::Zero(kOutputDim * np, kInputDim);
  q_markov_sum_ = Stack::Zero(kOutputDim * np, kInputDim);
  free_response_ = Eigen::VectorX<Real>::Zero(kOutputDim * np);
  reference_ = Eigen::VectorX<Real>::Zero(kOutputDim * np);
  error_ = Eigen::VectorX<Real>::Zero(kOutputDim * np);
  q_diag_ = config_.output_weight;
  w_ = config_.input_weight.asDiagonal();
  w_move_ = config_.move_weight.asDiagonal();
}

Eigen::Matrix3<Real> Condenser::prediction_block(int j, int i) const noexcept {
  const int lag = j - 1 - i;  // y_{k+j} sees u_i through C A^{j-1-i} B
  if (lag < 0) return Eigen::Matrix3<Real>::Zero();
  return i < control_horizon_ - 1 ? Eigen::Matrix3<Real>(markov_.middleRows<3>(3 * lag))
                                  : Eigen::Matrix3<Real>(markov_sum_.middleRows<3>(3 * lag));
}

namespace {

bool same_lag(const std::optional<ActuatorLagTerms>& last, const ActuatorLagTerms* lag) {
  if (!last || lag == nullptr) return !last && lag == nullptr;
  return last->b_torque == lag->b_torque && last->pole == lag->pole;
}

}  // namespace

void Condenser::write_markov_parameters(const DiscreteAffineModel& model,
                                        const ActuatorLagTerms* lag) noexcept {
  const int np = prediction_horizon_;
  // Markov parameters by recursion: T_0 = B, T_{l+1} = A T_l; M_l = C T_l picks the angle rows
  // (y = [phi, theta, psi]), S_l = S_{l-1} + M_l; the Q-scaled copies for E and F. With the lag,
  // T_l is the x-rows of [[A, B_tau], [0, a]]^l [B - B_tau; 1 - a]: T_0 = B - B_tau,
  // T_{l+1} = A T_l + B_tau diag(g_l), g_l = (1 - a) a^l (the tau-rows).
  InputMatrix t = lag != nullptr ? InputMatrix(model.b - lag->b_torque) : model.b;
  Input g = lag != nullptr ? Input(Input::Ones() - lag->pole) : Input::Zero();
  Eigen::Matrix3<Real> sum = Eigen::Matrix3<Real>::Zero();
  for (int l = 0; l < np; ++l) {
    Eigen::Matrix3<Real> m;
    m.row(0) = t.row(state_index::kPhi);
    m.row(1) = t.row(state_index::kTheta);
    m.row(2) = t.row(state_index::kPsi);
    sum += m;
    markov_.middleRows<3>(3 * l) = m;
    markov_sum_.middleRows<3>(3 * l) = sum;
    q_markov_.middleRows<3>(3 * l) = q_diag_.asDiagonal() * m;
    q_markov_sum_.middleRows<3>(3 * l) = q_diag_.asDiagonal() * sum;
    if (l + 1 < np) {
      if (lag != nullptr) {
        t = (model.a * t + lag->b_torque * g.asDiagonal()).eval();
        g = g.cwiseProduct(lag->pole);
      } else {
        t = (model.a * t).eval();
      }
    }
  }
}

void Condenser::prepare(const DiscreteAffineModel& model, int prediction_horizon,
                        const ActuatorLagTerms* lag) noexcept {
  prediction_horizon_ =
      std::clamp(prediction_horizon, config_.min_prediction_horizon, config_.max_prediction_horizon);
  control_horizon_ = std::min(config_.control_horizon, prediction_horizon_);
  r_ = model.r;  // enters update() only
  // Markov parameters and E depend on (A, B, the lag, Np) only: nothing to do when they are those of the
  // last prepare() (e.g. the hover model at a fixed horizon). Exact comparison, so the problem
  // is bit-for-bit the one a full prepare() would write.
  const int np = prediction_horizon_;
  if (np == prepared_horizon_ && std::equal(a_.data(), a_.data() + a_.size(), model.a.data()) &&
      std::equal(b_.data(), b_.data() + b_.size(), model.b.data()) && same_lag(lag_, lag)) {
    return;
  }
  a_ = model.a;
  b_ = model.b;
  if (lag != nullptr) {
    lag_ = *lag;
  } else {
    lag_.reset();
  }
  prepared_horizon_ = np;

  write_markov_parameters(model, lag);

  // E = 2 (H'QH + W + D'W_d D), block by block (a, b), a <= b, mirrored.
  // H(j, i) = M_{j-1-i} for i < Nu-1 and S_{j-Nu} for the held i = Nu-1, so with d = b - a:
  //   a <= b < Nu-1:  sum_{t=0}^{Np-1-b} M_{t+d}' Q M_t
  //   b = Nu-1:       sum_{t=0}^{Np-Nu} X_{t+d}' Q S_t, X = M (a < Nu-1) or S (a = Nu-1)
  // Each is one product of stacked columns (3 x 3L times 3L x 3); blocks of the same d differ by
  // their last terms, so block (a, b) is block (a+1, b+1) plus one 3x3 product.
  const int nu = control_horizon_;
  qp::Problem& p = problems_[nu - smallest_nu_];
  const auto write = [&](int a, int b, Eigen::Matrix3<Real> block) {
    if (a == b) {
      block = (0.5 * (block + block.transpose())).eval();  // exactly symmetric, not to rounding
      block += w_;
      // dU_a involves U_a; dU_{a+1} too when a + 1 < Nu.
      block += (a + 1 < nu ? 2.0 : 1.0) * w_move_;
    } else if (b == a + 1) {
      block -= w_move_;
    }
    p.hessian.block<3, 3>(3 * a, 3 * b) = 2.0 * block;
    if (a != b) p.hessian.block<3, 3>(3 * b, 3 * a) = 2.0 * block.transpose();
  };
  // Held column: all blocks have Np - Nu + 1 terms.
  const int held_rows = 3 * (np - nu + 1);
  for (int a = 0; a < nu; ++a) {
    const int d = nu - 1 - a;
    const Stack& x = a < nu - 1 ? markov_ : markov_sum_;
    const Eigen::Matrix3<Real> block =
        x.middleRows(3 * d, held_rows).transpose().lazyProduct(q_markov_sum_.topRows(held_rows));
    write(a, nu - 1, block);
  }
  // Moving columns b < Nu-1, per diagonal d: the last block (a, b) = (Nu-2-d, Nu-2) has the fewest
  // terms (L + 1 = Np - Nu + 2); each step up-left adds the term t = L + 1.
  for (int d = 0; d + 1 < nu; ++d) {
    int terms = np - nu + 2;
    Eigen::Matrix3<Real> block =
        markov_.middleRows(3 * d, 3 * terms).transpose().lazyProduct(q_markov_.topRows(3 * terms));
    for (int b = nu - 2;; --b) {
      write(b - d, b, block);
      if (b - d == 0) break;
      block.noalias() +=
          markov_.middleRows<3>(3 * (terms + d)).transpose() * q_markov_.middleRows<3>(3 * terms);
      ++terms;
    }
  }
}

const qp::Problem& Condenser::update(const StepInputs& inputs, const ReferencePreview& reference) noexcept {
  assert(!reference.empty());
  const int np = prediction_horizon_;
  const int nu = control_horizon_;
  qp::Problem& p = problems_[nu - smallest_nu_];
  previous_input_ = inputs.previous_input;

  // Free response: x_j = A x_{j-1} + c with U = 0, c = R + offset (with the lag, + B_tau tau_{j-1},
  // tau_j = a tau_{j-1}); e = Y_free - Rref.
  const State c = r_ + inputs.offset;
  State x = inputs.state;
  Input tau = inputs.actuator_torque;
  for (int j = 1; j <= np; ++j) {
    if (lag_) {
      x = (a_ * x + c + lag_->b_torque * tau).eval();
      tau = tau.cwiseProduct(lag_->pole);
    } else {
      x = (a_ * x + c).eval();
    }
    const Output y = output_of(x);
    const Output& r =
        reference.at(static_cast<std::size_t>(j) * static_cast<std::size_t>(inputs.step_samples));
    free_response_.segment<3>(3 * (j - 1)) = y;
    reference_.segment<3>(3 * (j - 1)) = r;
    error_.segment<3>(3 * (j - 1)) = y - r;
  }

  // F = 2 (H'Q (Y_free - Rref) - D'W_d e_1 u_prev); column i of H starts at row block i.
  for (int i = 0; i < nu; ++i) {
    const int rows = 3 * (np - i);
    const Stack& qh = i < nu - 1 ? q_markov_ : q_markov_sum_;
    Eigen::Vector3<Real> g = qh.topRows(rows).transpose().lazyProduct(error_.segment(3 * i, rows));
    if (i == 0) g -= w_move_ * inputs.previous_input;
    p.gradient.segment<3>(3 * i) = 2.0 * g;
  }

  // Bounds: amplitude on every move; rate rows, the first shifted by u_prev.
  const Input later_limit = static_cast<Real>(inputs.step_samples) * inputs.rate_limit;
  for (int i = 0; i < nu; ++i) {
    p.variable_lower.segment<3>(3 * i) = inputs.lower;
    p.variable_upper.segment<3>(3 * i) = inputs.upper;
    if (i == 0) {
      p.constraint_lower.segment<3>(0) = inputs.previous_input - inputs.rate_limit;
      p.constraint_upper.segment<3>(0) = inputs.previous_input + inputs.rate_limit;
    } else {
      p.constraint_lower.segment<3>(3 * i) = -later_limit;
      p.constraint_upper.segment<3>(3 * i) = later_limit;
    }
  }
  return p;
}

void Condenser::predict_outputs(const Eigen::Ref<const Eigen::VectorX<Real>>& moves,
                                Eigen::Ref<Eigen::VectorX<Real>> outputs) const noexcept {
  assert(moves.size() == 3 * control_horizon_ && outputs.size() == 3 * prediction_horizon_);
  for (int j = 1; j <= prediction_horizon_; ++j) {
    Eigen::Vector3<Real> y = free_response_.segment<3>(3 * (j - 1));
    for (int i = 0; i < control_horizon_ && i <= j - 1; ++i) {
      y.noalias() += prediction_block(j, i) * moves.segment<3>(3 * i);
    }
    outputs.segment<3>(3 * (j - 1)) = y;
  }
}

Real Condenser::cost(const Eigen::Ref<const Eigen::VectorX<Real>>& moves) const noexcept {
  assert(moves.size() == 3 * control_horizon_);
  Real j_total = 0.0;
  for (int j = 1; j <= prediction_horizon_; ++j) {
    Eigen::Vector3<Real> y = free_response_.segment<3>(3 * (j - 1));
    for (int i = 0; i < control_horizon_ && i <= j - 1; ++i) {
      y.noalias() += prediction_block(j, i) * moves.segment<3>(3 * i);
    }
    const Eigen::Vector3<Real> e = y - reference_.segment<3>(3 * (j - 1));
    j_total += e.dot(q_diag_.cwiseProduct(e));
  }
  for (int i = 0; i < control_horizon_; ++i) {
    const Eigen::Vector3<Real> u = moves.segment<3>(3 * i);
    const Eigen::Vector3<Real> du = u - (i == 0 ? Eigen::Vector3<Real>(previous_input_)
                                                : Eigen::Vector3<Real>(moves.segment<3>(3 * (i - 1))));
    j_total += u.dot(w_ * u) + du.dot(w_move_ * du);
  }
  return j_total;
}

void Condenser::prediction_matrix(Eigen::MatrixX<Real>& out) const {
  out.setZero(3 * prediction_horizon_, 3 * control_horizon_);
  for (int j = 1; j <= prediction_horizon_; ++j) {
    for (int i = 0; i < control_horizon_; ++i) out.block<3, 3>(3 * (j - 1), 3 * i) = prediction_block(j, i);
  }
}

}  // namespace afmpc
