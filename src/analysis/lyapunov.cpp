#include "afmpc/analysis/lyapunov.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <stdexcept>
#include <string>

namespace afmpc {
namespace {

void require_square_finite(const Eigen::MatrixXd& m, const char* what) {
  if (m.rows() == 0 || m.rows() != m.cols())
    throw std::invalid_argument(std::string(what) + ": matrix must be square and non-empty");
  if (!m.allFinite()) throw std::invalid_argument(std::string(what) + ": matrix has non-finite entries");
}

Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& s) {
  require_square_finite(s, "symmetric eigenvalues");
  const Eigen::MatrixXd sym = 0.5 * (s + s.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(sym, Eigen::EigenvaluesOnly);
  return solver.eigenvalues();  // ascending
}

}  // namespace

double spectral_radius(const Eigen::MatrixXd& m) {
  require_square_finite(m, "spectral_radius");
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(m, false);
  if (solver.info() != Eigen::Success)
    throw std::invalid_argument("spectral_radius: eigenvalues did not converge");
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

double min_symmetric_eigenvalue(const Eigen::MatrixXd& s) { return symmetric_eigenvalues(s).minCoeff(); }
double max_symmetric_eigenvalue(const Eigen::MatrixXd& s) { return symmetric_eigenvalues(s).maxCoeff(); }

Eigen::MatrixXd solve_discrete_lyapunov(const Eigen::MatrixXd& m, const Eigen::MatrixXd& q) {
  require_square_finite(m, "solve_discrete_lyapunov (M)");
  require_square_finite(q, "solve_discrete_lyapunov (Q)");
  if (q.rows() != m.rows()) throw std::invalid_argument("solve_discrete_lyapunov: M and Q differ in size");
  const Eigen::Index n = m.rows();
  // vec(M' P M) = (M' (x) M') vec(P) with column-major vec: entry ((j*n+i), (l*n+k)) = M(k,i) M(l,j).
  Eigen::MatrixXd system = Eigen::MatrixXd::Identity(n * n, n * n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index l = 0; l < n; ++l)
        for (Eigen::Index k = 0; k < n; ++k) system(j * n + i, l * n + k) -= m(k, i) * m(l, j);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(system);
  // Rank-deficient to rounding: a pair of eigenvalues with lambda_i lambda_j = 1.
  if (!lu.isInvertible() || lu.rcond() < 1e-14)
    throw std::invalid_argument(
        "solve_discrete_lyapunov: singular equation (M has eigenvalues with lambda_i lambda_j = 1)");
  const Eigen::VectorXd vec_q = Eigen::Map<const Eigen::VectorXd>(q.data(), n * n);
  const Eigen::VectorXd vec_p = lu.solve(vec_q);
  const Eigen::MatrixXd p = Eigen::Map<const Eigen::MatrixXd>(vec_p.data(), n, n);
  return 0.5 * (p + p.transpose());
}

double discrete_lyapunov_residual(const Eigen::MatrixXd& m, const Eigen::MatrixXd& p,
                                  const Eigen::MatrixXd& q) {
  return (m.transpose() * p * m - p + q).norm() / std::max(1.0, q.norm());
}

}  // namespace afmpc
