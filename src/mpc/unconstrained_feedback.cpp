#include "afmpc/mpc/unconstrained_feedback.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>
#include <vector>

#include "afmpc/model/error_policy.hpp"

namespace afmpc {
namespace {

/// The unconstrained first move U_0 = -(E^{-1} F)_{0..2} for the step inputs of one column.
Input first_move(Condenser& condenser, const StepInputs& inputs, const ReferencePreview& reference) {
  const qp::Problem& p = condenser.update(inputs, reference);
  const Eigen::LLT<Eigen::MatrixX<Real>> llt(p.hessian);
  if (llt.info() != Eigen::Success)
    AFMPC_RAISE(std::runtime_error("unconstrained_feedback: E is not positive definite"));
  const Eigen::VectorX<Real> moves = llt.solve(-p.gradient);
  return moves.head<kInputDim>();
}

}  // namespace

FeedbackGain unconstrained_feedback(Condenser& condenser, const DiscreteAffineModel& model,
                                    int prediction_horizon) {
  return unconstrained_move_feedback(condenser, model, prediction_horizon).state;
}

MoveFeedback unconstrained_move_feedback(Condenser& condenser, const DiscreteAffineModel& model,
                                         int prediction_horizon, int step_samples) {
  DiscreteAffineModel linear = model;
  linear.r.setZero();
  condenser.prepare(linear, prediction_horizon);
  const std::vector<Output> zero_reference(1, Output::Zero());
  const ReferencePreview reference{std::span<const Output>(zero_reference)};
  MoveFeedback k;
  StepInputs inputs;
  inputs.step_samples = step_samples;
  for (int i = 0; i < kStateDim; ++i) {
    inputs.state = State::Unit(i);
    k.state.col(i) = first_move(condenser, inputs, reference);
  }
  inputs.state.setZero();
  for (int i = 0; i < kInputDim; ++i) {
    inputs.previous_input = Input::Unit(i);
    k.previous.col(i) = first_move(condenser, inputs, reference);
  }
  return k;
}

}  // namespace afmpc
