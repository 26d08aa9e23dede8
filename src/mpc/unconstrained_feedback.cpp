#include "afmpc/mpc/unconstrained_feedback.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>
#include <vector>

#include "afmpc/model/error_policy.hpp"

namespace afmpc {

FeedbackGain unconstrained_feedback(Condenser& condenser, const DiscreteAffineModel& model,
                                    int prediction_horizon) {
  DiscreteAffineModel linear = model;
  linear.r.setZero();
  condenser.prepare(linear, prediction_horizon);
  const std::vector<Output> zero_reference(1, Output::Zero());
  const ReferencePreview reference{std::span<const Output>(zero_reference)};
  FeedbackGain k;
  for (int i = 0; i < kStateDim; ++i) {
    StepInputs inputs;
    inputs.state = State::Unit(i);
    const qp::Problem& p = condenser.update(inputs, reference);
    const Eigen::LLT<Eigen::MatrixX<Real>> llt(p.hessian);
    if (llt.info() != Eigen::Success)
      AFMPC_RAISE(std::runtime_error("unconstrained_feedback: E is not positive definite"));
    const Eigen::VectorX<Real> moves = llt.solve(-p.gradient);
    k.col(i) = moves.head<kInputDim>();
  }
  return k;
}

}  // namespace afmpc
