// Scaled KKT residuals, computed from the problem data and a result only (no solver state).
#include <algorithm>
#include <cmath>
#include <limits>

#include "afmpc/qp/solver.hpp"

namespace afmpc::qp {

Real KktResiduals::worst() const {
  return std::max({stationarity, primal_feasibility, dual_feasibility, complementarity});
}

KktResiduals kkt_residuals(const Problem& problem, const Result& result) {
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  KktResiduals k;
  if (result.x.size() != n || result.multipliers_variable.size() != n ||
      result.multipliers_constraint.size() != m) {
    const Real inf = std::numeric_limits<Real>::infinity();
    return {inf, inf, inf, inf};
  }
  const Eigen::VectorX<Real> x = result.x;
  const Eigen::VectorX<Real> lb = result.multipliers_variable;
  const Eigen::VectorX<Real> la = result.multipliers_constraint;
  const Eigen::MatrixX<Real>& H = problem.hessian;
  const Eigen::MatrixX<Real>& A = problem.constraint_matrix;

  const Eigen::VectorX<Real> hx = H * x;
  const Eigen::VectorX<Real> atl =
      m > 0 ? Eigen::VectorX<Real>(A.transpose() * la) : Eigen::VectorX<Real>::Zero(n);
  const Eigen::VectorX<Real> s = hx + problem.gradient + lb + atl;
  const auto inf_norm = [](const Eigen::VectorX<Real>& v) {
    return v.size() > 0 ? v.cwiseAbs().maxCoeff() : 0.0;
  };
  const Real stat_scale =
      1.0 + std::max({inf_norm(hx), inf_norm(problem.gradient), inf_norm(lb), inf_norm(atl)});
  k.stationarity = inf_norm(s) / stat_scale;
  const Real dual_scale = 1.0 + std::max(inf_norm(hx), inf_norm(problem.gradient));

  const auto lower_finite = [](Real v) { return v > -1e20; };
  const auto upper_finite = [](Real v) { return v < 1e20; };
  const auto check = [&](Real value, Real primal_scale, Real lower, Real upper, Real lambda, Real row_norm) {
    const Real viol =
        std::max({lower_finite(lower) ? lower - value : 0.0, upper_finite(upper) ? value - upper : 0.0, 0.0});
    k.primal_feasibility = std::max(k.primal_feasibility, viol / primal_scale);
    const Real scaled_lambda = std::abs(lambda) * row_norm / dual_scale;
    if (lambda > 0.0) {
      if (!upper_finite(upper)) {
        k.dual_feasibility = std::max(k.dual_feasibility, scaled_lambda);
      } else {
        k.complementarity =
            std::max(k.complementarity, std::min(scaled_lambda, std::abs(upper - value) / primal_scale));
      }
    } else if (lambda < 0.0) {
      if (!lower_finite(lower)) {
        k.dual_feasibility = std::max(k.dual_feasibility, scaled_lambda);
      } else {
        k.complementarity =
            std::max(k.complementarity, std::min(scaled_lambda, std::abs(value - lower) / primal_scale));
      }
    }
  };
  for (int i = 0; i < n; ++i) {
    check(x[i], 1.0 + std::abs(x[i]), problem.variable_lower[i], problem.variable_upper[i], lb[i], 1.0);
  }
  for (int j = 0; j < m; ++j) {
    const Real value = A.row(j).dot(x);
    const Real scale = 1.0 + (A.row(j).transpose().cwiseProduct(x)).cwiseAbs().sum();
    const Real row_norm = A.row(j).cwiseAbs().maxCoeff();
    check(value, scale, problem.constraint_lower[j], problem.constraint_upper[j], la[j], row_norm);
  }
  return k;
}

}  // namespace afmpc::qp
