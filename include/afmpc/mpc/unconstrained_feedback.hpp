#pragma once
/// The unconstrained MPC law as a state feedback (paper §4 needs it as "K").
#include <Eigen/Core>

#include "afmpc/fuzzy/discrete_affine_model.hpp"
#include "afmpc/mpc/condenser.hpp"
#include "afmpc/scalar.hpp"

namespace afmpc {

using FeedbackGain = Eigen::Matrix<Real, kInputDim, kStateDim>;

/// With no constraints, zero reference, zero affine term and u_prev = 0, the MPC's first move is
/// linear in the state: U_0 = K x with K the first 3 rows of -E^{-1} (dF/dx). Computed column by
/// column through the same condensing the controller uses (so it is the law the QP implements
/// while no constraint is active). `model.r` is ignored. Design-time; uses the condenser's workspace.
/// Throws std::runtime_error when E is not positive definite.
FeedbackGain unconstrained_feedback(Condenser& condenser, const DiscreteAffineModel& model,
                                    int prediction_horizon);

}  // namespace afmpc
