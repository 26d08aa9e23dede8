#pragma once
/// The unconstrained MPC law as a state feedback (paper §4 needs it as "K").
#include <Eigen/Core>

#include "afmpc/fuzzy/discrete_affine_model.hpp"
#include "afmpc/mpc/condenser.hpp"
#include "afmpc/scalar.hpp"

namespace afmpc {

using FeedbackGain = Eigen::Matrix<Real, kInputDim, kStateDim>;
/// K_u, the gain of the first move on the previous command u_prev.
using PreviousInputGain = Eigen::Matrix<Real, kInputDim, kInputDim>;

/// With no constraints, zero reference, zero affine term and u_prev = 0, the MPC's first move is
/// linear in the state: U_0 = K x with K the first 3 rows of -E^{-1} (dF/dx). Computed column by
/// column through the same condensing the controller uses (so it is the law the QP implements
/// while no constraint is active). `model.r` is ignored. Design-time; uses the condenser's workspace.
/// Throws std::runtime_error when E is not positive definite.
FeedbackGain unconstrained_feedback(Condenser& condenser, const DiscreteAffineModel& model,
                                    int prediction_horizon);

/// The whole unconstrained first move with a move weight: U_0 = K_x x + K_u u_prev.
struct MoveFeedback {
  FeedbackGain state = FeedbackGain::Zero();               ///< K_x [N m / rad, N m s / rad]
  PreviousInputGain previous = PreviousInputGain::Zero();  ///< K_u [-]
};

/// K_x as unconstrained_feedback() and K_u, the first 3 rows of -E^{-1} (dF/du_prev), column by
/// column through the same condensing (F = 2 (H'Q (Y_free - Rref) - D'W_d e_1 u_prev), so K_u = 0
/// exactly when W_d = 0). `model` is the model on the prediction step Tp = step_samples ts, as the
/// controller condenses it (StepInputs::step_samples; with infinite limits it changes no term of the
/// unconstrained law). Design-time; throws std::runtime_error when E is not positive definite.
MoveFeedback unconstrained_move_feedback(Condenser& condenser, const DiscreteAffineModel& model,
                                         int prediction_horizon, int step_samples = 1);

}  // namespace afmpc
