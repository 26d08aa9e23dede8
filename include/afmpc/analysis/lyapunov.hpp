#pragma once
/// Discrete Lyapunov equations and the spectral quantities of the stability certificate (paper §4).
#include <Eigen/Core>

namespace afmpc {

/// Spectral radius max_i |lambda_i(m)| of a square matrix (Eigen's real Schur / eigen solver).
/// Throws std::invalid_argument unless m is square, non-empty and finite.
double spectral_radius(const Eigen::MatrixXd& m);

/// Smallest / largest eigenvalue of the symmetric part (s + s')/2 of a square matrix.
double min_symmetric_eigenvalue(const Eigen::MatrixXd& s);
double max_symmetric_eigenvalue(const Eigen::MatrixXd& s);

/// Solves the discrete Lyapunov (Stein) equation of paper §4
///   M' P M - P = -Q        (M n x n, Q n x n symmetric)
/// by the vectorised form (I - M' (x) M') vec(P) = vec(Q) (Kronecker product, n^2 unknowns,
/// dense LU with full pivoting: exact to rounding, meant for the n = 6 attitude loops; O(n^6)).
/// The solution is unique iff lambda_i(M) lambda_j(M) != 1 for all i, j; when rho(M) < 1 and
/// Q > 0 it is P = sum_k (M')^k Q M^k > 0. The result is symmetrised.
/// Throws std::invalid_argument when shapes disagree, entries are not finite, or the system is
/// singular (some lambda_i lambda_j = 1 to rounding: rank-deficient LU).
Eigen::MatrixXd solve_discrete_lyapunov(const Eigen::MatrixXd& m, const Eigen::MatrixXd& q);

/// Relative residual ||M' P M - P + Q||_F / max(1, ||Q||_F) of a candidate solution.
double discrete_lyapunov_residual(const Eigen::MatrixXd& m, const Eigen::MatrixXd& p,
                                  const Eigen::MatrixXd& q);

}  // namespace afmpc
