#pragma once
/// Dense convex QP data (paper §3.1's condensed MPC problem, in general form).
#include <Eigen/Core>
#include <limits>

#include "afmpc/scalar.hpp"

namespace afmpc::qp {

inline constexpr Real kInfinity = std::numeric_limits<Real>::infinity();

/// minimize 1/2 x'Hx + f'x  subject to  lb <= x <= ub,  lA <= A x <= uA.
/// H is n x n symmetric (positive definite for the solver), A is m x n; m may be 0.
/// Infinite bounds (|value| >= 1e20 counts as infinite) are allowed; lb_i == ub_i (or
/// lA_j == uA_j) is an equality constraint.
struct Problem {
  Eigen::MatrixX<Real> hessian;            ///< H, n x n
  Eigen::VectorX<Real> gradient;           ///< f, n
  Eigen::MatrixX<Real> constraint_matrix;  ///< A, m x n
  Eigen::VectorX<Real> constraint_lower;   ///< lA, m
  Eigen::VectorX<Real> constraint_upper;   ///< uA, m
  Eigen::VectorX<Real> variable_lower;     ///< lb, n
  Eigen::VectorX<Real> variable_upper;     ///< ub, n

  /// A problem of the given size with H = 0, f = 0, A = 0 and all bounds infinite.
  static Problem sized(int num_variables, int num_constraints);

  [[nodiscard]] int num_variables() const { return static_cast<int>(gradient.size()); }
  [[nodiscard]] int num_constraints() const { return static_cast<int>(constraint_lower.size()); }
};

}  // namespace afmpc::qp
